// velocity/expansion.cpp — tables and translation operators of the Cartesian expansions.
#include "velocity/expansion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#if (defined(__AVX2__) && defined(__FMA__)) || defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace rotorlab::velocity {

namespace {
int count_up_to(int q) { return q < 0 ? 0 : (q + 1) * (q + 2) * (q + 3) / 6; }

// Portable M2L inner sums over one coefficient m, W lanes: s_c += MB[c·n + t] · D[sh[t]·mult].
template <class T, int W>
void lane_sums(const int* sh, int mult, int cnt, const T* D, const T* MB, int n, T* s0, T* s1,
               T* s2) {
  for (int t = 0; t < cnt; ++t) {
    const T* d = D + sh[t] * mult;
    const T* v0 = MB + t * W;
    const T* v1 = MB + (n + t) * W;
    const T* v2 = MB + (2 * n + t) * W;
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      s0[l] += v0[l] * d[l];
      s1[l] += v1[l] * d[l];
      s2[l] += v2[l] * d[l];
    }
  }
}

#if defined(__AVX512F__)
// In-register transpose of 8 rows of 8 doubles.
inline void transpose8(__m512d r[8]) {
  __m512d t[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = _mm512_unpacklo_pd(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm512_unpackhi_pd(r[2 * i], r[2 * i + 1]);
  }
  __m512d u[8];
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      u[4 * i + k] = _mm512_shuffle_f64x2(t[4 * i + k], t[4 * i + 2 + k], 0x88);
      u[4 * i + 2 + k] = _mm512_shuffle_f64x2(t[4 * i + k], t[4 * i + 2 + k], 0xDD);
    }
  for (int k = 0; k < 4; ++k) {
    r[k] = _mm512_shuffle_f64x2(u[k], u[4 + k], 0x88);
    r[4 + k] = _mm512_shuffle_f64x2(u[k], u[4 + k], 0xDD);
  }
}
#endif

// out[j] += Σ_l rows[8j + l] for j < n, in the fixed pairwise order ((0+1)+(2+3))+((4+5)+(6+7)); with
// AVX-512, eight rows at a time through an 8×8 transpose (the same additions, so the same bits).
void add_lane_sums8(const double* rows, int n, double* out) {
  int j = 0;
#if defined(__AVX512F__)
  for (; j + 8 <= n; j += 8) {
    __m512d r[8];
    for (int i = 0; i < 8; ++i) r[i] = _mm512_loadu_pd(rows + 8 * (j + i));
    transpose8(r);
    const __m512d s = _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(r[0], r[1]), _mm512_add_pd(r[2], r[3])),
                                    _mm512_add_pd(_mm512_add_pd(r[4], r[5]), _mm512_add_pd(r[6], r[7])));
    _mm512_storeu_pd(out + j, _mm512_add_pd(_mm512_loadu_pd(out + j), s));
  }
#endif
  for (; j < n; ++j) {
    const double* a = rows + 8 * j;
    out[j] += ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }
}
}  // namespace

Expansion::Expansion(int order) : p_(order), n_(count_up_to(order)) {
  if (order < 2 || order > 16) throw std::invalid_argument("expansion order must be in 2..16");
  const int q = p_ + 1;
  idx_.assign(q * q * q, -1);
  for (int d = 0; d <= p_; ++d)
    for (int i = d; i >= 0; --i)
      for (int j = d - i; j >= 0; --j) {
        const int k = d - i - j;
        idx_[(i * q + j) * q + k] = static_cast<int>(ex_.size());
        ex_.push_back(i);
        ey_.push_back(j);
        ez_.push_back(k);
        deg_.push_back(d);
      }
  row_deg_.assign(stride_f32(), 0);
  for (int j = 0; j < 3 * n_; ++j) row_deg_[j] = deg_[j % n_];
  const auto at = [&](int i, int j, int k) {
    return (i < 0 || j < 0 || k < 0 || i + j + k > p_) ? n_ : index(i, j, k);
  };
  mono_from_.assign(n_, 0);
  mono_dir_.assign(n_, 0);
  mono_scale_.assign(n_, 0.0);
  fact_.assign(n_, 1.0);
  sign_.assign(n_, 1.0);
  rc1_.assign(n_, 0.0);
  rc2_.assign(n_, 0.0);
  for (int c = 0; c < 3; ++c) {
    minus_[c].assign(n_, n_);
    minus2_[c].assign(n_, n_);
  }
  for (int t = 0; t < n_; ++t) {
    const int e[3] = {ex_[t], ey_[t], ez_[t]};
    for (int c = 0; c < 3; ++c) {
      int m1[3] = {e[0], e[1], e[2]};
      m1[c] -= 1;
      minus_[c][t] = at(m1[0], m1[1], m1[2]);
      m1[c] -= 1;
      minus2_[c][t] = at(m1[0], m1[1], m1[2]);
    }
    double f = 1.0;
    for (int c = 0; c < 3; ++c)
      for (int v = 2; v <= e[c]; ++v) f *= v;
    fact_[t] = f;
    sign_[t] = (deg_[t] % 2) ? -1.0 : 1.0;
    if (t > 0) {
      rc1_[t] = -(2.0 * deg_[t] - 1.0) / deg_[t];
      rc2_[t] = -(deg_[t] - 1.0) / deg_[t];
    }
    if (t > 0) {
      const int dir = e[0] > 0 ? 0 : (e[1] > 0 ? 1 : 2);
      mono_dir_[t] = dir;
      mono_from_[t] = minus_[dir][t];
      mono_scale_[t] = 1.0 / e[dir];
    }
  }
  shift_begin_.assign(n_, 0);
  shift_count_.assign(n_, 0);
  for (int m = 0; m < n_; ++m) {
    shift_begin_[m] = static_cast<int>(shift_.size());
    shift_count_[m] = count_up_to(p_ - deg_[m]);
    for (int t = 0; t < shift_count_[m]; ++t)
      shift_.push_back(index(ex_[t] + ex_[m], ey_[t] + ey_[m], ez_[t] + ez_[m]));
    m2l_cost_ += shift_count_[m];
  }
  {
    std::vector<std::vector<std::pair<int, int>>> by_n(n_);
    for (int k = 0; k < n_; ++k)
      for (int t = 0; t < shift_count_[k]; ++t) by_n[shift_[shift_begin_[k] + t]].push_back({k, t});
    gather_begin_.assign(1, 0);
    for (int n = 0; n < n_; ++n) {
      for (const auto& e : by_n[n]) {
        gather_k_.push_back(e.first * 8);
        gather_t_.push_back(e.second * 8);
      }
      gather_begin_.push_back(static_cast<int>(gather_k_.size()));
    }
  }
  shiftW_.resize(shift_.size());
  for (std::size_t t = 0; t < shift_.size(); ++t) shiftW_[t] = shift_[t] * kBatchF32;
  for (int k = 0; k < 3; ++k) first_[k] = at(k == 0, k == 1, k == 2);
  int s = 0;
  for (int k = 0; k < 3; ++k)
    for (int l = k; l < 3; ++l) {
      int e[3] = {0, 0, 0};
      ++e[k];
      ++e[l];
      second_[s++] = at(e[0], e[1], e[2]);
    }
}

