// velocity/fmm_impl.hpp — internal state of FastBiotSavart (private; shared by its two sources).
#pragma once
#include <vector>

#include "rotorlab/fast_summation.hpp"
#include "velocity/expansion.hpp"
#include "velocity/huge_alloc.hpp"
#include "velocity/octree.hpp"
#include "velocity/p2p.hpp"

namespace rotorlab {
namespace velocity {

/// Resolved options of the fast method.
struct Settings {
  int order;
  double theta;
  double tolerance;
  int source_leaf;
  int target_leaf;
  bool single;  ///< near field and M2L in float, per-pair M2L order (tolerance ≥ kSingleTolerance)
};

/// Smallest tolerance at which the near field and the M2L run in single precision (below it, double).
/// Float sums carry ~1e-7 relative rounding (measured: docs/fast_summation.md), 100× below 1e-5.
constexpr double kSingleTolerance = 1e-5;

/// One kind of source (particles or segments): its tree, multipoles and per-cell far-field data.
struct SourceTree {
  Octree tree;
  HugeVector<double> multipole;   ///< 3·Expansion::size() per cell
  /// Single-precision copy for the float M2L: M_n / R^{|n|} with R the cell's radius (so every entry
  /// is bounded by Σ|α|), 3·size() padded to a multiple of 16 per cell (Expansion::stride_f32()).
  HugeVector<float> multipole_f;
  std::vector<double> scale;      ///< R per cell (multipole_f = M_n / R^{|n|})
  std::vector<double> delta2;     ///< far-field δ² per cell (mean over its particles; 0 for segments)
  std::vector<double> clear2;     ///< minimum squared clearance for the far field, per cell
  /// δ² of the cell's particles where they all have the same δ², NaN otherwise (particles only):
  /// two leaves with equal values may be summed mutually (the kernel is then symmetric).
  std::vector<double> uniform_d2;
  bool empty() const { return tree.cells.empty(); }
};

}  // namespace velocity

struct FastBiotSavart::Impl {
  velocity::Settings set;
  velocity::Expansion exp;
  velocity::ParticleSoA particles;
  velocity::ParticleF32 particles_f;  ///< float near-field copy (single precision only)
  velocity::SegmentSoA segments;
  velocity::SourceTree ptree, stree;
  double build_s = 0.0;

  Impl(const BiotSavartSources& src, const FastSummationOptions& o);
  void build_particles(const BiotSavartSources& src);
  void make_particles_f32();
  void build_segments(const BiotSavartSources& src);
  template <class LeafFn>
  void upward(velocity::SourceTree& st, LeafFn&& leaf);
  void evaluate(PointsIn targets, PointsOut velocity, Gradients* gradient,
                FastSummationStats* stats) const;
};

}  // namespace rotorlab
