// vtm_wake.hpp — the Vorticity Transport Model wake (plugin `wake_vtm`, model `vtm`).
//
// Concept (Brown 2000, AIAA J 38(1):57; Brown & Line 2005, AIAA J 43(7):1434; reference study §2.6):
// the wake is the vorticity field ω on a sparse Cartesian grid that exists only where there is
// vorticity (no outer boundary), advanced by the inviscid vorticity transport equation
//   ∂ω/∂t + u·∇ω − ω·∇u = S,
// solved by dimensionally split WAF sweeps with a Superbee limiter (vtm_grid.hpp, vtm_operator.hpp) in
// one of two forms (`transport_form`):
//   advective (default): every component advected in flux form, ∂_t ω_i + ∂_j(u_j ω_i) = 0, by WAF
//     in each sweep, then the stretching (ω·∇)u added by central differences;
//   flux: ∂ω/∂t = ∇ × (u × ω), the tilting part of the face fluxes central; Σ ω h³ exact by
//     itself, but a discrete field's divergence then acts as a source u (∇·ω) of |ω| (a cell-
//     deposited loop in a uniform stream grows Σ|ω_i|h³ by a factor 4 in 30 steps, test
//     VtmGrid.UniformStreamGrowsNoVorticityInTheAdvectiveForm; docs/vtm.md "Transport form"). The velocity is the Biot–Savart
// integral of the cells with the Rosenhead–Moore kernel, δ = core_factor · h (default h/√2, which
// puts a cell's peak induced velocity at its edge; shared/design/vtm.md §5.1), summed by the kernel's
// fast multipole method (rotorlab/fast_summation.hpp), plus everything else: freestream, the blades'
// bound vortices and near lattices, bodies (Scene::external_velocity).
// Source S: the shed and trailed vortex segments the blade models release each wake step are
// deposited exactly into the cells (Σ ω h³ = Σ Γ ℓ; with `deposition: area_weighted` also the first
// moment Σ x ω h³, vtm_grid.hpp).
// Time step: the kernel's wake step Δt is split into n sub-cycles so that the Courant number of every
// sweep stays ≤ cfl; the velocity is recomputed at each sub-cycle (first order in time, as the VTM:
// "at the beginning of each timestep"). Sweeps alternate X Y Z / Z Y X.
// Nested levels (Brown & Line 2005, AIAA J 43(7):1434, §II.C): with `levels` > 1 the grid is a stack
// of levels of cell size h_l = 2^l h_0 sharing one origin, so that each level-(l+1) cell holds exactly
// 8 level-l cells. Every rotor c gets a finest level l_c (the reference rotor's cell size is
// cell_size or R/cells_per_radius; with cells_per_rotor_radius every other rotor gets at least that
// many cells per its own radius), and the level wanted at a point y is
//   D(y) = min_c [ l_c + max(0, ⌈log2(|y − hub_c| / (level_radius · R_c))⌉) ]   (capped at the top),
// i.e. the cell size doubles with each doubling of the distance from the nearest rotor. The levels
// form one octree: a level-L cell is refined where D(its centre) < L, so each point of space is
// owned by exactly one level. Each level is transported on its own cells with its own Courant
// limit (sub-cycles); vorticity that a sweep carries into cells its level does not own is then moved
// to the owner: summed into the coarser cell that contains it (restriction) or split equally over
// the 8 finer cells (prolongation), both exact in Σ ω h³. All levels' cells are sources of the one
// fast summation, each with the core δ_l = core_factor · h_l. At an interface the WAF stencil sees
// no vorticity beyond its level's cells, so the flux there is first order; conservation is exact.
// Limits (docs/vtm.md): no divergence cleaning, no viscous term; far vorticity is deleted beyond
// max_distance. In the advective form Σ ω h³ changes by what the stretching step adds (stretched(),
// counted in the ledger), zero for a solenoidal field but for boundary terms.
#pragma once
#include <rotorlab/fast_summation.hpp>
#include <rotorlab/params.hpp>
#include <rotorlab/services.hpp>
#include <rotorlab/wake_model.hpp>

