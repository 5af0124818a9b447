// velocity/fmm_evaluate.cpp — FastBiotSavart::evaluate: target tree, dual-tree traversal (M2L or P2P
// per cell pair), downward pass (L2L, L2P) and u = ∇ × ψ. Method: rotorlab/fast_summation.hpp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "velocity/fmm_impl.hpp"
#include "velocity/source_arrays.hpp"

namespace rotorlab {

using velocity::Cell;
using velocity::Octree;
using velocity::SourceTree;

namespace {

constexpr int kCutCells = 256;  // target cells traversed independently (fixed, so thread-count free)

// Mutual mode: the deferred near field runs in this many chunks (contiguous runs of cut cells of
// equal estimated cost), dynamically scheduled; each chunk has its own reverse sums, added in chunk
// order at the end. Fixed, so every sum is the same for any thread count; 16 chunks let two threads
// of unequal speed (measured here: one vCPU 13 % slower) finish within a chunk of each other.
constexpr int kNearChunks = 16;

// The reverse halves of one chunk's mutual pairs, in blocks of kRevBlock tree indices (three rows
// of kRevBlock doubles each) created and zeroed on first touch: a chunk touches only the
// neighbourhood of its cells, not the whole index range after them.
constexpr int kRevBlock = 512;
struct ReverseSums {
  std::vector<int> slot;              // per block: its place in pool, −1 while untouched
  velocity::HugeVector<double> pool;  // 3·kRevBlock per touched block, grown by doubling
  int used = 0;
  void reset(int nblocks) {
    slot.assign(nblocks, -1);
    used = 0;
  }
  double* block(int b) {
    if (slot[b] < 0) {
      const std::size_t need = static_cast<std::size_t>(used + 1) * 3 * kRevBlock;
      // Not sized for every block up front: 16 pools of 3·N doubles took the large blocks that
      // the velocity array then had to fault in afresh (44 ms per evaluation at N = 1e6).
      if (pool.size() < need) pool.resize(std::max(need, 2 * pool.size()));
      slot[b] = used++;
      std::fill_n(pool.data() + static_cast<std::size_t>(slot[b]) * 3 * kRevBlock, 3 * kRevBlock, 0.0);
    }
    return find(b);
  }
  // Block b's rows, or null while untouched.
  double* find(int b) {
    return slot[b] < 0 ? nullptr : pool.data() + static_cast<std::size_t>(slot[b]) * 3 * kRevBlock;
  }
};

// Traversal state of one task: it owns the target cells below one cut cell and their targets.
struct Worker {
  const FastBiotSavart::Impl& im;
  const Octree& tt;
  const double* tx;
  const double* ty;
  const double* tz;
  double* u;       // 3 per target, tree order
  double* g;       // 9 per target or null
  int* slot;       // per target cell: its local's slot in Lbuf (−1 = no local yet)
  velocity::HugeVector<double> Lbuf;  // locals of the current cut cell's subtree, 3·size() per slot
  int nslot = 0;
  double theta2;
  double log_theta_p1;  // (p + 1) ln θ
  long long direct_pairs;
  std::vector<double> scratch;
  long long m2l = 0, pairs = 0, mutual_pairs = 0;

  // Mutual mode (targets are the particle sources themselves, float, velocity only): the traversal of
  // the particle tree is symmetric (below), so every leaf-leaf near pair (A, B) has its mirror (B, A);
  // with equal δ² in both leaves the pair is summed once, at the leaf with the smaller begin, for both
  // directions (Newton's third law), and the particle near field is deferred to a second phase.
  bool sym = false;
  const int* cut_index = nullptr;               // per target cell: its cut index, −1 if not a cut cell
  std::vector<std::vector<int>>* seeds = nullptr;  // top phase: source cells per cut cell
  std::vector<int>* stream = nullptr;           // deferred particle near field of the current cut cell
  double cost = 0.0;                            // its estimated cost (one-way pair units)

  Worker(const FastBiotSavart::Impl& impl, const Octree& tree, const double* x, const double* y,
         const double* z, double* vel, double* grad, int* slots, double theta, long long direct)
      : im(impl), tt(tree), tx(x), ty(y), tz(z), u(vel), g(grad), slot(slots),
        theta2(theta * theta), log_theta_p1((impl.set.order + 1) * std::log(theta) + std::log(0.1)),
        direct_pairs(direct),
        scratch(std::max(5 * impl.exp.size() + 8, impl.exp.batch_scratch())),
        vscratch(impl.exp.vel_scratch()), l2l_scratch(impl.exp.m2m_scratch()) {}

  int nc() const { return im.exp.size(); }