void Expansion::monomials(double bx, double by, double bz, double* out) const {
  const double b[3] = {bx, by, bz};
  out[0] = 1.0;
  for (int t = 1; t < n_; ++t) out[t] = out[mono_from_[t]] * b[mono_dir_[t]] * mono_scale_[t];
}

void Expansion::derivatives(double rx, double ry, double rz, double delta2, double* D) const {
  // D doubles as storage for a_n = D^n G / n!, with the zero slot D[n_].
  const double rho2 = rx * rx + ry * ry + rz * rz + delta2;
  const double inv_rho2 = 1.0 / rho2;
  D[n_] = 0.0;
  D[0] = std::sqrt(inv_rho2);
  const int* m0 = minus_[0].data();
  const int* m1 = minus_[1].data();
  const int* m2 = minus_[2].data();
  const int* q0 = minus2_[0].data();
  const int* q1 = minus2_[1].data();
  const int* q2 = minus2_[2].data();
  for (int t = 1; t < n_; ++t) {
    const double k = deg_[t];
    const double lin = rx * D[m0[t]] + ry * D[m1[t]] + rz * D[m2[t]];
    const double quad = D[q0[t]] + D[q1[t]] + D[q2[t]];
    D[t] = -((2.0 * k - 1.0) * lin + (k - 1.0) * quad) * inv_rho2 / k;
  }
  for (int t = 1; t < n_; ++t) D[t] *= fact_[t];
}

void Expansion::p2m(double bx, double by, double bz, const double alpha[3], double* M,
                    double* scratch) const {
  monomials(bx, by, bz, scratch);
  for (int c = 0; c < 3; ++c) {
    double* Mc = M + c * n_;
    const double a = alpha[c];
#pragma omp simd
    for (int t = 0; t < n_; ++t) Mc[t] += a * scratch[t];
  }
}

void Expansion::p2m_particles(const double* x, const double* y, const double* z, const double* ax,
                              const double* ay, const double* az, int count, const double centre[3],
                              double s, double* M, double* scratch) const {
  constexpr int W = 8;
  double* mono = reinterpret_cast<double*>((reinterpret_cast<std::uintptr_t>(scratch) + 63) &
                                           ~static_cast<std::uintptr_t>(63));
  double* acc = mono + n_ * W;  // acc[(c·n_ + t)·W + l]: lane l's part of M[c·n_ + t]
  double* b = acc + 3 * n_ * W;
  std::fill_n(acc, 3 * n_ * W, 0.0);
  for (int i0 = 0; i0 < count; i0 += W) {
    const int k = std::min(W, count - i0);
    double dx[W], dy[W], dz[W], a0[W], a1[W], a2[W];
    for (int l = 0; l < W; ++l) {
      const bool on = l < k;
      dx[l] = on ? x[i0 + l] - centre[0] : 0.0;
      dy[l] = on ? y[i0 + l] - centre[1] : 0.0;
      dz[l] = on ? z[i0 + l] - centre[2] : 0.0;
      a0[l] = on ? s * ax[i0 + l] : 0.0;
      a1[l] = on ? s * ay[i0 + l] : 0.0;
      a2[l] = on ? s * az[i0 + l] : 0.0;
    }
    lane_monomials(dx, dy, dz, k, n_, b, mono);
    for (int t = 0; t < n_; ++t) {
      const double* mt = mono + t * W;
      double* o0 = acc + t * W;
      double* o1 = acc + (n_ + t) * W;
      double* o2 = acc + (2 * n_ + t) * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        o0[l] += a0[l] * mt[l];
        o1[l] += a1[l] * mt[l];
        o2[l] += a2[l] * mt[l];
      }
    }
  }
  add_lane_sums8(acc, 3 * n_, M);
}

