// rotorlab/fast_summation.hpp — direct and fast (Cartesian FMM) Biot–Savart summation.
//
// Sources: N vortex particles (position y_j, vector strength α_j = ω_j·vol_j [m^3/s], Rosenhead–Moore
// core δ_j [m]) and/or straight vortex segments (VortexElements, with a CoreModel). Targets: M arbitrary
// points. Output: the induced velocity u(x_i) (rotorlab/biot_savart.hpp gives the kernels) and, on
// request, its gradient ∂u_a/∂x_b.
//
// direct_biot_savart() is the O(N·M) oracle: OpenMP over targets, struct-of-arrays inner loops that the
// compiler vectorises.
//
// FastBiotSavart is a Cartesian fast multipole method (docs/fast_summation.md):
//   ψ(x) = (1/4π) Σ_j α_j G(x − y_j), G(r) = (|r|² + δ²)^{-1/2}, u = ∇ × ψ, ∇u from the Hessian of ψ;
//   Taylor expansions of G to total order p (multipoles M_n = Σ α b^n/n!, locals L_m = D^m ψ),
//   derivatives of G from the recurrence of Lindsay & Krasny 2001 (JCP 172:879, eq. 18), which holds for
//   the regularised kernel too; dual-tree traversal with the multipole acceptance criterion
//   (R_target + R_source) < θ·d (Dehnen 2002, JCP 179:27) over two adaptive octrees (sources and
//   targets may differ); exact P2P in the near field with the same kernels as the direct sum.
// Error control: the user gives a relative tolerance; order p and θ come from a calibrated table (or are
// set explicitly). Two further admissibility conditions keep the far field within the tolerance when
// cores differ: a source cell whose δ² spread is Δ is accepted only at clearance h with
// 1.5 Δ/h² ≤ tol (its far field uses the cell's mean δ²), and segments with core rc are accepted only
// where the core model differs from the singular line by less than tol (Vatistas: h ≥ rc (2 tol)^{-1/4},
// Scully: h ≥ rc tol^{-1/2}, cut-off: h ≥ rc).
// Segments: the near field is the exact segment formula with its core; the far field uses the segment's
// exact multipole moments, computed with ⌊p/2⌋+1 Gauss–Legendre points along it (exact for degree p).
// Precision: for tolerances ≥ 1e-5 the near field and the M2L run in single precision, with
// coordinates relative to the target cell and each translation scaled by its own distance (G is
// homogeneous of degree −1), so the result does not depend on the length unit; below 1e-5, double.
// Mutual near field: when the targets are the particle sources themselves (same points, same order)
// in single precision without gradients, the traversal of the one tree is symmetric (a cell pair
// and its mirror get the same decision; Dehnen 2002, §3), and a near pair of leaves whose particles
// all share one δ² is summed once for both directions (Newton's third law: u_i gets w α_j × r and
// u_j gets w r × α_i with r = x_i − x_j and w = (|r|² + δ²)^{-3/2} shared), 30 instead of 2 × 21
// vector operations per 16 pairs.
// Parallelism: target cells below a fixed cut are traversed independently (OpenMP dynamic schedule);
// every target is written by one task in a fixed order, and the mutual near field runs in a fixed
// number of chunks whose reverse sums are added in chunk order, so results are bitwise identical for
// any number of threads.
#pragma once
#include <memory>

#include "rotorlab/biot_savart.hpp"
#include "rotorlab/export.hpp"
#include "rotorlab/types.hpp"

namespace rotorlab {

/// Velocity gradients of M targets: column i holds J(a,b) = ∂u_a/∂x_b at index a + 3b [1/s]
/// (Eigen::Map<Mat3>(g.col(i).data()) is the 3×3 matrix).
using Gradients = Eigen::Matrix<double, 9, Eigen::Dynamic>;

/// The vortex sources of one evaluation. Either part may be empty.
struct BiotSavartSources {
  Points particle_position = Points(3, 0);  ///< y_j [m]
  Points particle_strength = Points(3, 0);  ///< α_j = ω_j vol_j [m^3/s]
  Eigen::VectorXd particle_core;            ///< Rosenhead–Moore δ_j [m]; empty = all 0 (singular)
  VortexElements segments;                  ///< straight segments; core(i) = rc [m] (0 = default)
  CoreModel segment_model = CoreModel::kVatistas;
  double segment_default_core = 0.0;        ///< rc used where segments.core(i) == 0 [m]
  std::size_t particle_count() const { return static_cast<std::size_t>(particle_position.cols()); }
  std::size_t segment_count() const { return segments.size(); }
};

/// Settings of the fast method. The default keeps the rel. L2 velocity error ≲ 5e-5 (uniform, wake).
struct FastSummationOptions {
  double tolerance = 1e-4;  ///< target relative L2 error of the velocity [-]
  int order = 0;            ///< expansion order p (2..12); 0 = from tolerance
  double theta = 0.0;       ///< opening angle of the acceptance criterion (0..1); 0 = from tolerance
  int source_leaf_size = 0; ///< max sources per leaf; 0 = default
  int target_leaf_size = 0; ///< max targets per leaf; 0 = default
};

/// What one fast evaluation did (for benchmarks and logs).
struct FastSummationStats {
  int order = 0;
  double theta = 0.0;
  long long m2l = 0;           ///< multipole-to-local translations
  long long p2p_pairs = 0;     ///< near-field source–target pairs
  long long mutual_pairs = 0;  ///< of which summed for both directions at once (each counted twice)
  double build_s = 0.0;        ///< source tree and multipoles [s]
  double evaluate_s = 0.0;     ///< target tree, traversal, locals and near field [s]
};

/// Oracle: adds the velocity induced by every source at every target to velocity (3×M); if gradient is
/// not null it must be 9×M and receives ∂u/∂x the same way.
ROTORLAB_API void direct_biot_savart(const BiotSavartSources& sources, PointsIn targets,
                                     PointsOut velocity, Gradients* gradient = nullptr);

/// Cartesian FMM over a fixed set of sources: the source tree and multipoles are built once in the
/// constructor; evaluate() may then be called for any number of target sets (thread-safe, const).
class ROTORLAB_API FastBiotSavart {
 public:
  FastBiotSavart(const BiotSavartSources& sources, const FastSummationOptions& options = {});
  ~FastBiotSavart();
  FastBiotSavart(FastBiotSavart&&) noexcept;
  FastBiotSavart& operator=(FastBiotSavart&&) noexcept;

  /// Adds u (and ∂u/∂x when gradient is not null, 9×M) at the M targets.
  void evaluate(PointsIn targets, PointsOut velocity, Gradients* gradient = nullptr,
                FastSummationStats* stats = nullptr) const;

  int order() const;     ///< the expansion order in use
  double theta() const;  ///< the opening angle in use

  struct Impl;  ///< opaque (defined in the kernel's sources)

 private:
  std::unique_ptr<Impl> impl_;
};

/// One-shot convenience: FastBiotSavart(sources, options).evaluate(targets, velocity, gradient, stats).
ROTORLAB_API void fast_biot_savart(const BiotSavartSources& sources, PointsIn targets,
                                   PointsOut velocity, const FastSummationOptions& options = {},
                                   Gradients* gradient = nullptr, FastSummationStats* stats = nullptr);

}  // namespace rotorlab