  // Sizes Lbuf for the subtree of cut cell t (so pointers into it stay valid) and frees all slots.
  void begin_cut(int t) { size_locals(t, false); }
  // Sizes Lbuf for the cells below t (with stop_at_cut, down to the cut cells and no further) and
  // frees all slots.
  void size_locals(int t, bool stop_at_cut) {
    int cells = 0;
    std::vector<int>& stack = cut_stack;
    stack.assign(1, t);
    while (!stack.empty()) {
      const int c0 = stack.back();
      const Cell& C = tt.cells[c0];
      stack.pop_back();
      ++cells;
      if (stop_at_cut && cut_index[c0] >= 0) continue;
      for (int c = C.child; c < C.child + C.nchild; ++c) stack.push_back(c);
    }
    const std::size_t need = static_cast<std::size_t>(cells) * 3 * nc();
    if (Lbuf.size() < need) Lbuf.resize(need);
    nslot = 0;
  }
  // The local of target cell t; fresh tells whether it was just given its slot (contents undefined).
  double* local_slot(int t, bool& fresh) {
    fresh = slot[t] < 0;
    if (fresh) slot[t] = nslot++;
    return Lbuf.data() + slot[t] * 3 * static_cast<std::size_t>(nc());
  }
  // The local of target cell t, zeroed on first use.
  double* local(int t) {
    bool fresh;
    double* L = local_slot(t, fresh);
    if (fresh) std::fill_n(L, 3 * static_cast<std::size_t>(nc()), 0.0);
    return L;
  }
  std::vector<int> cut_stack;

  // Near-field pairs are recorded during the traversal and evaluated afterwards per target cell, with
  // contiguous source cells merged, so that each target sweeps long source runs in one SIMD loop.
  // key = seg·2^62 + t·2^31 + begin (unique per pair, so the sort is deterministic).
  struct Near {
    unsigned long long key;
    int end;
    int mutual;  // summed for both directions (sym mode, leaf-leaf, equal δ²)
    int seg() const { return static_cast<int>(key >> 62); }
    int t() const { return static_cast<int>((key >> 31) & 0x7FFFFFFFull); }
    int begin() const { return static_cast<int>(key & 0x7FFFFFFFull); }
    bool operator<(const Near& o) const { return key < o.key; }
  };
  velocity::HugeVector<Near> near;
  std::vector<velocity::SourceRange> runs;
  velocity::NearBufferF32 nb;

  // Accepted M2L pairs, evaluated per target cell in SIMD batches of Expansion::kBatch sources.
  struct Far {
    int t;
    const double* M;
    const float* Mf;  // scaled float copy (single precision)
    double rs;        // its scale
    double rx, ry, rz, d2;
    int order;        // truncation order for this pair (≤ p)
  };
  velocity::HugeVector<Far> far;
  std::vector<double> acc;

  void flush_far() {
    if (im.set.single) return flush_far_f32();  // sorts by (t, order) itself
    std::stable_sort(far.begin(), far.end(), [](const Far& a, const Far& b) { return a.t < b.t; });
    constexpr int W = velocity::Expansion::kBatch;
    const std::size_t n3 = 3 * static_cast<std::size_t>(nc());
    acc.resize(n3 * W);
    for (std::size_t a = 0; a < far.size();) {
      const int t = far[a].t;
      std::fill(acc.begin(), acc.end(), 0.0);
      std::size_t b = a;
      for (; b < far.size() && far[b].t == t;) {
        const double* M[W];
        double rx[W], ry[W], rz[W], d2[W];
        int k = 0;
        for (; k < W && b < far.size() && far[b].t == t; ++k, ++b) {
          M[k] = far[b].M;
          rx[k] = far[b].rx;
          ry[k] = far[b].ry;
          rz[k] = far[b].rz;
          d2[k] = far[b].d2;
        }
        im.exp.m2l_batch(M, rx, ry, rz, d2, k, acc.data(), scratch.data());
      }
      im.exp.m2l_reduce(acc.data(), local(t));
      a = b;
    }
    far.clear();
  }