void Expansion::m2m(const double* child, double dx, double dy, double dz, double* parent,
                    double* scratch) const {
  monomials(dx, dy, dz, scratch);
  for (int k = 0; k < n_; ++k) {
    const int* s = shift_.data() + shift_begin_[k];
    const int cnt = shift_count_[k];
    for (int c = 0; c < 3; ++c) {
      const double v = child[c * n_ + k];
      double* P = parent + c * n_;
      for (int t = 0; t < cnt; ++t) P[s[t]] += v * scratch[t];
    }
  }
}

void Expansion::lane_monomials(const double* dx, const double* dy, const double* dz, int count,
                               int terms, double* b, double* mono) const {
  constexpr int W = 8;
  for (int l = 0; l < W; ++l) {
    const bool on = l < count;  // empty lanes: d = 0, so only the constant term is 1
    b[l] = on ? dx[l] : 0.0;
    b[W + l] = on ? dy[l] : 0.0;
    b[2 * W + l] = on ? dz[l] : 0.0;
    mono[l] = 1.0;
  }
  for (int t = 1; t < terms; ++t) {
    const double* from = mono + mono_from_[t] * W;
    const double* bd = b + mono_dir_[t] * W;
    const double sc = mono_scale_[t];
    double* out = mono + t * W;
#pragma omp simd
    for (int l = 0; l < W; ++l) out[l] = from[l] * bd[l] * sc;
  }
}

void Expansion::m2m_children(const double* const* child, const double* dx, const double* dy,
                             const double* dz, int count, double* parent, double* scratch) const {
  constexpr int W = 8;
  double* base = reinterpret_cast<double*>((reinterpret_cast<std::uintptr_t>(scratch) + 63) &
                                           ~static_cast<std::uintptr_t>(63));
  double* mono = base;             // mono[t·W + l] = d_l^t / t!
  double* MB = mono + n_ * W;      // MB[(c·n_ + k)·W + l] = child[l][c·n_ + k]
  double* b = MB + 3 * n_ * W;     // b[c·W + l] = d_l[c]
  lane_monomials(dx, dy, dz, count, n_, b, mono);
  // Children's coefficients into lanes: MB[j·W + l] = child[l][j] (8×8 transposes with AVX-512).
  int j0 = 0;
#if defined(__AVX512F__)
  for (; j0 + 8 <= 3 * n_; j0 += 8) {
    __m512d r[8];
    for (int l = 0; l < W; ++l) r[l] = l < count ? _mm512_loadu_pd(child[l] + j0) : _mm512_setzero_pd();
    transpose8(r);
    for (int i = 0; i < 8; ++i) _mm512_store_pd(MB + (j0 + i) * W, r[i]);
  }
#endif
  for (int l = 0; l < W; ++l)
    for (int j = j0; j < 3 * n_; ++j) MB[j * W + l] = l < count ? child[l][j] : 0.0;
  const double* M1 = MB + n_ * W;
  const double* M2 = MB + 2 * n_ * W;
  for (int n = 0; n < n_; ++n) {
    double a0[W] = {}, a1[W] = {}, a2[W] = {};
    for (int e = gather_begin_[n]; e < gather_begin_[n + 1]; ++e) {
      const int k = gather_k_[e], t = gather_t_[e];
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        a0[l] += MB[k + l] * mono[t + l];
        a1[l] += M1[k + l] * mono[t + l];
        a2[l] += M2[k + l] * mono[t + l];
      }
    }
    // Fixed pairwise lane order (deterministic).
    parent[n] += ((a0[0] + a0[1]) + (a0[2] + a0[3])) + ((a0[4] + a0[5]) + (a0[6] + a0[7]));
    parent[n_ + n] += ((a1[0] + a1[1]) + (a1[2] + a1[3])) + ((a1[4] + a1[5]) + (a1[6] + a1[7]));
    parent[2 * n_ + n] += ((a2[0] + a2[1]) + (a2[2] + a2[3])) + ((a2[4] + a2[5]) + (a2[6] + a2[7]));
  }
}

