// velocity/fast_summation.cpp — FastBiotSavart construction: option resolution, source trees and the
// upward pass (P2M, M2M). Method and error control: rotorlab/fast_summation.hpp.
#include "rotorlab/fast_summation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "velocity/fmm_impl.hpp"
#include "velocity/source_arrays.hpp"

namespace rotorlab {

using velocity::Cell;
using velocity::SourceTree;

namespace {

// Order and opening angle per tolerance, calibrated on uniform and wake sets (docs/fast_summation.md).
velocity::Settings resolve(const FastSummationOptions& o) {
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
    throw std::invalid_argument("FastSummationOptions: tolerance must be in (0, 1), got " +
                                std::to_string(o.tolerance));
  if (o.order != 0 && (o.order < 2 || o.order > 12))
    throw std::invalid_argument("FastSummationOptions: order must be 0 (auto) or 2..12, got " +
                                std::to_string(o.order));
  if (o.theta != 0.0 && !(o.theta > 0.0 && o.theta < 1.0))
    throw std::invalid_argument("FastSummationOptions: theta must be 0 (auto) or in (0, 1), got " +
                                std::to_string(o.theta));
  // Measured rel. L2 velocity errors at N = 1e5 (uniform random strengths, the harder of the two
  // sets; docs/fast_summation.md): (9, 0.65) 2.4e-4 (2.5e-4 at N = 1e6), (9, 0.6) 1.05e-4 (1.2e-4),
  // (9, 0.55) 4.0e-5 (4.6e-5), (8, 0.4) 5.3–5.7e-6. Each row keeps the measured error at or below
  // about half its tolerance at the smallest cost found by a (p, θ) scan (fifth session: the old
  // 1e-3 and 3e-4 rows (6, 0.5) and (7, 0.5) were slower than (9, 0.55) itself). At 1e-5, (12, 0.55)
  // is 8 % faster for particles onto themselves but 6 % slower for its main user, the blade lattice
  // (a few thousand segments onto ~1e5 wake cells, where the L2P at p = 12 dominates), so it stays.
  struct Row {
    double tolerance;
    int order;
    double theta;
  };
  static constexpr Row kTable[] = {{1e-3, 9, 0.65}, {3e-4, 9, 0.6},  {1e-4, 9, 0.55},
                                   {1e-5, 8, 0.4},  {1e-6, 10, 0.4}, {1e-7, 12, 0.35},
                                   {0.0, 12, 0.3}};
  const Row* row = kTable;
  while (row->tolerance > o.tolerance) ++row;
  velocity::Settings s;
  s.tolerance = o.tolerance;
  s.order = o.order ? o.order : row->order;
  s.theta = o.theta > 0.0 ? o.theta : row->theta;
  s.source_leaf = o.source_leaf_size > 0 ? o.source_leaf_size : 64;
  s.target_leaf = o.target_leaf_size > 0 ? o.target_leaf_size : 64;
  s.single = o.tolerance >= velocity::kSingleTolerance;
  return s;
}

// Nodes on [0, 1] and weights summing to 1 (Newton iteration on the Legendre polynomial P_n).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.5);
  w.assign(n, 1.0);
  if (n == 1) return;
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = 0.5 * (1.0 - t);
    w[i] = 1.0 / ((1.0 - t * t) * dp * dp);
  }
}

}  // namespace

