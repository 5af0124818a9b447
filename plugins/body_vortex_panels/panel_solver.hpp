// panel_solver.hpp — constant-strength vortex-ring panel method for rigid bodies and lifting
// surfaces, with a Kutta wake, unsteady Bernoulli pressure and loads.
//
// Concept (reference study §2.3; Katz & Plotkin 2001, ch. 9–13; Hess & Smith 1967). Each panel j
// carries a closed vortex ring of circulation Γ_j along its vertex loop (right-handed about the
// outward normal), which is a constant-strength doublet panel of strength Γ_j. Zero normal flow at
// every centroid x_i (eq. 2.1):
//     Σ_j a_ij Γ_j = −(V_onset)_i · n_i,   a_ij = n_i · v_j(x_i),
// with v_j the Biot–Savart velocity of ring j at unit strength and V_onset the freestream plus
// every other velocity source (wake, blades, other bodies). The body is rigid, so [a_ij] is built
// and LU-factorised (Eigen PartialPivLU) once; each step is one back-substitution (eq. 2.2).
//
// Closed bodies. On a closed surface a uniform Γ cancels on every shared edge and induces nothing,
// so [a_ij] has a null vector per closed component. The system is bordered: per closed component
// c one unknown λ_c is added to its rows (a uniform normal "leak", ≈ 0 for a divergence-free onset,
// reported by leak()) and one row fixes the gauge Σ_{j∈c} A_j Γ_j = 0. The bordered matrix is
// regular; the gauge only shifts Γ by a constant, which changes no velocity and no load.
//
// Kutta condition. Along each marked trailing edge (a → b traversed by panel `pos`, b → a by
// `neg`) a wake ring (b, a, a + L d, b + L d) of strength Γ_W = Γ_pos − Γ_neg is attached, so the
// net vortex on the edge vanishes (the study: "the panel segments at the trailing edge are
// required to reproduce a vortex of vanishing strength"). Its influence is folded into the
// columns of pos and neg, so the Kutta condition is implicit and the matrix stays constant.
// `steady`: L is long (default 50 body sizes) and the body owns its straight wake; nothing is
// released. `shed`: L is a short attached row; after each solve the body releases a ring of
// strength Γ_W continuing it over |V∞|Δt downstream (VortexElements) for the wake model.
//
// Surface velocity and near field. With the flow inside a closed body at rest, the outer
// potential is φ = C(t) − Γ (the doublet jump) and the outer tangential velocity is u = −∇_s Γ,
// the equivalent vortex sheet γ = n × ∇_s Γ of the rings. The discrete Neumann solution leaves a
// small interior flow (first order in the panel size: 13 % of V∞ inside a 6:1 spheroid with 32
// axial panels), so the default `interior_corrected` adds it back:
//     u_i = V_onset,i + Σ_j v_j(x_i − d_i n_i) Γ_j − ∇_s Γ_i     (tangential part),
// with the probe depth d_i = probe_depth × longest panel edge, capped at 40 % of the local
// thickness. `sheet_jump` uses −∇_s Γ alone; `principal_value` sums all rings at the centroid plus
// the onset and adds the panel's own sheet, −½ ∇_s Γ (the study's near-field
// correction). ∇_s Γ is a weighted least-squares fit over edge neighbours in the tangent plane
// (neighbours across a Kutta edge are excluded). Off the body, ring edges are regularised,
//     v = Γ/(4π) (r1 × r2)(r0 · (r1/|r1| − r2/|r2|)) / (|r1 × r2|² + δ² |r0|²),
// with δ = core_fraction × panel size, so wake elements and blades passing within a panel of the
// surface see a smooth sheet instead of line singularities.
//
// Pressure (unsteady Bernoulli, eq. 2.3): p − p∞ = ½ρ(|V∞|² − |u|²) − ρ ∂φ/∂t with
// ∂φ/∂t = −(Γ^n − Γ^{n−1})/Δt, which includes the unsteady potential of the onset (wake, blades).
// The spatially uniform part C'(t) cannot be recovered from velocities alone; the gauge makes the
// area mean of ∂φ/∂t zero, which changes no force or moment on a closed body.
// Loads: F = −Σ_i (p_i − p∞) A_i n_i, M = Σ_i (x_i − x_ref) × F_i.
#pragma once
#include <rotorlab/state.hpp>
#include "panel_mesh.hpp"

#include <Eigen/LU>

#include <rotorlab/fast_summation.hpp>

#include <memory>
#include <mutex>