void Expansion::l2l_children(const double* parent, const double* dx, const double* dy,
                             const double* dz, int count, double* const* child,
                             double* scratch) const {
  constexpr int W = 8;
  double* base = reinterpret_cast<double*>((reinterpret_cast<std::uintptr_t>(scratch) + 63) &
                                           ~static_cast<std::uintptr_t>(63));
  double* mono = base;             // mono[t·W + l] = d_l^t / t!
  double* out = mono + n_ * W;     // out[(c·n_ + m)·W + l]
  double* b = out + 3 * n_ * W;    // b[c·W + l]
  lane_monomials(dx, dy, dz, count, n_, b, mono);
  const double* P0 = parent;
  const double* P1 = parent + n_;
  const double* P2 = parent + 2 * n_;
  for (int m = 0; m < n_; ++m) {
    const int* sh = shift_.data() + shift_begin_[m];
    const int cnt = shift_count_[m];
    double a0[W] = {}, a1[W] = {}, a2[W] = {};
    for (int t = 0; t < cnt; ++t) {
      const double p0 = P0[sh[t]], p1 = P1[sh[t]], p2 = P2[sh[t]];
      const double* mt = mono + t * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        a0[l] += p0 * mt[l];
        a1[l] += p1 * mt[l];
        a2[l] += p2 * mt[l];
      }
    }
    for (int l = 0; l < W; ++l) {
      out[m * W + l] = a0[l];
      out[(n_ + m) * W + l] = a1[l];
      out[(2 * n_ + m) * W + l] = a2[l];
    }
  }
  for (int l = 0; l < count; ++l) {
    double* C = child[l];
    for (int j = 0; j < 3 * n_; ++j) C[j] += out[j * W + l];
  }
}

void Expansion::shift(const double* from, const double* weights, int m, double out[3]) const {
  const int* s = shift_.data() + shift_begin_[m];
  const int cnt = shift_count_[m];
  const double* f0 = from;
  const double* f1 = from + n_;
  const double* f2 = from + 2 * n_;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int t = 0; t < cnt; ++t) {
    const double w = weights[t];
    const int j = s[t];
    s0 += w * f0[j];
    s1 += w * f1[j];
    s2 += w * f2[j];
  }
  out[0] = s0;
  out[1] = s1;
  out[2] = s2;
}

void Expansion::m2l(const double* M, double rx, double ry, double rz, double delta2, double* L,
                    double* scratch) const {
  double* D = scratch;
  derivatives(rx, ry, rz, delta2, D);
#if defined(__AVX2__) && defined(__FMA__)
  // Components side by side in 256-bit lanes. Terms with |n| ≤ p/2 loop over n outside and stream
  // through L_m (rows of ≥ C(p−p/2+3, 3) entries, so no store-to-load chains); the rest, |n| > p/2 and
  // hence |m| < p − p/2, loop over m outside with register accumulators.
  double* L4 = scratch + n_ + 1;
  for (int t = 0; t < 4 * n_; ++t) L4[t] = 0.0;
  const int q = p_ / 2;
  const int nq = count_up_to(q);
  for (int n = 0; n < nq; ++n) {
    const __m256d mn = _mm256_set_pd(0.0, M[2 * n_ + n], M[n_ + n], M[n]);
    const int* s = shift_.data() + shift_begin_[n];
    const int cnt = shift_count_[n];
    for (int m = 0; m < cnt; ++m) {
      double* l = L4 + 4 * m;
      _mm256_storeu_pd(l, _mm256_fmadd_pd(mn, _mm256_set1_pd(D[s[m]]), _mm256_loadu_pd(l)));
    }
  }
  const int mq = count_up_to(p_ - q - 1);
  for (int m = 0; m < mq; ++m) {
    const int* s = shift_.data() + shift_begin_[m];
    const int cnt = shift_count_[m];
    __m256d a0 = _mm256_setzero_pd(), a1 = a0;
    int n = nq;
    for (; n + 1 < cnt; n += 2) {
      a0 = _mm256_fmadd_pd(_mm256_set_pd(0.0, M[2 * n_ + n], M[n_ + n], M[n]),
                           _mm256_set1_pd(D[s[n]]), a0);
      a1 = _mm256_fmadd_pd(_mm256_set_pd(0.0, M[2 * n_ + n + 1], M[n_ + n + 1], M[n + 1]),
                           _mm256_set1_pd(D[s[n + 1]]), a1);
    }
    if (n < cnt)
      a0 = _mm256_fmadd_pd(_mm256_set_pd(0.0, M[2 * n_ + n], M[n_ + n], M[n]),
                           _mm256_set1_pd(D[s[n]]), a0);
    double* l = L4 + 4 * m;
    _mm256_storeu_pd(l, _mm256_add_pd(_mm256_loadu_pd(l), _mm256_add_pd(a0, a1)));
  }
  for (int m = 0; m < n_; ++m) {
    const double sg = sign_[m];
    L[m] += sg * L4[4 * m];
    L[n_ + m] += sg * L4[4 * m + 1];
    L[2 * n_ + m] += sg * L4[4 * m + 2];
  }
#else
  const double* M0 = M;
  const double* M1 = M + n_;
  const double* M2 = M + 2 * n_;
  for (int m = 0; m < n_; ++m) {
    const int* s = shift_.data() + shift_begin_[m];
    const int cnt = shift_count_[m];
    double a0 = 0.0, a1 = 0.0, a2 = 0.0;
    for (int t = 0; t < cnt; ++t) {
      const double d = D[s[t]];
      a0 += M0[t] * d;
      a1 += M1[t] * d;
      a2 += M2[t] * d;
    }
    const double sg = sign_[m];
    L[m] += sg * a0;
    L[n_ + m] += sg * a1;
    L[2 * n_ + m] += sg * a2;
  }
#endif
}

