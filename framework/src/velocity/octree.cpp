// velocity/octree.cpp — adaptive octree construction (counting sort per level of the recursion).
#include "velocity/octree.hpp"
#include "velocity/huge_alloc.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rotorlab::velocity {

namespace {

constexpr int kMaxDepth = 30;

// Coordinates in the current tree order, permuted together with the tree order at every split, so
// that each level streams through memory instead of gathering columns of the input.
struct Arrays {
  HugeVector<double> x, y, z, tx, ty, tz;
  HugeVector<int> oct, tord;
};

// A cell whose subtree is built by its own task (below the first levels, split serially).
struct Deferred {
  int cell;
  double cx, cy, cz, half;
  int depth;
};

struct Builder {
  int leaf_size;
  HugeVector<Cell>& cells;  // the tree's cells, or a task's own (its subtree, root first)
  HugeVector<int>& order;
  Arrays& a;
  int defer_depth;                     // cells split at this depth are deferred (−1: none)
  std::vector<Deferred>* deferred;

  void split(int cell, double cx, double cy, double cz, double half, int depth) {
    const int begin = cells[cell].begin;
    const int count = cells[cell].count;
    if (count <= leaf_size || depth >= kMaxDepth) return;
    if (depth == defer_depth) return deferred->push_back({cell, cx, cy, cz, half, depth});
    HugeVector<double>&x = a.x, &y = a.y, &z = a.z, &tx = a.tx, &ty = a.ty, &tz = a.tz;
    HugeVector<int>&oct = a.oct, &tord = a.tord;
    int bucket[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int i = begin; i < begin + count; ++i) {
      const int o = (x[i] > cx) | ((y[i] > cy) << 1) | ((z[i] > cz) << 2);
      oct[i] = o;
      ++bucket[o];
    }
    int offset[8];
    int run = 0;
    for (int o = 0; o < 8; ++o) {
      offset[o] = run;
      run += bucket[o];
    }
    int fill[8];
    for (int o = 0; o < 8; ++o) fill[o] = begin + offset[o];
    for (int i = begin; i < begin + count; ++i) {
      const int k = fill[oct[i]]++;
      tx[k] = x[i];
      ty[k] = y[i];
      tz[k] = z[i];
      tord[k] = order[i];
    }
    std::copy(tx.begin() + begin, tx.begin() + begin + count, x.begin() + begin);
    std::copy(ty.begin() + begin, ty.begin() + begin + count, y.begin() + begin);
    std::copy(tz.begin() + begin, tz.begin() + begin + count, z.begin() + begin);
    std::copy(tord.begin() + begin, tord.begin() + begin + count, order.begin() + begin);

    const int first = static_cast<int>(cells.size());
    int nchild = 0;
    int octant_of[8];
    for (int o = 0; o < 8; ++o) {
      if (bucket[o] == 0) continue;
      Cell c;
      c.begin = begin + offset[o];
      c.count = bucket[o];
      c.level = depth + 1;
      cells.push_back(c);
      octant_of[nchild++] = o;
    }
    cells[cell].child = first;
    cells[cell].nchild = nchild;
    const double h = 0.5 * half;
    for (int k = 0; k < nchild; ++k) {
      const int o = octant_of[k];
      split(first + k, cx + ((o & 1) ? h : -h), cy + ((o & 2) ? h : -h), cz + ((o & 4) ? h : -h), h,
            depth + 1);
    }
  }
};

}  // namespace

Octree build_octree(const Points& position, const double* extent, int leaf_size) {
  Octree tree;
  const int n = static_cast<int>(position.cols());
  tree.order.resize(n);
  std::iota(tree.order.begin(), tree.order.end(), 0);
  if (n == 0) return tree;
  const Vec3 lo = position.rowwise().minCoeff();
  const Vec3 hi = position.rowwise().maxCoeff();
  const Vec3 mid = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo).maxCoeff() * (1.0 + 1e-12) + 1e-300;
  Cell root;
  root.count = n;
  tree.cells.reserve(2 * static_cast<std::size_t>(n) / std::max(1, leaf_size) + 16);
  tree.cells.push_back(root);
  Arrays b;
  for (auto* v : {&b.x, &b.y, &b.z, &b.tx, &b.ty, &b.tz}) v->resize(n);
  b.oct.resize(n);
  b.tord.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    b.x[i] = position(0, i);
    b.y[i] = position(1, i);
    b.z[i] = position(2, i);
  }
  // The first kSerialDepth levels serially, then each remaining subtree as its own task with its
  // own cell list, appended in a fixed order (so the tree does not depend on the thread count).
  // The serial split had been 2–3 % of a build and evaluation at N = 1e5 and 1e6.
  constexpr int kSerialDepth = 2;
  std::vector<Deferred> deferred;
  Builder top{std::max(1, leaf_size), tree.cells, tree.order, b, kSerialDepth, &deferred};
  top.split(0, mid.x(), mid.y(), mid.z(), half, 0);
  std::vector<HugeVector<Cell>> sub(deferred.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t d = 0; d < deferred.size(); ++d) {
    const Deferred& D = deferred[d];
    sub[d].push_back(tree.cells[D.cell]);
    Builder task{std::max(1, leaf_size), sub[d], tree.order, b, -1, nullptr};
    task.split(0, D.cx, D.cy, D.cz, D.half, D.depth);
  }
  for (std::size_t d = 0; d < deferred.size(); ++d) {
    // Task cell l ≥ 1 becomes tree cell base + l − 1; its root (l = 0) is the deferred cell.
    const int base = static_cast<int>(tree.cells.size()) - 1;
    Cell& root = tree.cells[deferred[d].cell];
    root.child = sub[d][0].nchild ? base + sub[d][0].child : -1;
    root.nchild = sub[d][0].nchild;
    for (std::size_t l = 1; l < sub[d].size(); ++l) {
      Cell c = sub[d][l];
      if (c.nchild) c.child += base;
      tree.cells.push_back(c);
    }
  }

  // Tight geometry of every cell from its own items (O(N·depth), independent per cell).
  const int ncell = static_cast<int>(tree.cells.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (int c = 0; c < ncell; ++c) {
    Cell& cell = tree.cells[c];
    Vec3 cmin = Vec3::Constant(HUGE_VAL), cmax = Vec3::Constant(-HUGE_VAL);
    for (int i = cell.begin; i < cell.begin + cell.count; ++i) {
      const Vec3 p(b.x[i], b.y[i], b.z[i]);
      cmin = cmin.cwiseMin(p);
      cmax = cmax.cwiseMax(p);
    }
    const Vec3 centre = 0.5 * (cmin + cmax);
    double r = 0.0;
    for (int i = cell.begin; i < cell.begin + cell.count; ++i) {
      const double e = extent ? extent[tree.order[i]] : 0.0;
      r = std::max(r, (Vec3(b.x[i], b.y[i], b.z[i]) - centre).norm() + e);
    }
    for (int k = 0; k < 3; ++k) cell.centre[k] = centre(k);
    cell.radius = r;
  }
  for (int c = 0; c < ncell; ++c) {
    const int l = tree.cells[c].level;
    if (static_cast<int>(tree.levels.size()) <= l) tree.levels.resize(l + 1);
    tree.levels[l].push_back(c);
  }
  return tree;
}

}  // namespace rotorlab::velocity