#include <memory>
#include <cstdint>
#include <mutex>
#include <vector>
#include <string>

#include "vtm_grid.hpp"

class VorticityTransportWake final : public rotorlab::WakeModel {
 public:
  static rotorlab::ParamSchema schema();
  VorticityTransportWake(const rotorlab::Params& p, const rotorlab::Services& s);

  void initialize(const rotorlab::Scene& scene) override;
  void advance(const rotorlab::Step& step, const rotorlab::Scene& scene,
               const rotorlab::VortexElements& released) override;
  void add_induced_velocity(rotorlab::PointsIn points, rotorlab::PointsOut out) const override;
  bool batch_evaluation() const override { return true; }
  bool resolves_tip_vortices() const override { return true; }
  bool takes_released() const override { return true; }
  /// The released rows become cells: a blade's near lattice must keep each row's shed side.
  Closure required_closure() const override { return Closure::kClosed; }
  /// wake/vtm_cells.csv when write_cells_csv is set.
  void write_output(const std::string& dir, const rotorlab::Scene& scene) const override;
  /// Every vortical cell of every level as a hexahedron (an unstructured grid), with cell data
  /// vorticity (3) [1/s], vorticity_magnitude [1/s], level and cell_size h [m].
  bool snapshot(const rotorlab::Scene& scene, rotorlab::VtkDataset& out) const override;
  /// Levels, cell sizes and counts per level, Σ ω h³ kept, deleted far away and removed in bodies.
  void diagnostics(rotorlab::WakeDiagnostics& out) const override;
  void save_state(rotorlab::StateWriter& out) const override;
  void load_state(rotorlab::StateReader& in) override;

  // For tests and diagnostics. grid() is the finest level.
  rotorlab::vtm::Grid& grid(int level = 0) {  // may change the cells: the velocity source is rebuilt
    invalidate();
    return *levels_[static_cast<std::size_t>(level)].grid;
  }
  const rotorlab::vtm::Grid& grid(int level = 0) const { return *levels_[static_cast<std::size_t>(level)].grid; }
  int levels() const { return static_cast<int>(levels_.size()); }
  /// Σ ω h³ over all levels [m³/s].
  rotorlab::Vec3 total() const;
  /// Level that owns point x (nested levels; 0 with one level).
  int owner(const rotorlab::Vec3& x) const;
  /// Moves vorticity out of the cells its level does not own into the owning level's cells.
  void transfer();
  /// Advances the cells alone over dt with the given external velocity (no release).
  void transport(double dt, const rotorlab::ExternalVelocity& external);
  /// Marks the velocity source stale (after the cells changed); it is rebuilt when next needed.
  void invalidate() { fmm_current_ = false; }
  rotorlab::Vec3 deleted() const { return deleted_; }
  double deleted_abs() const { return deleted_abs_; }
  /// Σ ω h³ and Σ |ω| h³ removed from cells inside bodies [m³/s].
  rotorlab::Vec3 clipped() const { return clipped_; }
  double clipped_magnitude() const { return clipped_abs_; }
  /// Σ ω h³ that left through the open faces of every level's grid, and its magnitude summed face
  /// by face [m³/s] (vtm::Grid::outflow).
  rotorlab::Vec3 outflow() const;
  double outflow_abs() const;
  /// Σ Γ (b − a) of every element advance has taken in [m³/s].
  rotorlab::Vec3 deposited() const { return deposited_; }
  /// Σ |Γ| |b − a| of the same [m³/s]: the scale of the ledger.
  double deposited_abs() const { return deposited_abs_; }
  /// The vorticity ledger: deposited + stretched − deleted (far, quiet, flushed) − clipped (in
  /// bodies) − outflow − total() [m³/s]; zero to round-off, as the advection of either form, the
  /// conservative level transfer and the exact deposition keep Σ ω h³ but for what these count.
  rotorlab::Vec3 ledger_residual() const {
    return deposited_ + stretched_ - deleted_ - clipped_ - outflow() - total();
  }
  /// Σ ω h³ added by the stretching step of the advective form (`transport_form: advective`) [m³/s].
  rotorlab::Vec3 stretched() const { return stretched_; }
  int last_subcycles() const { return last_subcycles_; }
  double core() const;  ///< δ of the finest level [m]