  std::vector<float> acc_f, scratch_f;
  std::vector<double> pos, vscratch, l2l_scratch;
  void flush_far_f32() {
    std::stable_sort(far.begin(), far.end(), [](const Far& a, const Far& b) {
      return a.t != b.t ? a.t < b.t : a.order > b.order;
    });
    constexpr int W = velocity::Expansion::kBatchF32;
    const std::size_t n3 = 3 * static_cast<std::size_t>(nc());
    acc_f.resize(n3 * W + 16);
    scratch_f.resize(im.exp.batch_scratch_f32());
    // Lane rows on cache lines (unaligned 64-byte rows cost ~40 % of the M2L time, measured).
    float* acc = reinterpret_cast<float*>((reinterpret_cast<std::uintptr_t>(acc_f.data()) + 63) &
                                          ~static_cast<std::uintptr_t>(63));
    for (std::size_t a = 0; a < far.size();) {
      const int t = far[a].t;
      std::size_t e = a;
      double R = HUGE_VAL;  // per-cell scale: the nearest interaction's distance
      for (; e < far.size() && far[e].t == t; ++e)
        R = std::min(R, std::sqrt(far[e].rx * far[e].rx + far[e].ry * far[e].ry +
                                  far[e].rz * far[e].rz + far[e].d2));
      // The first batch (the largest order: sorted by order within t) writes acc instead of zeroing
      // 3·size()·16 floats per target cell first (memset had been ~4 % of a run).
      for (std::size_t b = a; b < e;) {
        const bool first = b == a;
        const float* M[W];
        double rs[W], rx[W], ry[W], rz[W], d2[W];
        // Batches take the next W interactions of t (sorted by order, highest first) and run at the
        // order of their first: a lane whose pair needs less is summed to a higher order than it
        // needs (more accurate), and a target cell needs ⌈n/W⌉ batches instead of one partial batch
        // per order (measured at 1e5: q = 8 and 7 batches had held 7.0 and 6.4 of 16 lanes).
        const int order = far[b].order;
        int k = 0;
        for (; k < W && b < e; ++k, ++b) {
          M[k] = far[b].Mf;
          rs[k] = far[b].rs;
          rx[k] = far[b].rx;
          ry[k] = far[b].ry;
          rz[k] = far[b].rz;
          d2[k] = far[b].d2;
        }
        im.exp.m2l_batch_f32(M, rs, rx, ry, rz, d2, k, R, order, acc, scratch_f.data(), first);
      }
      // A cell's first local contribution writes its local (no zero fill of 3·size() doubles).
      bool fresh;
      double* L = local_slot(t, fresh);
      im.exp.m2l_reduce_f32(acc, R, L, fresh);
      a = e;
    }
    far.clear();
  }

  void p2p(const SourceTree& st, bool seg, const Cell& T, const Cell& S) {
    pairs += static_cast<long long>(T.count) * S.count;
    const auto t = static_cast<unsigned long long>(&T - tt.cells.data());
    int mutual = 0;
    // Mutual: disjoint cells (not one inside the other) whose particles share one δ²; the mirror
    // (S, T) gets the same decision, so the pair is summed once, at the cell with the smaller begin.
    const bool disjoint = T.begin + T.count <= S.begin || S.begin + S.count <= T.begin;
    if (sym && !seg && disjoint && st.uniform_d2[t] == st.uniform_d2[&S - st.tree.cells.data()]) {
      mutual_pairs += static_cast<long long>(T.count) * S.count;
      if (S.begin < T.begin) return;  // summed with its mirror (S, T), in S's pass
      mutual = 1;
    }
    near.push_back({(static_cast<unsigned long long>(seg ? 1 : 0) << 62) | (t << 31) |
                        static_cast<unsigned long long>(S.begin),
                    S.begin + S.count, mutual});
  }

  // Appends [b, e) to the ranges, extending the last one when contiguous.
  static void add_range(std::vector<velocity::SourceRange>& R, int b, int e) {
    if (!R.empty() && R.back().end == b)
      R.back().end = e;
    else
      R.push_back({b, e});
  }

  // Groups the near list by (kind, target cell) with a stable counting sort in order of first
  // appearance (deterministic: the traversal order is fixed), instead of a comparison sort.
  velocity::HugeVector<int> bucket_of;  // per (kind, target cell): bucket index or −1
  std::vector<int> bucket_count, touched;
  velocity::HugeVector<Near> grouped;
  void group_near() {
    if (bucket_of.empty()) bucket_of.assign(2 * tt.cells.size(), -1);
    bucket_count.clear();
    touched.clear();
    for (const Near& e : near) {
      const int key = 2 * e.t() + e.seg();
      if (bucket_of[key] < 0) {
        bucket_of[key] = static_cast<int>(bucket_count.size());
        bucket_count.push_back(0);
        touched.push_back(key);
      }
      ++bucket_count[bucket_of[key]];
    }
    int run = 0;
    for (int& c : bucket_count) {
      const int n = c;
      c = run;
      run += n;
    }
    grouped.resize(near.size());
    for (const Near& e : near) grouped[bucket_count[bucket_of[2 * e.t() + e.seg()]]++] = e;
    for (int key : touched) bucket_of[key] = -1;
    near.swap(grouped);
  }