void Expansion::m2l_batch(const double* const* M, const double* rx, const double* ry,
                          const double* rz, const double* d2, int count, double* acc,
                          double* scratch) const {
  constexpr int W = kBatch;
  double* D = scratch;                  // D[t·W + l] = D^t G(r_l); slot n_ is the zero slot
  double* MB = D + (n_ + 1) * W;        // MB[(c·n_ + t)·W + l] = M[l][c·n_ + t]
  double* x = MB + 3 * n_ * W;
  double* y = x + W;
  double* z = y + W;
  double* ir2 = z + W;
  for (int l = 0; l < W; ++l) {
    const bool on = l < count;
    x[l] = on ? rx[l] : 1.0;
    y[l] = on ? ry[l] : 0.0;
    z[l] = on ? rz[l] : 0.0;
    const double r2 = x[l] * x[l] + y[l] * y[l] + z[l] * z[l] + (on ? d2[l] : 0.0);
    ir2[l] = 1.0 / r2;
    D[l] = std::sqrt(ir2[l]);
    D[n_ * W + l] = 0.0;
  }
  // Lindsay–Krasny recurrence for a_n = D^n G / n!, all lanes at once (see derivatives()).
  for (int t = 1; t < n_; ++t) {
    const double* a0 = D + minus_[0][t] * W;
    const double* a1 = D + minus_[1][t] * W;
    const double* a2 = D + minus_[2][t] * W;
    const double* b0 = D + minus2_[0][t] * W;
    const double* b1 = D + minus2_[1][t] * W;
    const double* b2 = D + minus2_[2][t] * W;
    const double c1 = rc1_[t], c2 = rc2_[t];
    double* out = D + t * W;
#pragma omp simd
    for (int l = 0; l < W; ++l)
      out[l] = (c1 * (x[l] * a0[l] + y[l] * a1[l] + z[l] * a2[l]) + c2 * (b0[l] + b1[l] + b2[l])) *
               ir2[l];
  }
  for (int t = 1; t < n_; ++t) {
    const double f = fact_[t];
#pragma omp simd
    for (int l = 0; l < W; ++l) D[t * W + l] *= f;
  }
  const int n3 = 3 * n_;
  for (int l = 0; l < W; ++l) {
    if (l < count) {
      const double* src = M[l];
      for (int j = 0; j < n3; ++j) MB[j * W + l] = src[j];
    } else {
      for (int j = 0; j < n3; ++j) MB[j * W + l] = 0.0;
    }
  }
  // acc_m += Σ_{|n| ≤ p−|m|} M_n D_{n+m}, two m of one degree at a time (shared M loads; blocks of
  // four measured no faster).
  for (int k = 0; k <= p_; ++k) {
    const int mb = count_up_to(k - 1), me = count_up_to(k), cnt = count_up_to(p_ - k);
    int m = mb;
#if defined(__AVX512F__)
    for (; m + 1 < me; m += 2) {
      const int* sa = shift_.data() + shift_begin_[m];
      const int* sb = shift_.data() + shift_begin_[m + 1];
      __m512d a0 = _mm512_setzero_pd(), a1 = a0, a2 = a0, b0 = a0, b1 = a0, b2 = a0;
      for (int n = 0; n < cnt; ++n) {
        const __m512d da = _mm512_loadu_pd(D + sa[n] * W);
        const __m512d db = _mm512_loadu_pd(D + sb[n] * W);
        const __m512d v0 = _mm512_loadu_pd(MB + n * W);
        const __m512d v1 = _mm512_loadu_pd(MB + (n_ + n) * W);
        const __m512d v2 = _mm512_loadu_pd(MB + (2 * n_ + n) * W);
        a0 = _mm512_fmadd_pd(v0, da, a0);
        a1 = _mm512_fmadd_pd(v1, da, a1);
        a2 = _mm512_fmadd_pd(v2, da, a2);
        b0 = _mm512_fmadd_pd(v0, db, b0);
        b1 = _mm512_fmadd_pd(v1, db, b1);
        b2 = _mm512_fmadd_pd(v2, db, b2);
      }
      double* o = acc + m * W;
      _mm512_storeu_pd(o, _mm512_add_pd(_mm512_loadu_pd(o), a0));
      _mm512_storeu_pd(o + W, _mm512_add_pd(_mm512_loadu_pd(o + W), b0));
      o += n_ * W;
      _mm512_storeu_pd(o, _mm512_add_pd(_mm512_loadu_pd(o), a1));
      _mm512_storeu_pd(o + W, _mm512_add_pd(_mm512_loadu_pd(o + W), b1));
      o += n_ * W;
      _mm512_storeu_pd(o, _mm512_add_pd(_mm512_loadu_pd(o), a2));
      _mm512_storeu_pd(o + W, _mm512_add_pd(_mm512_loadu_pd(o + W), b2));
    }
#endif
    for (; m < me; ++m) {
      double s0[W] = {}, s1[W] = {}, s2[W] = {};
      lane_sums<double, W>(shift_.data() + shift_begin_[m], W, cnt, D, MB, n_, s0, s1, s2);
      double* o = acc + m * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        o[l] += s0[l];
        o[n_ * W + l] += s1[l];
        o[2 * n_ * W + l] += s2[l];
      }
    }
  }
}

