// velocity/direct_summation.cpp — the O(N·M) oracle and the source layout shared with the FMM.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "rotorlab/fast_summation.hpp"
#include "velocity/source_arrays.hpp"

namespace rotorlab {
namespace velocity {

void check_sources(const BiotSavartSources& s) {
  const auto n = s.particle_position.cols();
  if (s.particle_strength.cols() != n)
    throw std::invalid_argument("BiotSavartSources: particle_strength has " +
                                std::to_string(s.particle_strength.cols()) + " columns, expected " +
                                std::to_string(n) + " (one per particle_position column)");
  if (s.particle_core.size() != 0 && s.particle_core.size() != n)
    throw std::invalid_argument("BiotSavartSources: particle_core has " +
                                std::to_string(s.particle_core.size()) + " entries, expected 0 or " +
                                std::to_string(n));
  if (s.particle_core.size() != 0 && (s.particle_core.array() < 0.0).any())
    throw std::invalid_argument("BiotSavartSources: particle_core must be >= 0");
  const auto m = s.segments.gamma.size();
  if (s.segments.start.cols() != m || s.segments.end.cols() != m ||
      (s.segments.core.size() != 0 && s.segments.core.size() != m))
    throw std::invalid_argument("BiotSavartSources: segments.start, end, gamma and core must have " +
                                std::to_string(m) + " entries each");
  if (s.segment_default_core < 0.0 ||
      (s.segments.core.size() != 0 && (s.segments.core.array() < 0.0).any()))
    throw std::invalid_argument("BiotSavartSources: segment core radii must be >= 0");
  if (!s.particle_position.allFinite() || !s.particle_strength.allFinite() ||
      !s.segments.start.allFinite() || !s.segments.end.allFinite() || !s.segments.gamma.allFinite())
    throw std::invalid_argument("BiotSavartSources: positions and strengths must be finite");
}

ParticleSoA make_particles(const BiotSavartSources& s, const HugeVector<int>* order) {
  ParticleSoA p;
  const int n = static_cast<int>(s.particle_position.cols());
  p.resize(n);
  const bool has_core = s.particle_core.size() == n;
#pragma omp parallel for schedule(static) if (n > 20000)
  for (int i = 0; i < n; ++i) {
    const int j = order ? (*order)[i] : i;
    p.x[i] = s.particle_position(0, j);
    p.y[i] = s.particle_position(1, j);
    p.z[i] = s.particle_position(2, j);
    p.ax[i] = s.particle_strength(0, j);
    p.ay[i] = s.particle_strength(1, j);
    p.az[i] = s.particle_strength(2, j);
    p.d2[i] = has_core ? s.particle_core(j) * s.particle_core(j) : 0.0;
  }
  return p;
}

SegmentSoA make_segments(const BiotSavartSources& s, const HugeVector<int>* order) {
  SegmentSoA g;
  const int n = static_cast<int>(s.segments.size());
  g.resize(n);
  g.model = s.segment_model;
  const bool has_core = s.segments.core.size() == n;
  for (int i = 0; i < n; ++i) {
    const int j = order ? (*order)[i] : i;
    g.ax[i] = s.segments.start(0, j);
    g.ay[i] = s.segments.start(1, j);
    g.az[i] = s.segments.start(2, j);
    g.bx[i] = s.segments.end(0, j);
    g.by[i] = s.segments.end(1, j);
    g.bz[i] = s.segments.end(2, j);
    g.gamma[i] = s.segments.gamma(j);
    const double rc = has_core ? s.segments.core(j) : 0.0;
    g.core[i] = rc > 0.0 ? rc : s.segment_default_core;
  }
  return g;
}

void check_outputs(PointsIn targets, PointsOut velocity, const Gradients* gradient) {
  if (velocity.cols() != targets.cols())
    throw std::invalid_argument("Biot-Savart: velocity has " + std::to_string(velocity.cols()) +
                                " columns for " + std::to_string(targets.cols()) + " targets");
  if (gradient != nullptr && gradient->cols() != targets.cols())
    throw std::invalid_argument("Biot-Savart: gradient has " + std::to_string(gradient->cols()) +
                                " columns for " + std::to_string(targets.cols()) + " targets");
}

}  // namespace velocity

void direct_biot_savart(const BiotSavartSources& sources, PointsIn targets, PointsOut velocity,
                        Gradients* gradient) {
  using namespace velocity;
  check_sources(sources);
  check_outputs(targets, velocity, gradient);
  const ParticleSoA p = make_particles(sources, nullptr);
  const SegmentSoA g = make_segments(sources, nullptr);
  const int m = static_cast<int>(targets.cols());
  const int np = p.size();
  // Blocks of targets sweep cache-sized tiles of sources: the sum is compute-bound, not memory-bound.
  constexpr int kTargetBlock = 16;
  constexpr int kSourceTile = 4096;
  const int nblock = (m + kTargetBlock - 1) / kTargetBlock;
#pragma omp parallel for schedule(dynamic, 1)
  for (int b = 0; b < nblock; ++b) {
    const int i0 = b * kTargetBlock;
    const int i1 = std::min(m, i0 + kTargetBlock);
    double u[kTargetBlock][3] = {};
    double gr[kTargetBlock][9] = {};
    for (int j0 = 0; j0 < np; j0 += kSourceTile) {
      const int j1 = std::min(np, j0 + kSourceTile);
      for (int i = i0; i < i1; ++i) {
        const double x = targets(0, i), y = targets(1, i), z = targets(2, i);
        if (gradient)
          p2p_particles_gradient(p, j0, j1, x, y, z, u[i - i0], gr[i - i0]);
        else
          p2p_particles(p, j0, j1, x, y, z, u[i - i0]);
      }
    }
    for (int i = i0; i < i1; ++i) {
      // Velocity only: the struct-of-arrays loop that vectorises (the FMM's segment near field);
      // with the gradient, the per-segment closed form of rotorlab/biot_savart.hpp.
      if (gradient)
        p2p_segments(g, 0, g.size(), targets(0, i), targets(1, i), targets(2, i), u[i - i0],
                     gr[i - i0]);
      else
        p2p_segments_velocity(g, 0, g.size(), targets(0, i), targets(1, i), targets(2, i), u[i - i0]);
      for (int k = 0; k < 3; ++k) velocity(k, i) += u[i - i0][k];
      if (gradient)
        for (int k = 0; k < 9; ++k) (*gradient)(k, i) += gr[i - i0][k];
    }
  }
}

}  // namespace rotorlab