  // One-way float particle near field of target cell T from the source ranges.
  void near_f32(const Cell& T, const velocity::SourceRange* r, int nr) {
    nb.gather(im.particles_f, r, nr, T.centre);
    int i = T.begin;
    for (; i + 4 <= T.begin + T.count; i += 4) {
      float X[4], Y[4], Z[4];
      double* ui[4];
      for (int k = 0; k < 4; ++k) {
        X[k] = static_cast<float>(tx[i + k] - T.centre[0]);
        Y[k] = static_cast<float>(ty[i + k] - T.centre[1]);
        Z[k] = static_cast<float>(tz[i + k] - T.centre[2]);
        ui[k] = u + 3 * (i + k);
      }
      velocity::p2p_particles_f32_x4(nb, X, Y, Z, ui);
    }
    for (; i < T.begin + T.count; ++i)
      velocity::p2p_particles_f32(nb, static_cast<float>(tx[i] - T.centre[0]),
                                  static_cast<float>(ty[i] - T.centre[1]),
                                  static_cast<float>(tz[i] - T.centre[2]), u + 3 * i);
  }

  // Mutual float near field of leaf T with the source ranges (leaves with T's δ², after T in tree
  // order): T's targets get their velocity, and the sources' velocity from T's particles is added
  // to the chunk's reverse sums rs (or, in the serial top phase, rs = null, straight to u).
  velocity::NearBufferF32 nbm;
  ReverseSums* rs = nullptr;
  velocity::HugeVector<float> tgt, fscr, vrow;
  void near_mutual_f32(const Cell& T, const velocity::SourceRange* r, int nr) {
    nbm.gather(im.particles_f, r, nr, T.centre);
    const int n = T.count;
    const std::size_t n16 = (static_cast<std::size_t>(n) + 15) & ~static_cast<std::size_t>(15);
    if (tgt.size() < 6 * n16) tgt.resize(6 * n16);
    if (fscr.size() < 48 * static_cast<std::size_t>(n)) fscr.resize(48 * static_cast<std::size_t>(n));
    if (vrow.size() < 3 * static_cast<std::size_t>(nbm.n)) vrow.resize(3 * static_cast<std::size_t>(nbm.n));
    float* X = tgt.data();
    float* Y = X + n16;
    float* Z = Y + n16;
    float* QX = Z + n16;
    float* QY = QX + n16;
    float* QZ = QY + n16;
    const velocity::ParticleF32& f = im.particles_f;
    for (int k = 0; k < n; ++k) {
      const int i = T.begin + k;
      X[k] = static_cast<float>(tx[i] - T.centre[0]);
      Y[k] = static_cast<float>(ty[i] - T.centre[1]);
      Z[k] = static_cast<float>(tz[i] - T.centre[2]);
      QX[k] = f.ax[i];
      QY[k] = f.ay[i];
      QZ[k] = f.az[i];
    }
    float* wx = vrow.data();
    float* wy = wx + nbm.n;
    float* wz = wy + nbm.n;
    velocity::p2p_particles_f32_mutual(nbm, X, Y, Z, QX, QY, QZ, n, u + 3 * T.begin, wx, wy, wz,
                                       fscr.data());
    int k = 0;
    for (int q = 0; q < nr; ++q) {
      const int j0 = r[q].begin, len = r[q].end - r[q].begin;
      if (!rs) {
        for (int j = 0; j < len; ++j) {
          double* uj = u + 3 * static_cast<std::size_t>(j0 + j);
          uj[0] += kInvFourPi * static_cast<double>(wx[k + j]);
          uj[1] += kInvFourPi * static_cast<double>(wy[k + j]);
          uj[2] += kInvFourPi * static_cast<double>(wz[k + j]);
        }
      } else {
        for (int j = 0; j < len;) {
          const int idx = j0 + j, off = idx % kRevBlock, n_in = std::min(len - j, kRevBlock - off);
          double* b = rs->block(idx / kRevBlock) + off;
          const float* ax = wx + k + j;
          const float* ay = wy + k + j;
          const float* az = wz + k + j;
#pragma omp simd
          for (int t = 0; t < n_in; ++t) {
            b[t] += kInvFourPi * static_cast<double>(ax[t]);
            b[kRevBlock + t] += kInvFourPi * static_cast<double>(ay[t]);
            b[2 * kRevBlock + t] += kInvFourPi * static_cast<double>(az[t]);
          }
          j += n_in;
        }
      }
      k += len;
    }
  }

  // Deferred mode: the particle group near[a, b) of target cell t goes to the stream as
  // (t, n_one_way, n_mutual, one-way ranges, mutual ranges), contiguous ranges merged.
  std::vector<velocity::SourceRange> mruns;
  void defer(std::size_t a, std::size_t b, int t) {
    runs.clear();
    mruns.clear();
    long long one = 0, mut = 0;
    for (std::size_t i = a; i < b; ++i) {
      (near[i].mutual ? mut : one) += near[i].end - near[i].begin();
      add_range(near[i].mutual ? mruns : runs, near[i].begin(), near[i].end);
    }
    std::vector<int>& o = *stream;
    o.push_back(t);
    o.push_back(static_cast<int>(runs.size()));
    o.push_back(static_cast<int>(mruns.size()));
    for (const auto& r : runs) o.insert(o.end(), {r.begin, r.end});
    for (const auto& r : mruns) o.insert(o.end(), {r.begin, r.end});
    // Measured per pair: the mutual kernel costs ~1.45 one-way passes (30 against 21 operations).
    cost += static_cast<double>(tt.cells[t].count) * (static_cast<double>(one) + 1.45 * mut);
  }