void Expansion::m2l_reduce(const double* acc, double* L) const {
  constexpr int W = kBatch;
  for (int j = 0; j < 3 * n_; ++j) {
    const double* a = acc + j * W;
    // Fixed pairwise order: the result does not depend on the compiler's reduction choice.
    const double s = ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
    L[j] += sign_[j % n_] * s;
  }
}

void Expansion::to_scaled_f32(const double* M, double R, float* out) const {
  double pw[17];
  pw[0] = 1.0;
  for (int k = 1; k <= p_; ++k) pw[k] = pw[k - 1] / R;
  for (int c = 0; c < 3; ++c)
    for (int t = 0; t < n_; ++t) out[c * n_ + t] = static_cast<float>(M[c * n_ + t] * pw[deg_[t]]);
  for (int j = 3 * n_; j < stride_f32(); ++j) out[j] = 0.0f;
}

namespace {
#if defined(__AVX512F__)
// In-register transpose of 16 rows of 16 floats (unpack, shuffle, then two 128-bit block shuffles).
inline void transpose16(__m512 r[16]) {
  __m512 t[16], u[16];
  for (int i = 0; i < 8; ++i) {
    t[2 * i] = _mm512_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm512_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int i = 0; i < 4; ++i) {
    u[4 * i + 0] = _mm512_shuffle_ps(t[4 * i + 0], t[4 * i + 2], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * i + 1] = _mm512_shuffle_ps(t[4 * i + 0], t[4 * i + 2], _MM_SHUFFLE(3, 2, 3, 2));
    u[4 * i + 2] = _mm512_shuffle_ps(t[4 * i + 1], t[4 * i + 3], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * i + 3] = _mm512_shuffle_ps(t[4 * i + 1], t[4 * i + 3], _MM_SHUFFLE(3, 2, 3, 2));
  }
  for (int k = 0; k < 4; ++k) {
    const __m512 v0 = _mm512_shuffle_f32x4(u[k], u[4 + k], 0x88);
    const __m512 v1 = _mm512_shuffle_f32x4(u[k], u[4 + k], 0xDD);
    const __m512 w0 = _mm512_shuffle_f32x4(u[8 + k], u[12 + k], 0x88);
    const __m512 w1 = _mm512_shuffle_f32x4(u[8 + k], u[12 + k], 0xDD);
    r[k] = _mm512_shuffle_f32x4(v0, w0, 0x88);
    r[8 + k] = _mm512_shuffle_f32x4(v0, w0, 0xDD);
    r[4 + k] = _mm512_shuffle_f32x4(v1, w1, 0x88);
    r[12 + k] = _mm512_shuffle_f32x4(v1, w1, 0xDD);
  }
}
#endif
}  // namespace

#if defined(__AVX512F__)
template <int NB>
int Expansion::m2l_block_f32(int m, int me, int cnt, const float* gk, const float* D,
                             const float* MB, float* acc, bool first) const {
  constexpr int W = kBatchF32;
  const __m512 vg = _mm512_loadu_ps(gk);
  for (; m + NB <= me; m += NB) {
    const int* sh[NB];
    for (int b = 0; b < NB; ++b) sh[b] = shiftW_.data() + shift_begin_[m + b];
    __m512 a[NB][3];
    for (int b = 0; b < NB; ++b) a[b][0] = a[b][1] = a[b][2] = _mm512_setzero_ps();
    const float* v = MB;
    for (int n = 0; n < cnt; ++n, v += W) {
      const __m512 v0 = _mm512_loadu_ps(v);
      const __m512 v1 = _mm512_loadu_ps(v + n_ * W);
      const __m512 v2 = _mm512_loadu_ps(v + 2 * n_ * W);
      for (int b = 0; b < NB; ++b) {
        const __m512 d = _mm512_loadu_ps(D + sh[b][n]);
        a[b][0] = _mm512_fmadd_ps(v0, d, a[b][0]);
        a[b][1] = _mm512_fmadd_ps(v1, d, a[b][1]);
        a[b][2] = _mm512_fmadd_ps(v2, d, a[b][2]);
      }
    }
    for (int b = 0; b < NB; ++b)
      for (int c = 0; c < 3; ++c) {
        float* o = acc + (c * n_ + m + b) * W;
        _mm512_storeu_ps(o, first ? _mm512_mul_ps(a[b][c], vg)
                                  : _mm512_fmadd_ps(a[b][c], vg, _mm512_loadu_ps(o)));
      }
  }
  return m;
}
#endif