 private:
  /// One grid level and the external velocity cached at its cells for the current wake step.
  struct Level {
    std::unique_ptr<rotorlab::vtm::Grid> grid;
    rotorlab::Points ext = rotorlab::Points(3, 0);  // external velocity at the cells, this step
    std::vector<std::uint64_t> ext_keys;            // the blocks ext was evaluated for
    std::vector<char> ext_valid;                    // per cell: ext evaluated this step
    int subcycles = 1;                              // sweeps of this level per wake step
  };
  /// A rotor's finest region: centre, radius (level_radius · R) and level.
  struct Region {
    rotorlab::Vec3 centre;
    double radius;
    int level;
  };
  void velocity_at_cells(const rotorlab::ExternalVelocity& external, bool new_step,
                         const std::vector<char>& stepping);
  int desired_level(const rotorlab::Vec3& y) const;
  std::int8_t classify(int level, const rotorlab::Vec3& x) const;
  void prolong(int level, const rotorlab::Vec3& parent, const rotorlab::Vec3& strength);
  rotorlab::Vec3 adapt_all();

  rotorlab::Params params_;  // for errors that need the scene (initialize)
  const rotorlab::Services* services_;
  double h_ = 0.0, cells_per_radius_ = 0.0, core_factor_ = 0.0, cfl_ = 0.8;
  double eps_on_ = 1e-5, eps_off_ = 1e-6, max_distance_r_ = 0.0, max_distance_ = 0.0;
  double tolerance_ = 1e-4;
  long max_cells_ = 0;
  int nlevels_ = 1;
  double level_radius_ = 1.25, cells_per_rotor_radius_ = 0.0;
  rotorlab::vtm::Limiter limiter_ = rotorlab::vtm::Limiter::Superbee;
  rotorlab::vtm::Deposition deposition_ = rotorlab::vtm::Deposition::Cell;
  rotorlab::Vec3 centre_ = rotorlab::Vec3::Zero();
  std::vector<Level> levels_;
  std::vector<Region> regions_;
  // The cells' Biot–Savart sum, built from the current ω when first needed (fmm_current_).
  mutable std::unique_ptr<rotorlab::FastBiotSavart> fmm_;
  mutable bool fmm_current_ = false;
  mutable std::mutex fmm_mutex_;
  void ensure_source() const;
  template <class A, class S>
  static void state_io(A& a, S& s);
  rotorlab::Vec3 deleted_ = rotorlab::Vec3::Zero(), clipped_ = rotorlab::Vec3::Zero();
  rotorlab::Vec3 deposited_ = rotorlab::Vec3::Zero();
  rotorlab::Vec3 stretched_ = rotorlab::Vec3::Zero();  // Σ ω h³ added by stretch() (advective form)
  bool advective_ = false;                              // transport_form: advective
  double deposited_abs_ = 0.0;
  double deleted_abs_ = 0.0;  // Σ |ω| h³ deleted (adapt_all: far and quiet blocks)
  double clipped_abs_ = 0.0, flushed_abs_ = 0.0, flush_ = 1e-8;
  rotorlab::InteriorTest interior_;  // the scene's body interior test (empty without bodies)
  bool classified_ = false;          // cells carry classes (nested levels or bodies)
  double time_external_ = 0, time_own_ = 0, time_sweep_ = 0, time_adapt_ = 0;  // [s]
  long sweeps_ = 0;
  int last_subcycles_ = 0;
  bool write_cells_csv_ = false;
  long split_sweeps_ = 0;  // sub-cycles whose sweeps were split because the velocity grew within the step
};