  // Second phase of mutual mode: the deferred near field of one cut cell.
  void near_phase(const std::vector<int>& o) {
    for (std::size_t p = 0; p < o.size();) {
      const Cell& T = tt.cells[o[p]];
      const int n1 = o[p + 1], n2 = o[p + 2];
      p += 3;
      runs.resize(n1);
      for (int q = 0; q < n1; ++q, p += 2) runs[q] = {o[p], o[p + 1]};
      mruns.resize(n2);
      for (int q = 0; q < n2; ++q, p += 2) mruns[q] = {o[p], o[p + 1]};
      if (n1 > 0) near_f32(T, runs.data(), n1);
      if (n2 > 0) near_mutual_f32(T, mruns.data(), n2);
    }
  }

  void flush_near() {
    group_near();
    for (std::size_t a = 0; a < near.size();) {
      std::size_t b = a;
      runs.clear();
      const unsigned long long group = near[a].key >> 31;
      if (stream && near[a].seg() == 0) {
        while (b < near.size() && (near[b].key >> 31) == group) ++b;
        defer(a, b, near[a].t());
        a = b;
        continue;
      }
      for (; b < near.size() && (near[b].key >> 31) == group; ++b)
        add_range(runs, near[b].begin(), near[b].end);
      const Cell& T = tt.cells[near[a].t()];
      const bool seg = near[a].seg() != 0;
      const int nr = static_cast<int>(runs.size());
      if (!seg && !g && im.set.single) {
        near_f32(T, runs.data(), nr);
        a = b;
        continue;
      }
      for (int i = T.begin; i < T.begin + T.count; ++i) {
        if (!seg && !g) {
          velocity::p2p_particles(im.particles, runs.data(), nr, tx[i], ty[i], tz[i], u + 3 * i);
          continue;
        }
        for (const auto& r : runs) {
          if (seg && !g)
            velocity::p2p_segments_velocity(im.segments, r.begin, r.end, tx[i], ty[i], tz[i], u + 3 * i);
          else if (seg)
            velocity::p2p_segments(im.segments, r.begin, r.end, tx[i], ty[i], tz[i], u + 3 * i,
                                   g + 9 * i);
          else
            velocity::p2p_particles_gradient(im.particles, r.begin, r.end, tx[i], ty[i], tz[i],
                                             u + 3 * i, g + 9 * i);
        }
      }
      a = b;
    }
    near.clear();
  }

  void traverse(const SourceTree& st, bool seg, int t, int s) {
    if (seeds && cut_index[t] >= 0) return (*seeds)[cut_index[t]].push_back(s);
    const Cell& T = tt.cells[t];
    const Cell& S = st.tree.cells[s];
    if (static_cast<long long>(T.count) * S.count <= direct_pairs) return p2p(st, seg, T, S);
    const double rx = S.centre[0] - T.centre[0], ry = S.centre[1] - T.centre[1],
                 rz = S.centre[2] - T.centre[2];
    const double d2 = rx * rx + ry * ry + rz * rz;
    const double sum_r = T.radius + S.radius;
    if (sum_r * sum_r < theta2 * d2) {
      const double h = std::sqrt(d2) - sum_r;
      // Symmetric mode: the clearance of both cells (the target cell is a source cell too).
      if (h * h >= (sym && !seg ? std::max(st.clear2[s], st.clear2[t]) : st.clear2[s])) {
        const std::size_t n3 = 3 * static_cast<std::size_t>(nc());
        const bool f = im.set.single;
        // Variable order: the truncation error of a pair with ratio ρ = (R_T + R_S)/d falls like
        // ρ^{q+1}, so the smallest q with ρ^{q+1} ≤ θ^{p+1} bounds it as tightly as order p bounds
        // the worst accepted pair (ρ → θ).
        int q = im.set.order;
        if (f) {
          const double ratio = sum_r / std::sqrt(d2);
          if (ratio > 0.0)
            q = std::clamp(static_cast<int>(std::ceil(log_theta_p1 / std::log(ratio))) - 1, 2,
                           im.set.order);
          else
            q = 2;
        }
        far.push_back({t, st.multipole.data() + s * n3,
                       f ? st.multipole_f.data() + s * static_cast<std::size_t>(im.exp.stride_f32())
                         : nullptr,
                       f ? st.scale[s] : 0.0, rx, ry, rz, st.delta2[s], q});
        ++m2l;
        return;
      }
    }
    if (T.leaf() && S.leaf()) return p2p(st, seg, T, S);
    if (sym && !seg) {
      // Symmetric rules, so that the pairs visited from (root, root) are closed under (T, S) → (S, T):
      // a cell with itself splits into all ordered pairs of its children; otherwise the non-leaf,
      // or the larger radius, or on a tie the smaller index, is split (a function of the unordered pair).
      if (t == s) {
        for (int a = T.child; a < T.child + T.nchild; ++a)
          for (int b = T.child; b < T.child + T.nchild; ++b) traverse(st, seg, a, b);
        return;
      }
      const bool split_t =
          S.leaf() || (!T.leaf() && (T.radius > S.radius || (T.radius == S.radius && t < s)));
      if (split_t)
        for (int c = T.child; c < T.child + T.nchild; ++c) traverse(st, seg, c, s);
      else
        for (int c = S.child; c < S.child + S.nchild; ++c) traverse(st, seg, t, c);
      return;
    }
    if (S.leaf() || (!T.leaf() && T.radius >= S.radius)) {
      for (int c = T.child; c < T.child + T.nchild; ++c) traverse(st, seg, c, s);
    } else {
      for (int c = S.child; c < S.child + S.nchild; ++c) traverse(st, seg, t, c);
    }
  }