void Expansion::m2l_batch_f32(const float* const* Mf, const double* RS, const double* rx,
                              const double* ry, const double* rz, const double* d2, int count,
                              double R, int order, float* acc, float* scratch, bool first) const {
  constexpr int W = kBatchF32;
  const int q_ = std::min(std::max(order, 0), p_);  // truncation order of this batch
  const int nq = count_up_to(q_);
  // The first batch stores its rows instead of accumulating; it zeroes the rows it does not
  // compute: those above this order, and m = 0 (never computed, see the contraction below).
  if (first)
    for (int c = 0; c < 3; ++c) {
      std::fill_n(acc + c * n_ * W, W, 0.0f);
      std::fill(acc + (c * n_ + nq) * W, acc + (c + 1) * n_ * W, 0.0f);
    }
  const int stride = stride_f32();
  // 64-byte alignment: every lane row is one cache line (batch_scratch_f32() has the slack).
  float* D = reinterpret_cast<float*>((reinterpret_cast<std::uintptr_t>(scratch) + 63) &
                                      ~static_cast<std::uintptr_t>(63));
  float* MB = D + (n_ + 1) * W;        // MB[(c·n_ + t)·W + l] = M[l][c·n_ + t] s_l^{−|t|}
  float* x = MB + stride * W;
  float* y = x + W;
  float* z = y + W;
  float* G = z + W;                    // G[k·W + l] = (R/s_l)^{k+1}, k = 0..p
  float* Q = G + (p_ + 1) * W;         // Q[k·W + l] = (RS_l/s_l)^k, k = 0..p
  float g[W], q[W];
  for (int l = 0; l < W; ++l) {
    const bool on = l < count;
    const double r2 = on ? rx[l] * rx[l] + ry[l] * ry[l] + rz[l] * rz[l] + d2[l] : 1.0;
    const double inv_s = 1.0 / std::sqrt(r2);
    x[l] = on ? static_cast<float>(rx[l] * inv_s) : 1.0f;
    y[l] = on ? static_cast<float>(ry[l] * inv_s) : 0.0f;
    z[l] = on ? static_cast<float>(rz[l] * inv_s) : 0.0f;
    D[l] = 1.0f;  // G(r/s) = s/ρ = 1
    D[n_ * W + l] = 0.0f;
    g[l] = on ? static_cast<float>(R * inv_s) : 0.0f;
    q[l] = on ? static_cast<float>(RS[l] * inv_s) : 0.0f;
    G[l] = g[l];
    Q[l] = 1.0f;
  }
  for (int k = 1; k <= p_; ++k) {  // all degrees: the fused scaling below touches whole blocks
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      G[k * W + l] = G[(k - 1) * W + l] * g[l];
      Q[k * W + l] = Q[(k - 1) * W + l] * q[l];
    }
  }
  // Lanes of multipoles: transpose 16-column blocks of the 16 source rows, then scale by degree.
#if defined(__AVX512F__)
  for (int c = 0; c < 3; ++c)  // only the rows |n| ≤ q of each component
    for (int j0 = (c * n_) & ~15; j0 < c * n_ + nq; j0 += 16) {
      __m512 r[16];
      for (int l = 0; l < W; ++l) r[l] = l < count ? _mm512_loadu_ps(Mf[l] + j0) : _mm512_setzero_ps();
      transpose16(r);
      // Scale row j by (R_S/s)^{|j|} on the way out (rows past 3·size() are padding, never read).
      for (int i = 0; i < 16; ++i) {
        const int jj = j0 + i;
        _mm512_store_ps(MB + jj * W, _mm512_mul_ps(r[i], _mm512_load_ps(Q + row_deg_[jj] * W)));
      }
    }
#else
  for (int l = 0; l < W; ++l)
    for (int c = 0; c < 3; ++c)
      for (int t = 0; t < nq; ++t) MB[(c * n_ + t) * W + l] = l < count ? Mf[l][c * n_ + t] : 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int t = 0; t < nq; ++t) {
      float* row = MB + (c * n_ + t) * W;
      const float* qk = Q + deg_[t] * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) row[l] *= qk[l];
    }
#endif
  for (int t = 1; t < nq; ++t) {
    const float* a0 = D + minus_[0][t] * W;
    const float* a1 = D + minus_[1][t] * W;
    const float* a2 = D + minus_[2][t] * W;
    const float* b0 = D + minus2_[0][t] * W;
    const float* b1 = D + minus2_[1][t] * W;
    const float* b2 = D + minus2_[2][t] * W;
    const float c1 = static_cast<float>(rc1_[t]), c2 = static_cast<float>(rc2_[t]);
    float* out = D + t * W;
#pragma omp simd
    for (int l = 0; l < W; ++l)
      out[l] = c1 * (x[l] * a0[l] + y[l] * a1[l] + z[l] * a2[l]) + c2 * (b0[l] + b1[l] + b2[l]);
  }
  for (int t = 1; t < nq; ++t) {
    const float f = static_cast<float>(fact_[t]);
#pragma omp simd
    for (int l = 0; l < W; ++l) D[t * W + l] *= f;
  }
  // acc_m += (R/s)^{|m|+1} Σ_{|n| ≤ p−|m|} M'_n D'_{n+m}: blocks of four m of one degree share each
  // multipole load (12 accumulators), then pairs and singles.
  // k = 0 is skipped: L_0 (ψ at the cell centre) is never used, since u = ∇ × ψ and the L2L of
  // every L_m with |m| ≥ 1 reads only L_{m+k}, |m+k| ≥ 1 (it cost C(q+3,3) of the C(q+6,6)
  // multiply-adds per component). Its row stays 0 (zeroed by the first batch).
  for (int k = 1; k <= q_; ++k) {
    const int mb = count_up_to(k - 1), me = count_up_to(k), cnt = count_up_to(q_ - k);
    const float* gk = G + k * W;
    int m = mb;
#if defined(__AVX512F__)
    m = m2l_block_f32<6>(m, me, cnt, gk, D, MB, acc, first);
    switch (me - m) {  // the remainder in one block (a single-m block is load-bound)
      case 5: m = m2l_block_f32<5>(m, me, cnt, gk, D, MB, acc, first); break;
      case 4: m = m2l_block_f32<4>(m, me, cnt, gk, D, MB, acc, first); break;
      case 3: m = m2l_block_f32<3>(m, me, cnt, gk, D, MB, acc, first); break;
      case 2: m = m2l_block_f32<2>(m, me, cnt, gk, D, MB, acc, first); break;
      case 1: m = m2l_block_f32<1>(m, me, cnt, gk, D, MB, acc, first); break;
      default: break;
    }
#else
    for (; m < me; ++m) {
      float s0[W] = {}, s1[W] = {}, s2[W] = {};
      lane_sums<float, W>(shiftW_.data() + shift_begin_[m], 1, cnt, D, MB, n_, s0, s1, s2);
      float* o = acc + m * W;
      if (first)
        for (int l = 0; l < W; ++l) o[l] = o[n_ * W + l] = o[2 * n_ * W + l] = 0.0f;
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        o[l] += s0[l] * gk[l];
        o[n_ * W + l] += s1[l] * gk[l];
        o[2 * n_ * W + l] += s2[l] * gk[l];
      }
    }
