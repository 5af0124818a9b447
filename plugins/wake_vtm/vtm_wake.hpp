// vtm_wake.hpp — the Vorticity Transport Model wake (plugin `wake_vtm`, model `vtm`).
//
// Concept (Brown 2000, AIAA J 38(1):57; Brown & Line 2005, AIAA J 43(7):1434; reference study §2.6):
// the wake is the vorticity field ω on a sparse Cartesian grid that exists only where there is
// vorticity (no outer boundary), advanced by the inviscid vorticity transport equation
//   ∂ω/∂t + u·∇ω − ω·∇u = S,
// written in conservative form ∂ω/∂t = ∇ × (u × ω) + S and solved by dimensionally split WAF sweeps
// with a Superbee limiter (vtm_grid.hpp, vtm_operator.hpp). The velocity is the Biot–Savart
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
// Limits of this version (docs/vtm.md): one grid level (no coarsening with distance; far vorticity
// is deleted beyond max_distance), no divergence cleaning, no viscous term.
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
  void write_output(const std::string& dir, const rotorlab::Scene& scene) const override;

  // For tests and diagnostics.
  rotorlab::vtm::Grid& grid() {  // may change the cells: the velocity source is rebuilt
    invalidate();
    return *grid_;
  }
  const rotorlab::vtm::Grid& grid() const { return *grid_; }
  /// Advances the cells alone over dt with the given external velocity (no release).
  void transport(double dt, const rotorlab::ExternalVelocity& external);
  /// Marks the velocity source stale (after the cells changed); it is rebuilt when next needed.
  void invalidate() { fmm_current_ = false; }
  rotorlab::Vec3 deleted() const { return deleted_; }
  int last_subcycles() const { return last_subcycles_; }
  double core() const;

 private:
  void velocity_at_cells(const rotorlab::ExternalVelocity& external, bool new_step);
  rotorlab::Points ext_ = rotorlab::Points(3, 0);  // external velocity at the cells, this step
  std::vector<std::uint64_t> ext_keys_;            // the blocks ext_ was evaluated for
  std::vector<char> ext_valid_;                    // per cell: ext_ evaluated this step

  const rotorlab::Services* services_;
  double h_ = 0.0, cells_per_radius_ = 0.0, core_factor_ = 0.0, cfl_ = 0.8;
  double eps_on_ = 1e-5, eps_off_ = 1e-6, max_distance_r_ = 0.0, max_distance_ = 0.0;
  double tolerance_ = 1e-4;
  long max_cells_ = 0;
  rotorlab::vtm::Limiter limiter_ = rotorlab::vtm::Limiter::Superbee;
  rotorlab::vtm::Deposition deposition_ = rotorlab::vtm::Deposition::Cell;
  rotorlab::Vec3 centre_ = rotorlab::Vec3::Zero();
  std::unique_ptr<rotorlab::vtm::Grid> grid_;
  // The cells' Biot–Savart sum, built from the current ω when first needed (fmm_current_).
  mutable std::unique_ptr<rotorlab::FastBiotSavart> fmm_;
  mutable bool fmm_current_ = false;
  mutable std::mutex fmm_mutex_;
  void ensure_source() const;
  rotorlab::Vec3 deleted_ = rotorlab::Vec3::Zero();
  long sweeps_ = 0;
  int last_subcycles_ = 0;
};