namespace rotorlab::panels {

enum class WakeMode { Steady, Shed };
enum class SurfaceVelocity { InteriorCorrected, SheetJump, PrincipalValue };

struct SolverOptions {
  WakeMode wake = WakeMode::Steady;
  Vec3 wake_direction = Vec3::UnitX();  ///< direction of the Kutta wake (freestream)
  double wake_length = 0.0;             ///< [m]; 0: 50 body sizes (steady), one TE panel (shed)
  double core_fraction = 0.1;           ///< off-body regularisation δ / panel size [-]
  SurfaceVelocity surface_velocity = SurfaceVelocity::InteriorCorrected;
  double probe_depth = 1.0;             ///< interior probe depth / panel size (interior_corrected)
  double density = 1.225;               ///< ρ [kg/m^3]
  Vec3 freestream = Vec3::Zero();       ///< V∞ in Bernoulli [m/s]
};

/// Unit-strength Biot–Savart velocity of the segment a → b at p, regularised by δ² (see above).
Vec3 segment_velocity(const Vec3& p, const Vec3& a, const Vec3& b, double delta2);

class PanelSolver {
 public:
  PanelSolver(PanelMesh mesh, const SolverOptions& options);

  const PanelMesh& mesh() const { return mesh_; }
  const PanelGeometry& geometry() const { return geom_; }
  const Points& control_points() const { return geom_.centroid; }
  int size() const { return mesh_.size(); }

  /// Solves for `onset` at the centroids; dt > 0 enables the unsteady term (from the 2nd call).
  void solve(PointsIn onset, double dt);
  /// Adds the velocity of the rings (and the body-owned wake) at `points`.
  void add_induced_velocity(PointsIn points, PointsOut out) const;
  /// Shed mode: appends the ring continuing the attached wake row over `length` downstream.
  void release(VortexElements& out, double length) const;

  const Eigen::VectorXd& gamma() const { return gamma_; }            ///< [m^2/s]
  const Eigen::VectorXd& pressure() const { return dp_; }            ///< p − p∞ [Pa]
  const Eigen::VectorXd& dphi_dt() const { return dphi_dt_; }        ///< [m^2/s^2]
  const Points& surface_velocity() const { return u_; }              ///< [m/s]
  /// Wake-ring strengths Γ_pos − Γ_neg, one per trailing edge [m^2/s].
  Eigen::VectorXd wake_strength() const;
  Vec3 force() const;
  Vec3 moment(const Vec3& about) const;
  double leak() const { return leak_; }  ///< max |λ_c| [m/s]
  double wake_length() const { return wake_len_; }
  /// Checkpoint: the strengths (this and the previous solve), pressures and surface velocities;
  /// the fast-summation tree is rebuilt when next needed.
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

 private:
  struct Edge { int a, b; double delta2; std::vector<std::pair<int, double>> coef; };
  void build_wake();
  template <class A, class S>
  static void state_io(A& a, S& s);
  void build_matrix();
  void build_gradient();
  void build_edges();
  Vec3 ring_velocity(const Vec3& p, int panel) const;
  void build_probe_depth();
  Vec3 wake_ring_velocity(const Vec3& p, int k) const;

  PanelMesh mesh_;
  PanelGeometry geom_;
  SolverOptions opt_;
  double wake_len_ = 0.0;
  std::vector<std::array<Vec3, 4>> wake_rings_;  ///< one per trailing edge
  std::vector<int> closed_;                      ///< closed component ids (bordered)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd probe_depth_;                  ///< interior probe depth per panel [m]
  Eigen::MatrixXd pv_;                           ///< 3N × N ring velocities at the probes
  std::vector<std::vector<std::pair<int, Vec3>>> grad_;
  std::vector<Vec3> ev_;                          ///< vertex positions (edges + wake tips)
  std::vector<Edge> edges_;
  Eigen::VectorXd edge_gamma_;
  // Many-point evaluations (a VTM grid: 1e5 cells × 1e4 edges) use the kernel's fast summation
  // over the edges (Scully core δ, the same kernel as segment_velocity; relative L2 tolerance
  // kFastTolerance, exact segments in its near field), built from the current edge strengths
  // when first needed after a solve.
  static constexpr double kFastWork = 2e6;
  static constexpr double kFastTolerance = 1e-5;
  mutable std::unique_ptr<FastBiotSavart> fast_;
  mutable std::mutex fast_mutex_;
  Eigen::VectorXd gamma_, gamma_prev_, dp_, dphi_dt_;
  Points u_;
  bool have_prev_ = false;
  double leak_ = 0.0;
};

}  // namespace rotorlab::panels