#endif
  }
}

void Expansion::m2l_reduce_f32(const float* acc, double R, double* L, bool assign) const {
  constexpr int W = kBatchF32;
  double inv_r[17];
  inv_r[0] = 1.0 / R;
  for (int k = 1; k <= p_; ++k) inv_r[k] = inv_r[k - 1] / R;
  for (int j = 0; j < 3 * n_; ++j) {
    const float* a = acc + j * W;
#if defined(__AVX512F__)
    // Lane sum in double (two halves widened), in the intrinsic's fixed order.
    const __m512 v = _mm512_load_ps(a);
    const double s = _mm512_reduce_add_pd(_mm512_add_pd(
        _mm512_cvtps_pd(_mm512_castps512_ps256(v)),
        _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1)))));
#else
    double s = 0.0;
    for (int l = 0; l < W; l += 4)
      s += (static_cast<double>(a[l]) + a[l + 1]) + (static_cast<double>(a[l + 2]) + a[l + 3]);
#endif
    const int m = j % n_;
    L[j] = (assign ? 0.0 : L[j]) + sign_[m] * inv_r[deg_[m]] * s;
  }
}

void Expansion::l2l(const double* parent, double dx, double dy, double dz, double* child,
                    double* scratch) const {
  monomials(dx, dy, dz, scratch);
  double v[3];
  for (int m = 0; m < n_; ++m) {
    shift(parent, scratch, m, v);
    for (int c = 0; c < 3; ++c) child[c * n_ + m] += v[c];
  }
}

void Expansion::l2p_velocity(const double* L, const double* dx, const double* dy, const double* dz,
                             int count, double* u, double* scratch) const {
  constexpr int W = 8;
  const int n1 = count_up_to(p_ - 1);
  double* V = scratch;            // V[a·n_ + j]
  double* mono = V + 3 * n_;      // mono[j·W + l]
  double* b = mono + W * n_;      // b[c·W + l]
  const double* Lx = L;
  const double* Ly = L + n_;
  const double* Lz = L + 2 * n_;
  for (int j = 0; j < n1; ++j) {
    const int jx = index(ex_[j] + 1, ey_[j], ez_[j]), jy = index(ex_[j], ey_[j] + 1, ez_[j]),
              jz = index(ex_[j], ey_[j], ez_[j] + 1);
    V[j] = Lz[jy] - Ly[jz];
    V[n_ + j] = Lx[jz] - Lz[jx];
    V[2 * n_ + j] = Ly[jx] - Lx[jy];
  }
  for (int i0 = 0; i0 < count; i0 += W) {
    const int w = std::min(W, count - i0);
    lane_monomials(dx + i0, dy + i0, dz + i0, w, n1, b, mono);
    double ux[W] = {}, uy[W] = {}, uz[W] = {};
    for (int j = 0; j < n1; ++j) {
      const double vx = V[j], vy = V[n_ + j], vz = V[2 * n_ + j];
      const double* mj = mono + j * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        ux[l] += vx * mj[l];
        uy[l] += vy * mj[l];
        uz[l] += vz * mj[l];
      }
    }
    for (int l = 0; l < w; ++l) {
      u[3 * (i0 + l)] += ux[l];
      u[3 * (i0 + l) + 1] += uy[l];
      u[3 * (i0 + l) + 2] += uz[l];
    }
  }
}

void Expansion::l2p(const double* L, double dx, double dy, double dz, double* grad, double* hess,
                    double* scratch) const {
  monomials(dx, dy, dz, scratch);
  double v[3];
  for (int k = 0; k < 3; ++k) {
    shift(L, scratch, first_[k], v);
    for (int c = 0; c < 3; ++c) grad[3 * c + k] = v[c];
  }
  if (hess == nullptr) return;
  for (int s = 0; s < 6; ++s) {
    shift(L, scratch, second_[s], v);
    for (int c = 0; c < 3; ++c) hess[6 * c + s] = v[c];
  }
}

}  // namespace rotorlab::velocity