FastBiotSavart::Impl::Impl(const BiotSavartSources& src, const FastSummationOptions& o)
    : set(resolve(o)), exp(set.order) {
  const auto t0 = std::chrono::steady_clock::now();
  velocity::check_sources(src);
  build_particles(src);
  build_segments(src);
  build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Deepest level first; leaf(cell, M, scratch) forms a leaf's multipole, parents use M2M.
template <class LeafFn>
void FastBiotSavart::Impl::upward(SourceTree& st, LeafFn&& leaf) {
  const int nc = exp.size();
  // Sized without zeroing; each cell zeroes its own multipole in the parallel loop below (cache-hot).
  st.multipole.resize(st.tree.cells.size() * 3 * nc);
  for (int l = static_cast<int>(st.tree.levels.size()) - 1; l >= 0; --l) {
    const std::vector<int>& cells = st.tree.levels[l];
    const int n = static_cast<int>(cells.size());
#pragma omp parallel
    {
      std::vector<double> scratch(std::max(nc + 1, exp.m2m_scratch()));
#pragma omp for schedule(dynamic, 16)
      for (int k = 0; k < n; ++k) {
        const Cell& c = st.tree.cells[cells[k]];
        double* M = st.multipole.data() + static_cast<std::size_t>(cells[k]) * 3 * nc;
        std::fill_n(M, 3 * nc, 0.0);
        if (c.leaf()) {
          leaf(c, M, scratch.data());
          continue;
        }
        // Octree children: at most 8, all in one SIMD batch.
        const double* child[8];
        double dx[8], dy[8], dz[8];
        for (int i = 0; i < c.nchild; ++i) {
          const Cell& cc = st.tree.cells[c.child + i];
          child[i] = st.multipole.data() + static_cast<std::size_t>(c.child + i) * 3 * nc;
          dx[i] = cc.centre[0] - c.centre[0];
          dy[i] = cc.centre[1] - c.centre[1];
          dz[i] = cc.centre[2] - c.centre[2];
        }
        exp.m2m_children(child, dx, dy, dz, c.nchild, M, scratch.data());
      }
    }
  }
  if (!set.single) return;
  const int stride = exp.stride_f32();
  const int ncell = static_cast<int>(st.tree.cells.size());
  st.multipole_f.resize(static_cast<std::size_t>(ncell) * stride);
  st.scale.resize(ncell);
  const double floor = std::max(1e-6 * st.tree.cells[0].radius, 1e-30);
#pragma omp parallel for schedule(static, 64)
  for (int c = 0; c < ncell; ++c) {
    // A cell whose items coincide has radius 0 and exactly zero higher moments; any finite scale
    // then works, and 1e-6 of the root radius keeps R^{-|n|} finite (0·∞ would give NaN).
    const double R = std::max(st.tree.cells[c].radius, floor);
    st.scale[c] = R;
    exp.to_scaled_f32(st.multipole.data() + static_cast<std::size_t>(c) * 3 * nc, R,
                      st.multipole_f.data() + static_cast<std::size_t>(c) * stride);
  }
}

void FastBiotSavart::Impl::build_particles(const BiotSavartSources& src) {
  if (src.particle_count() == 0) return;
  ptree.tree = velocity::build_octree(src.particle_position, nullptr, set.source_leaf);
  particles = velocity::make_particles(src, &ptree.tree.order);
  const std::size_t ncell = ptree.tree.cells.size();
  ptree.delta2.assign(ncell, 0.0);
  ptree.clear2.assign(ncell, 0.0);
  ptree.uniform_d2.assign(ncell, 0.0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t c = 0; c < ncell; ++c) {
    const Cell& cell = ptree.tree.cells[c];
    double lo = HUGE_VAL, hi = -HUGE_VAL, sum = 0.0;
    for (int i = cell.begin; i < cell.begin + cell.count; ++i) {
      lo = std::min(lo, particles.d2[i]);
      hi = std::max(hi, particles.d2[i]);
      sum += particles.d2[i];
    }
    ptree.delta2[c] = sum / cell.count;
    // Far field with the mean δ²: the relative kernel error ≈ 1.5 Δ/h² stays below the tolerance.
    ptree.clear2[c] = 1.5 * (hi - lo) / set.tolerance;
    ptree.uniform_d2[c] = lo == hi ? lo : std::numeric_limits<double>::quiet_NaN();
  }
  if (set.single) make_particles_f32();
  upward(ptree, [this](const Cell& c, double* M, double* scratch) {
    const int i = c.begin;
    exp.p2m_particles(particles.x.data() + i, particles.y.data() + i, particles.z.data() + i,
                      particles.ax.data() + i, particles.ay.data() + i, particles.az.data() + i,
                      c.count, c.centre, kInvFourPi, M, scratch);
  });
}

// Anchors: each leaf's ancestor two levels up (depth-first, with the path from the root on a stack).
void FastBiotSavart::Impl::make_particles_f32() {
  velocity::ParticleF32& f = particles_f;
  const int n = particles.size();
  for (auto* v : {&f.x, &f.y, &f.z, &f.ax, &f.ay, &f.az, &f.d2}) v->resize(n);
  f.run.resize(n);
  f.anchor_id.resize(n);
  f.anchor.clear();
  const auto& cells = ptree.tree.cells;
  std::vector<int> anchor_slot(cells.size(), -1), path;
  std::vector<std::pair<int, int>> stack{{0, 0}};  // (cell, depth)
  std::vector<std::pair<int, int>> leaves;         // (leaf, anchor slot) in depth-first order
  while (!stack.empty()) {
    const auto [c, depth] = stack.back();
    stack.pop_back();
    path.resize(depth);
    path.push_back(c);
    const Cell& C = cells[c];
    if (!C.leaf()) {
      for (int k = C.child + C.nchild - 1; k >= C.child; --k) stack.push_back({k, depth + 1});
      continue;
    }
    const int a = path[std::max(0, depth - 2)];
    if (anchor_slot[a] < 0) {
      anchor_slot[a] = static_cast<int>(f.anchor.size() / 3);
      for (int k = 0; k < 3; ++k) f.anchor.push_back(cells[a].centre[k]);
    }
    leaves.push_back({c, anchor_slot[a]});
  }
  // The per-particle part in parallel (leaves are disjoint ranges).
  const int nleaf = static_cast<int>(leaves.size());
#pragma omp parallel for schedule(static)
  for (int q = 0; q < nleaf; ++q) {
    const Cell& C = cells[leaves[q].first];
    const int id = leaves[q].second;
    const double* ac = f.anchor.data() + 3 * id;
    for (int i = C.begin; i < C.begin + C.count; ++i) {
      f.anchor_id[i] = id;
      f.x[i] = static_cast<float>(particles.x[i] - ac[0]);
      f.y[i] = static_cast<float>(particles.y[i] - ac[1]);
      f.z[i] = static_cast<float>(particles.z[i] - ac[2]);
      f.ax[i] = static_cast<float>(particles.ax[i]);
      f.ay[i] = static_cast<float>(particles.ay[i]);
      f.az[i] = static_cast<float>(particles.az[i]);
      f.d2[i] = static_cast<float>(particles.d2[i]);
    }
  }
  for (int i = n - 1; i >= 0; --i)
    f.run[i] = (i + 1 < n && f.anchor_id[i + 1] == f.anchor_id[i]) ? f.run[i + 1] : i + 1;
}

void FastBiotSavart::Impl::build_segments(const BiotSavartSources& src) {
  const int n = static_cast<int>(src.segment_count());
  if (n == 0) return;
  const Points mid = 0.5 * (src.segments.start + src.segments.end);
  std::vector<double> half(n);
  for (int i = 0; i < n; ++i)
    half[i] = 0.5 * (src.segments.end.col(i) - src.segments.start.col(i)).norm();
  stree.tree = velocity::build_octree(mid, half.data(), set.source_leaf);
  segments = velocity::make_segments(src, &stree.tree.order);
  // Core model versus the singular line far away: Vatistas 1 − f ≈ (rc/h)^4/2, Scully ≈ (rc/h)^2.
  double kappa = 1.0;
  if (segments.model == CoreModel::kVatistas) kappa = std::pow(2.0 * set.tolerance, -0.25);
  if (segments.model == CoreModel::kScully) kappa = 1.0 / std::sqrt(set.tolerance);
  const std::size_t ncell = stree.tree.cells.size();
  stree.delta2.assign(ncell, 0.0);
  stree.clear2.assign(ncell, 0.0);
  for (std::size_t c = 0; c < ncell; ++c) {
    const Cell& cell = stree.tree.cells[c];
    double rc = 0.0;
    for (int i = cell.begin; i < cell.begin + cell.count; ++i) rc = std::max(rc, segments.core[i]);
    stree.clear2[c] = (kappa * rc) * (kappa * rc);
  }
  // Exact moments of a straight line: Gauss–Legendre with ⌊p/2⌋+1 points integrates degree p.
  std::vector<double> gx, gw;
  gauss_legendre(exp.order() / 2 + 1, gx, gw);
  upward(stree, [&](const Cell& c, double* M, double* scratch) {
    for (int i = c.begin; i < c.begin + c.count; ++i) {
      const Vec3 a(segments.ax[i], segments.ay[i], segments.az[i]);
      const Vec3 d = Vec3(segments.bx[i], segments.by[i], segments.bz[i]) - a;
      for (std::size_t q = 0; q < gx.size(); ++q) {
        const Vec3 y = a + gx[q] * d - Vec3(c.centre[0], c.centre[1], c.centre[2]);
        const double k = kInvFourPi * segments.gamma[i] * gw[q];
        const double al[3] = {k * d.x(), k * d.y(), k * d.z()};
        exp.p2m(y.x(), y.y(), y.z(), al, M, scratch);
      }
    }
  });
}

FastBiotSavart::FastBiotSavart(const BiotSavartSources& sources, const FastSummationOptions& options)
    : impl_(std::make_unique<Impl>(sources, options)) {}
FastBiotSavart::~FastBiotSavart() = default;
FastBiotSavart::FastBiotSavart(FastBiotSavart&&) noexcept = default;
FastBiotSavart& FastBiotSavart::operator=(FastBiotSavart&&) noexcept = default;

void FastBiotSavart::evaluate(PointsIn targets, PointsOut velocity, Gradients* gradient,
                              FastSummationStats* stats) const {
  impl_->evaluate(targets, velocity, gradient, stats);
  if (stats) stats->build_s = impl_->build_s;
}
int FastBiotSavart::order() const { return impl_->set.order; }
double FastBiotSavart::theta() const { return impl_->set.theta; }

void fast_biot_savart(const BiotSavartSources& sources, PointsIn targets, PointsOut velocity,
                      const FastSummationOptions& options, Gradients* gradient,
                      FastSummationStats* stats) {
  const FastBiotSavart fmm(sources, options);
  fmm.evaluate(targets, velocity, gradient, stats);
}

}  // namespace rotorlab