  // Top phase of mutual mode: Lbuf for the cells above the cut and the cut cells themselves.
  void begin_top() { size_locals(0, true); }
  // Top phase: L2L from the cells above the cut down to the cut cells (no L2P: no leaf is above it).
  void downward_top(int t) {
    if (cut_index[t] >= 0) return;
    const Cell& T = tt.cells[t];
    if (slot[t] >= 0) l2l_to_children(t);
    for (int c = T.child; c < T.child + T.nchild; ++c) downward_top(c);
  }

  // Shifts the local of non-leaf t into its children's locals (allocating them).
  void l2l_to_children(int t) {
    const Cell& T = tt.cells[t];
    double* child[8];
    double dx[8], dy[8], dz[8];
    for (int i = 0; i < T.nchild; ++i) {
      const Cell& C = tt.cells[T.child + i];
      child[i] = local(T.child + i);
      dx[i] = C.centre[0] - T.centre[0];
      dy[i] = C.centre[1] - T.centre[1];
      dz[i] = C.centre[2] - T.centre[2];
    }
    im.exp.l2l_children(local(t), dx, dy, dz, T.nchild, child, l2l_scratch.data());
  }

  // Pushes locals down the subtree of t and evaluates them at the leaves' targets.
  void downward(int t) {
    const Cell& T = tt.cells[t];
    if (slot[t] < 0) {
      for (int c = T.child; c < T.child + T.nchild; ++c) downward(c);
      return;
    }
    const double* Lt = local(t);
    if (!T.leaf()) {
      l2l_to_children(t);
      for (int c = T.child; c < T.child + T.nchild; ++c) downward(c);
      return;
    }
    if (!g) {
      pos.resize(3 * static_cast<std::size_t>(T.count));
      double* dx = pos.data();
      double* dy = dx + T.count;
      double* dz = dy + T.count;
      for (int i = 0; i < T.count; ++i) {
        dx[i] = tx[T.begin + i] - T.centre[0];
        dy[i] = ty[T.begin + i] - T.centre[1];
        dz[i] = tz[T.begin + i] - T.centre[2];
      }
      im.exp.l2p_velocity(Lt, dx, dy, dz, T.count, u + 3 * T.begin, vscratch.data());
      return;
    }
    double d[9], h[18];
    for (int i = T.begin; i < T.begin + T.count; ++i) {
      im.exp.l2p(Lt, tx[i] - T.centre[0], ty[i] - T.centre[1], tz[i] - T.centre[2], d,
                 g ? h : nullptr, scratch.data());
      // d[3c + k] = ∂ψ_c/∂x_k; u = ∇ × ψ.
      double* ui = u + 3 * i;
      ui[0] += d[7] - d[5];
      ui[1] += d[2] - d[6];
      ui[2] += d[3] - d[1];
      if (!g) continue;
      // h[6c + s], s over (xx, xy, xz, yy, yz, zz); J(a, b) = ε_ajl ∂_j ∂_b ψ_l.
      static constexpr int kSym[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
      double* gi = g + 9 * i;
      for (int b = 0; b < 3; ++b) {
        gi[0 + 3 * b] += h[12 + kSym[1][b]] - h[6 + kSym[2][b]];
        gi[1 + 3 * b] += h[0 + kSym[2][b]] - h[12 + kSym[0][b]];
        gi[2 + 3 * b] += h[6 + kSym[0][b]] - h[0 + kSym[1][b]];
      }
    }
  }
};

// Cells whose subtrees are traversed independently: a breadth-first front of ≥ kCutCells cells.
std::vector<int> cut_cells(const Octree& tt) {
  std::vector<int> cut{0};
  while (static_cast<int>(cut.size()) < kCutCells) {
    std::vector<int> next;
    bool grew = false;
    for (int c : cut) {
      const Cell& C = tt.cells[c];
      if (C.leaf()) {
        next.push_back(c);
        continue;
      }
      grew = true;
      for (int k = C.child; k < C.child + C.nchild; ++k) next.push_back(k);
    }
    cut.swap(next);
    if (!grew) break;
  }
  return cut;
}

}  // namespace

void FastBiotSavart::Impl::evaluate(PointsIn targets, PointsOut velocity, Gradients* gradient,
                                    FastSummationStats* stats) const {
  velocity::check_outputs(targets, velocity, gradient);
  const auto t0 = std::chrono::steady_clock::now();
  const int m = static_cast<int>(targets.cols());
  if (m == 0) return;
  // Targets equal to the particle sources (same points in the same order): the source tree is the
  // target tree (build_octree would rebuild the very same tree), and its sorted coordinates are reused.
  bool same = !ptree.empty() && m == particles.size() && set.target_leaf == set.source_leaf;
  if (same) {
    int differ = 0;
#pragma omp parallel for schedule(static) reduction(+ : differ)
    for (int i = 0; i < m; ++i) {
      // Tree order reads the targets at random: prefetch ahead (14 ms → a few at N = 1e6).
      if (i + 16 < m)
        __builtin_prefetch(targets.data() + static_cast<std::ptrdiff_t>(ptree.tree.order[i + 16]) *
                                                targets.outerStride());
      const int j = ptree.tree.order[i];
      differ += !(targets(0, j) == particles.x[i] && targets(1, j) == particles.y[i] &&
                  targets(2, j) == particles.z[i]);
    }
    same = differ == 0;
  }
  Octree own;
  std::vector<double> ox, oy, oz;
  if (!same) {
    const Points tp = targets;
    own = velocity::build_octree(tp, nullptr, set.target_leaf);
    ox.resize(m);
    oy.resize(m);
    oz.resize(m);
    for (int i = 0; i < m; ++i) {
      ox[i] = tp(0, own.order[i]);
      oy[i] = tp(1, own.order[i]);
      oz[i] = tp(2, own.order[i]);
    }
  }
  const Octree& tt = same ? ptree.tree : own;
  const double* tx = same ? particles.x.data() : ox.data();
  const double* ty = same ? particles.y.data() : oy.data();
  const double* tz = same ? particles.z.data() : oz.data();
  velocity::HugeVector<double> u(3 * static_cast<std::size_t>(m));  // zeroed in parallel:
#pragma omp parallel for schedule(static)
  for (int i = 0; i < m; ++i) u[3 * i] = u[3 * i + 1] = u[3 * i + 2] = 0.0;
  velocity::HugeVector<double> g(gradient ? 9 * static_cast<std::size_t>(m) : 0, 0.0);
  velocity::HugeVector<int> slot(tt.cells.size(), -1);
  const std::vector<int> cut = cut_cells(tt);
  const int ncut = static_cast<int>(cut.size());
  long long m2l = 0, pairs = 0, mutual_pairs = 0;
  // A cell pair is summed directly when that costs less than its M2L. Measured per thread at p = 9
  // (AVX-512, fifth session): a float M2L in batches of 16 costs 0.33–0.42 µs and a float near-field
  // pair 0.13–0.16 ns, so one M2L ≈ m2l_cost()/2 pairs (also measured best at 1e5 and 1e6); in
  // double (8 lanes each) one M2L ≈ m2l_cost()/5 pairs.
  const long long direct_pairs = set.single ? exp.m2l_cost() / 2 : exp.m2l_cost() / 5;
  // Mutual mode (targets are the particles, float, velocity only): a serial top phase traverses
  // from (root, root) with the symmetric rules until the target is a cut cell, which seeds that cut
  // cell's task; its M2L into the cells above the cut are pushed down to the cut cells. The tasks
  // defer their particle near field, which a second phase evaluates over contiguous runs of cut
  // cells split by estimated cost into kNearChunks chunks; the reverse halves of mutual pairs go to
  // each chunk's own block-sparse sums, added in chunk order at the end. The split and every sum
  // are independent of the thread count.
  const bool mutual = same && set.single && !gradient;
  const std::size_t n3 = 3 * static_cast<std::size_t>(exp.size());
  std::vector<int> cut_index;
  std::vector<std::vector<int>> seeds, streams;
  velocity::HugeVector<double> cut_local;  // sized without zeroing: only cut cells with a local are written
  std::vector<double> cost;
  std::vector<char> has_local;
  if (mutual) {
    cut_index.assign(tt.cells.size(), -1);
    for (int k = 0; k < ncut; ++k) cut_index[cut[k]] = k;
    seeds.resize(ncut);
    streams.resize(ncut);
    cost.assign(ncut, 0.0);
    has_local.assign(ncut, 0);
    Worker top(*this, tt, tx, ty, tz, u.data(), nullptr, slot.data(), set.theta, direct_pairs);
    top.sym = true;
    top.cut_index = cut_index.data();
    top.seeds = &seeds;
    top.begin_top();
    top.traverse(ptree, false, 0, 0);
    top.flush_far();
    // Near pairs with a target above the cut (cells of few particles), before the tasks: the
    // reverse halves of their mutual pairs go straight into u (this phase is serial).
    std::vector<int> top_stream;
    top.stream = &top_stream;
    top.flush_near();
    top.near_phase(top_stream);
    top.downward_top(0);
    cut_local.resize(ncut * n3);
    for (int k = 0; k < ncut; ++k) {
      if (slot[cut[k]] < 0) continue;
      has_local[k] = 1;
      std::copy_n(top.local(cut[k]), n3, cut_local.data() + k * n3);
    }
    std::fill(slot.begin(), slot.end(), -1);
    m2l += top.m2l;
    pairs += top.pairs;
    mutual_pairs += top.mutual_pairs;
  }
  std::vector<ReverseSums> rev(mutual ? kNearChunks : 0);
  std::vector<int> bound;
  const int nblock = (m + kRevBlock - 1) / kRevBlock;
#pragma omp parallel reduction(+ : m2l, pairs, mutual_pairs)
  {
    Worker w(*this, tt, tx, ty, tz, u.data(), gradient ? g.data() : nullptr, slot.data(), set.theta,
             direct_pairs);
    w.sym = mutual;
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < ncut; ++k) {
      w.begin_cut(cut[k]);
      if (mutual) {
        if (has_local[k]) std::copy_n(cut_local.data() + k * n3, n3, w.local(cut[k]));
        w.stream = &streams[k];
        w.cost = 0.0;
        for (int s : seeds[k]) w.traverse(ptree, false, cut[k], s);
      } else if (!ptree.empty()) {
        w.traverse(ptree, false, cut[k], 0);
      }
      if (!stree.empty()) w.traverse(stree, true, cut[k], 0);
      w.flush_far();
      w.flush_near();
      w.downward(cut[k]);
      if (mutual) cost[k] = w.cost + 1.0;
    }
    if (mutual) {
#pragma omp single
      {
        // Contiguous runs of cut cells of about equal estimated cost (deterministic).
        double total = 0.0;
        for (double c : cost) total += c;
        bound.assign(kNearChunks + 1, ncut);
        bound[0] = 0;
        double run = 0.0;
        int next = 1;
        for (int k = 0; k < ncut && next < kNearChunks; ++k) {
          run += cost[k];
          while (next < kNearChunks && run >= total * next / kNearChunks) bound[next++] = k + 1;
        }
      }
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < kNearChunks; ++c) {
        rev[c].reset(nblock);
        w.rs = &rev[c];
        for (int k = bound[c]; k < bound[c + 1]; ++k) w.near_phase(streams[k]);
      }
#pragma omp for schedule(static)
      for (int b = 0; b < nblock; ++b) {
        const int i0 = b * kRevBlock, i1 = std::min(m, i0 + kRevBlock);
        for (int c = 0; c < kNearChunks; ++c) {
          const double* v = rev[c].find(b);
          if (!v) continue;
          for (int i = i0; i < i1; ++i)
            for (int d = 0; d < 3; ++d) u[3 * i + d] += v[d * kRevBlock + i - i0];
        }
      }
    }
    m2l += w.m2l;
    pairs += w.pairs;
    mutual_pairs += w.mutual_pairs;
  }
  // order is a permutation: every column is written by one iteration.
#pragma omp parallel for schedule(static)
  for (int i = 0; i < m; ++i) {
    if (i + 16 < m)
      __builtin_prefetch(velocity.data() + static_cast<std::ptrdiff_t>(tt.order[i + 16]) * velocity.outerStride(), 1);
    const int j = tt.order[i];
    for (int k = 0; k < 3; ++k) velocity(k, j) += u[3 * i + k];
    if (gradient)
      for (int k = 0; k < 9; ++k) (*gradient)(k, j) += g[9 * i + k];
  }
  if (stats) {
    stats->order = set.order;
    stats->theta = set.theta;
    stats->m2l = m2l;
    stats->p2p_pairs = pairs;
    stats->mutual_pairs = mutual_pairs;
    stats->evaluate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace rotorlab
