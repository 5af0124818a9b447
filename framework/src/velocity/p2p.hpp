// velocity/p2p.hpp — struct-of-arrays source sets and the near-field (P2P) loops (private).
//
// The particle loops evaluate rotorlab/biot_savart.hpp's Rosenhead–Moore kernel over a contiguous
// range of sources for one target; `omp simd` with a fixed-width reduction keeps them vectorised and
// bitwise reproducible. A source at zero regularised distance (singular self-interaction) adds 0.
// With AVX-512 the velocity loop is written with intrinsics (rsqrt14 + Newton) and is 3-4x faster.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "rotorlab/biot_savart.hpp"
#include "velocity/huge_alloc.hpp"

namespace rotorlab::velocity {

/// Particles in tree order: position, strength α [m^3/s] and δ² [m^2].
struct ParticleSoA {
  HugeVector<double> x, y, z, ax, ay, az, d2;
  int size() const { return static_cast<int>(x.size()); }
  void resize(int n) {
    for (auto* v : {&x, &y, &z, &ax, &ay, &az, &d2}) v->resize(n);  // make_particles writes all
  }
};

/// Particles in tree order in single precision for the near field: positions relative to an anchor
/// (the centre of the leaf's ancestor two levels up), so the float coordinates carry ~6e-8 of that
/// cell's size; run[i] = one past the last particle of i's maximal stretch with the same anchor.
struct ParticleF32 {
  HugeVector<float> x, y, z, ax, ay, az, d2;  // 64-byte aligned
  HugeVector<int> run;                        // end of the same-anchor stretch containing i
  HugeVector<double> anchor;                  // 3 per anchor: its centre [m]
  HugeVector<int> anchor_id;                  // per particle
};

/// Segments in tree order: ends a, b [m], circulation [m^2/s], core radius [m].
struct SegmentSoA {
  std::vector<double> ax, ay, az, bx, by, bz, gamma, core;
  CoreModel model = CoreModel::kVatistas;
  int size() const { return static_cast<int>(gamma.size()); }
  void resize(int n) {
    for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &gamma, &core}) v->assign(n, 0.0);
  }
};

/// A contiguous run of sources in tree order.
struct SourceRange {
  int begin;
  int end;
};

#if defined(__AVX512F__)
/// 1/√v and 1/v in double from the 14-bit estimates and two Newton steps (relative error ~1e-16, no
/// sqrt or division instruction: those issue one per 8–16 cycles on 512-bit doubles).
inline __m512d rsqrt_pd_nr2(__m512d v) {
  const __m512d half = _mm512_set1_pd(0.5), c15 = _mm512_set1_pd(1.5);
  const __m512d hv = _mm512_mul_pd(half, v);
  __m512d y = _mm512_rsqrt14_pd(v);
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(hv, _mm512_mul_pd(y, y), c15));
  return _mm512_mul_pd(y, _mm512_fnmadd_pd(hv, _mm512_mul_pd(y, y), c15));
}
inline __m512d rcp_pd_nr2(__m512d v) {
  const __m512d two = _mm512_set1_pd(2.0);
  __m512d y = _mm512_rcp14_pd(v);
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(v, y, two));
  return _mm512_mul_pd(y, _mm512_fnmadd_pd(v, y, two));
}

/// ρ^{−3} in single precision from y = rsqrt14(ρ²) (|e| ≤ 2^−14) and one Newton step taken on ρ^{−3}
/// itself: y³ (5/2 − 3/2 ρ² y²) = ρ^{−3} (1 − 7.5 e² + O(e³)), relative error ≤ 2.8e-8, below float
/// rounding, in five operations (a Newton step on 1/ρ and the cube take six). 0 where ρ² = 0 (the
/// singular self term).
inline __m512 rsqrt_cubed(__m512 r2, __m512 zero, __m512 c15, __m512 c25) {
  const __m512 y = _mm512_rsqrt14_ps(r2);
  const __m512 y2 = _mm512_mul_ps(y, y);
  const __m512 h = _mm512_fnmadd_ps(c15, _mm512_mul_ps(r2, y2), c25);
  return _mm512_maskz_mul_ps(_mm512_cmp_ps_mask(r2, zero, _CMP_GT_OQ), _mm512_mul_ps(y2, y), h);
}
#endif

/// ρ^{−3} in float for the portable (non-AVX-512) near-field loops; 0 where ρ² = 0 (the self term).
inline float inv_cubed_f32(float r2) {
  const float inv = r2 > 0.0f ? 1.0f / std::sqrt(r2) : 0.0f;
  return inv * inv * inv;
}

/// u += velocity at (x, y, z) of the particles in ranges[0..nr−1] (one accumulation, one reduction).
inline void p2p_particles(const ParticleSoA& s, const SourceRange* ranges, int nr, double x,
                          double y, double z, double* u) {
  const double* sx = s.x.data();
  const double* sy = s.y.data();
  const double* sz = s.z.data();
  const double* qx = s.ax.data();
  const double* qy = s.ay.data();
  const double* qz = s.az.data();
  const double* d2 = s.d2.data();
  double ux = 0.0, uy = 0.0, uz = 0.0;
#if defined(__AVX512F__)
  // 1/ρ from the 14-bit estimate and two Newton steps (rsqrt_pd_nr2: ~1e-16, no sqrt/div).
  const __m512d X = _mm512_set1_pd(x), Y = _mm512_set1_pd(y), Z = _mm512_set1_pd(z);
  const __m512d zero = _mm512_setzero_pd();
  __m512d ax = zero, ay = zero, az = zero;
  for (int r = 0; r < nr; ++r) {
    const int j1 = ranges[r].end;
    for (int j = ranges[r].begin; j < j1; j += 8) {
      const __mmask8 k = j + 8 <= j1 ? 0xFF : static_cast<__mmask8>((1u << (j1 - j)) - 1u);
      const __m512d dx = _mm512_sub_pd(X, _mm512_maskz_loadu_pd(k, sx + j));
      const __m512d dy = _mm512_sub_pd(Y, _mm512_maskz_loadu_pd(k, sy + j));
      const __m512d dz = _mm512_sub_pd(Z, _mm512_maskz_loadu_pd(k, sz + j));
      const __m512d r2 = _mm512_fmadd_pd(
          dx, dx, _mm512_fmadd_pd(dy, dy, _mm512_fmadd_pd(dz, dz, _mm512_maskz_loadu_pd(k, d2 + j))));
      const __m512d inv = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(r2, zero, _CMP_GT_OQ) & k,
                                              rsqrt_pd_nr2(r2));
      const __m512d inv3 = _mm512_mul_pd(inv, _mm512_mul_pd(inv, inv));
      const __m512d px = _mm512_maskz_loadu_pd(k, qx + j), py = _mm512_maskz_loadu_pd(k, qy + j),
                    pz = _mm512_maskz_loadu_pd(k, qz + j);
      ax = _mm512_fmadd_pd(_mm512_fmsub_pd(py, dz, _mm512_mul_pd(pz, dy)), inv3, ax);
      ay = _mm512_fmadd_pd(_mm512_fmsub_pd(pz, dx, _mm512_mul_pd(px, dz)), inv3, ay);
      az = _mm512_fmadd_pd(_mm512_fmsub_pd(px, dy, _mm512_mul_pd(py, dx)), inv3, az);
    }
  }
  ux = _mm512_reduce_add_pd(ax);
  uy = _mm512_reduce_add_pd(ay);
  uz = _mm512_reduce_add_pd(az);
#else
  for (int r = 0; r < nr; ++r) {
    const int j0 = ranges[r].begin, j1 = ranges[r].end;
#pragma omp simd reduction(+ : ux, uy, uz)
    for (int j = j0; j < j1; ++j) {
      const double dx = x - sx[j], dy = y - sy[j], dz = z - sz[j];
      const double r2 = dx * dx + dy * dy + dz * dz + d2[j];
      const double inv = r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
      const double inv3 = inv * inv * inv;
      ux += (qy[j] * dz - qz[j] * dy) * inv3;
      uy += (qz[j] * dx - qx[j] * dz) * inv3;
      uz += (qx[j] * dy - qy[j] * dx) * inv3;
    }
  }
#endif
  u[0] += kInvFourPi * ux;
  u[1] += kInvFourPi * uy;
  u[2] += kInvFourPi * uz;
}

/// A target cell's near-field particles gathered in single precision, positions relative to the
/// target cell's centre (so the float coordinates carry the local separation to ~6e-8 of the cell
/// size, not of the domain). Padded to a multiple of 16 with zero-strength, unit-core particles.
struct NearBufferF32 {
  HugeVector<float> x, y, z, ax, ay, az, d2;  // 64-byte aligned
  int n = 0;  ///< padded length
  /// Gathers the ranges from the float copy, each same-anchor stretch shifted by (anchor − c) in float
  /// (rounding ~6e-8 of the anchor–centre distance).
  void gather(const ParticleF32& s, const SourceRange* ranges, int nr, const double* c) {
    int total = 0;
    for (int r = 0; r < nr; ++r) total += ranges[r].end - ranges[r].begin;
    n = (total + 15) & ~15;
    for (auto* v : {&x, &y, &z, &ax, &ay, &az, &d2})
      if (static_cast<int>(v->size()) < n) v->resize(n);
    int k = 0;
    // Local pointers: the stores below may alias the members as far as the compiler knows.
    const float* sp[7] = {s.x.data(), s.y.data(), s.z.data(), s.ax.data(), s.ay.data(), s.az.data(),
                          s.d2.data()};
    float* dp[7] = {x.data(), y.data(), z.data(), ax.data(), ay.data(), az.data(), d2.data()};
    const int* run = s.run.data();
    const int* id = s.anchor_id.data();
    const double* anchors = s.anchor.data();
    for (int r = 0; r < nr; ++r) {
      for (int j = ranges[r].begin; j < ranges[r].end;) {
        const int e = std::min(ranges[r].end, run[j]);
        const double* a = anchors + 3 * id[j];
        const float o0 = static_cast<float>(a[0] - c[0]), o1 = static_cast<float>(a[1] - c[1]),
                    o2 = static_cast<float>(a[2] - c[2]);
        const int len = e - j;
#if defined(__AVX512F__)
        const __m512 v0 = _mm512_set1_ps(o0), v1 = _mm512_set1_ps(o1), v2 = _mm512_set1_ps(o2);
        for (int i = 0; i < len; i += 16) {
          const __mmask16 m = len - i >= 16 ? 0xFFFF : static_cast<__mmask16>((1u << (len - i)) - 1u);
          const int src = j + i, dst = k + i;
          _mm512_mask_storeu_ps(dp[0] + dst, m, _mm512_add_ps(_mm512_maskz_loadu_ps(m, sp[0] + src), v0));
          _mm512_mask_storeu_ps(dp[1] + dst, m, _mm512_add_ps(_mm512_maskz_loadu_ps(m, sp[1] + src), v1));
          _mm512_mask_storeu_ps(dp[2] + dst, m, _mm512_add_ps(_mm512_maskz_loadu_ps(m, sp[2] + src), v2));
          for (int a = 3; a < 7; ++a)
            _mm512_mask_storeu_ps(dp[a] + dst, m, _mm512_maskz_loadu_ps(m, sp[a] + src));
        }
#else
        for (int i = 0; i < len; ++i) {
          x[k + i] = s.x[j + i] + o0;
          y[k + i] = s.y[j + i] + o1;
          z[k + i] = s.z[j + i] + o2;
          ax[k + i] = s.ax[j + i];
          ay[k + i] = s.ay[j + i];
          az[k + i] = s.az[j + i];
          d2[k + i] = s.d2[j + i];
        }
#endif
        k += len;
        j = e;
      }
    }
    for (; k < n; ++k) {
      x[k] = y[k] = z[k] = ax[k] = ay[k] = az[k] = 0.0f;
      d2[k] = 1.0f;
    }
  }
};

/// u += velocity at (X, Y, Z) (relative to the buffer's centre) of the particles in b, in single
/// precision: ρ^{−3} from rsqrt14 and one Newton step (rsqrt_cubed: relative error ≤ 2.8e-8);
/// sums are carried in float over blocks of 512 sources and then added in double, so the rounding of
/// a near field of K sources stays at ~1e-7 relative rather than growing with K.
inline void p2p_particles_f32(const NearBufferF32& b, float X, float Y, float Z, double* u) {
  double ux = 0.0, uy = 0.0, uz = 0.0;
#if defined(__AVX512F__)
  const __m512 vx = _mm512_set1_ps(X), vy = _mm512_set1_ps(Y), vz = _mm512_set1_ps(Z);
  const __m512 c15 = _mm512_set1_ps(1.5f), c25 = _mm512_set1_ps(2.5f);
  const __m512 zero = _mm512_setzero_ps();
  for (int j0 = 0; j0 < b.n; j0 += 512) {
    const int j1 = std::min(b.n, j0 + 512);
    __m512 ax = zero, ay = zero, az = zero;
    for (int j = j0; j < j1; j += 16) {
      const __m512 dx = _mm512_sub_ps(vx, _mm512_loadu_ps(b.x.data() + j));
      const __m512 dy = _mm512_sub_ps(vy, _mm512_loadu_ps(b.y.data() + j));
      const __m512 dz = _mm512_sub_ps(vz, _mm512_loadu_ps(b.z.data() + j));
      const __m512 r2 = _mm512_fmadd_ps(
          dx, dx, _mm512_fmadd_ps(dy, dy, _mm512_fmadd_ps(dz, dz, _mm512_loadu_ps(b.d2.data() + j))));
      const __m512 inv3 = rsqrt_cubed(r2, zero, c15, c25);
      const __m512 px = _mm512_loadu_ps(b.ax.data() + j), py = _mm512_loadu_ps(b.ay.data() + j),
                   pz = _mm512_loadu_ps(b.az.data() + j);
      ax = _mm512_fmadd_ps(_mm512_fmsub_ps(py, dz, _mm512_mul_ps(pz, dy)), inv3, ax);
      ay = _mm512_fmadd_ps(_mm512_fmsub_ps(pz, dx, _mm512_mul_ps(px, dz)), inv3, ay);
      az = _mm512_fmadd_ps(_mm512_fmsub_ps(px, dy, _mm512_mul_ps(py, dx)), inv3, az);
    }
    ux += _mm512_reduce_add_ps(ax);
    uy += _mm512_reduce_add_ps(ay);
    uz += _mm512_reduce_add_ps(az);
  }
#else
  for (int j0 = 0; j0 < b.n; j0 += 512) {
    const int j1 = std::min(b.n, j0 + 512);
    float sx = 0.0f, sy = 0.0f, sz = 0.0f;
#pragma omp simd reduction(+ : sx, sy, sz)
    for (int j = j0; j < j1; ++j) {
      const float dx = X - b.x[j], dy = Y - b.y[j], dz = Z - b.z[j];
      const float r2 = dx * dx + dy * dy + dz * dz + b.d2[j];
      const float inv3 = inv_cubed_f32(r2);
      sx += (b.ay[j] * dz - b.az[j] * dy) * inv3;
      sy += (b.az[j] * dx - b.ax[j] * dz) * inv3;
      sz += (b.ax[j] * dy - b.ay[j] * dx) * inv3;
    }
    ux += sx;
    uy += sy;
    uz += sz;
  }
#endif
  u[0] += kInvFourPi * ux;
  u[1] += kInvFourPi * uy;
  u[2] += kInvFourPi * uz;
}

/// The same for four targets at once (each source block is loaded once for the four), u[3k..3k+2] of
/// target k. Four targets keep 12 accumulators and the 7 source vectors in registers.
inline void p2p_particles_f32_x4(const NearBufferF32& b, const float* X, const float* Y,
                                 const float* Z, double* const* u) {
#if defined(__AVX512F__)
  const __m512 c15 = _mm512_set1_ps(1.5f), c25 = _mm512_set1_ps(2.5f);
  const __m512 zero = _mm512_setzero_ps();
  __m512 vx[4], vy[4], vz[4];
  for (int k = 0; k < 4; ++k) {
    vx[k] = _mm512_set1_ps(X[k]);
    vy[k] = _mm512_set1_ps(Y[k]);
    vz[k] = _mm512_set1_ps(Z[k]);
  }
  double sum[4][3] = {};
  for (int j0 = 0; j0 < b.n; j0 += 512) {
    const int j1 = std::min(b.n, j0 + 512);
    __m512 ax[4], ay[4], az[4];
    for (int k = 0; k < 4; ++k) ax[k] = ay[k] = az[k] = zero;
    for (int j = j0; j < j1; j += 16) {
      const __m512 sx = _mm512_loadu_ps(b.x.data() + j), sy = _mm512_loadu_ps(b.y.data() + j),
                   sz = _mm512_loadu_ps(b.z.data() + j), sd = _mm512_loadu_ps(b.d2.data() + j);
      const __m512 px = _mm512_loadu_ps(b.ax.data() + j), py = _mm512_loadu_ps(b.ay.data() + j),
                   pz = _mm512_loadu_ps(b.az.data() + j);
      for (int k = 0; k < 4; ++k) {
        const __m512 dx = _mm512_sub_ps(vx[k], sx);
        const __m512 dy = _mm512_sub_ps(vy[k], sy);
        const __m512 dz = _mm512_sub_ps(vz[k], sz);
        const __m512 r2 = _mm512_fmadd_ps(dx, dx, _mm512_fmadd_ps(dy, dy, _mm512_fmadd_ps(dz, dz, sd)));
        const __m512 inv3 = rsqrt_cubed(r2, zero, c15, c25);
        ax[k] = _mm512_fmadd_ps(_mm512_fmsub_ps(py, dz, _mm512_mul_ps(pz, dy)), inv3, ax[k]);
        ay[k] = _mm512_fmadd_ps(_mm512_fmsub_ps(pz, dx, _mm512_mul_ps(px, dz)), inv3, ay[k]);
        az[k] = _mm512_fmadd_ps(_mm512_fmsub_ps(px, dy, _mm512_mul_ps(py, dx)), inv3, az[k]);
      }
    }
    for (int k = 0; k < 4; ++k) {
      sum[k][0] += _mm512_reduce_add_ps(ax[k]);
      sum[k][1] += _mm512_reduce_add_ps(ay[k]);
      sum[k][2] += _mm512_reduce_add_ps(az[k]);
    }
  }
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) u[k][c] += kInvFourPi * sum[k][c];
#else
  for (int k = 0; k < 4; ++k) p2p_particles_f32(b, X[k], Y[k], Z[k], u[k]);
#endif
}

/// Mutual near field of n targets and the particles in b, for targets that are particles of the
/// same set with the same δ² as every particle of b (so the regularised kernel is symmetric):
/// with r = x_i − x_j and w = (|r|² + δ²)^{−3/2} computed once per pair,
///   u_i += (1/4π) Σ_j w α_j × r      (the velocity of b at target i, as p2p_particles_f32),
///   v_j  = Σ_i w r × α_i              (target i's velocity at particle j, without the 1/4π),
/// which is Newton's third law for the vortex-particle velocity: 30 operations per 16 pairs for
/// both directions against 2 × 21 for two one-way passes. X, Y, Z are relative to b's centre and
/// QX, QY, QZ are the targets' strengths; v (3 rows of b.n floats, 64-byte aligned) is overwritten.
/// F is scratch of 48·n floats (64-byte aligned). Target sums are carried in float over blocks of
/// 512 sources and then added in double (as p2p_particles_f32); each v_j is a float sum over the
/// n ≤ a leaf's targets.
inline void p2p_particles_f32_mutual(const NearBufferF32& b, const float* X, const float* Y,
                                     const float* Z, const float* QX, const float* QY,
                                     const float* QZ, int n, double* u, float* vx, float* vy,
                                     float* vz, float* F) {
#if defined(__AVX512F__)
  const __m512 c15 = _mm512_set1_ps(1.5f), c25 = _mm512_set1_ps(2.5f);
  const __m512 zero = _mm512_setzero_ps();
  for (int j0 = 0; j0 < b.n; j0 += 512) {
    const int j1 = std::min(b.n, j0 + 512);
    for (int i = 0; i < 3 * n; ++i) _mm512_store_ps(F + 16 * i, zero);
    for (int j = j0; j < j1; j += 16) {
      const __m512 sx = _mm512_load_ps(b.x.data() + j), sy = _mm512_load_ps(b.y.data() + j),
                   sz = _mm512_load_ps(b.z.data() + j), sd = _mm512_load_ps(b.d2.data() + j);
      const __m512 px = _mm512_load_ps(b.ax.data() + j), py = _mm512_load_ps(b.ay.data() + j),
                   pz = _mm512_load_ps(b.az.data() + j);
      __m512 rx = zero, ry = zero, rz = zero;
      for (int i = 0; i < n; ++i) {
        const __m512 dx = _mm512_sub_ps(_mm512_set1_ps(X[i]), sx);
        const __m512 dy = _mm512_sub_ps(_mm512_set1_ps(Y[i]), sy);
        const __m512 dz = _mm512_sub_ps(_mm512_set1_ps(Z[i]), sz);
        const __m512 r2 = _mm512_fmadd_ps(dx, dx, _mm512_fmadd_ps(dy, dy, _mm512_fmadd_ps(dz, dz, sd)));
        const __m512 w = rsqrt_cubed(r2, zero, c15, c25);
        float* f = F + 48 * i;
        _mm512_store_ps(f, _mm512_fmadd_ps(_mm512_fmsub_ps(py, dz, _mm512_mul_ps(pz, dy)), w,
                                           _mm512_load_ps(f)));
        _mm512_store_ps(f + 16, _mm512_fmadd_ps(_mm512_fmsub_ps(pz, dx, _mm512_mul_ps(px, dz)), w,
                                                _mm512_load_ps(f + 16)));
        _mm512_store_ps(f + 32, _mm512_fmadd_ps(_mm512_fmsub_ps(px, dy, _mm512_mul_ps(py, dx)), w,
                                                _mm512_load_ps(f + 32)));
        const __m512 qx = _mm512_set1_ps(QX[i]), qy = _mm512_set1_ps(QY[i]),
                     qz = _mm512_set1_ps(QZ[i]);
        rx = _mm512_fmadd_ps(_mm512_fmsub_ps(dy, qz, _mm512_mul_ps(dz, qy)), w, rx);
        ry = _mm512_fmadd_ps(_mm512_fmsub_ps(dz, qx, _mm512_mul_ps(dx, qz)), w, ry);
        rz = _mm512_fmadd_ps(_mm512_fmsub_ps(dx, qy, _mm512_mul_ps(dy, qx)), w, rz);
      }
      _mm512_store_ps(vx + j, rx);
      _mm512_store_ps(vy + j, ry);
      _mm512_store_ps(vz + j, rz);
    }
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c)
        u[3 * i + c] += kInvFourPi * static_cast<double>(_mm512_reduce_add_ps(_mm512_load_ps(F + 48 * i + 16 * c)));
  }
#else
  (void)F;
  for (int j0 = 0; j0 < b.n; j0 += 512) {
    const int j1 = std::min(b.n, j0 + 512);
    for (int j = j0; j < j1; ++j) vx[j] = vy[j] = vz[j] = 0.0f;
    for (int i = 0; i < n; ++i) {
      float sx = 0.0f, sy = 0.0f, sz = 0.0f;
      for (int j = j0; j < j1; ++j) {
        const float dx = X[i] - b.x[j], dy = Y[i] - b.y[j], dz = Z[i] - b.z[j];
        const float r2 = dx * dx + dy * dy + dz * dz + b.d2[j];
        const float w = inv_cubed_f32(r2);
        sx += (b.ay[j] * dz - b.az[j] * dy) * w;
        sy += (b.az[j] * dx - b.ax[j] * dz) * w;
        sz += (b.ax[j] * dy - b.ay[j] * dx) * w;
        vx[j] += (dy * QZ[i] - dz * QY[i]) * w;
        vy[j] += (dz * QX[i] - dx * QZ[i]) * w;
        vz[j] += (dx * QY[i] - dy * QX[i]) * w;
      }
      u[3 * i] += kInvFourPi * sx;
      u[3 * i + 1] += kInvFourPi * sy;
      u[3 * i + 2] += kInvFourPi * sz;
    }
  }
#endif
}

/// u += velocity at (x, y, z) of particles j0..j1−1.
inline void p2p_particles(const ParticleSoA& s, int j0, int j1, double x, double y, double z,
                          double* u) {
  const SourceRange r{j0, j1};
  p2p_particles(s, &r, 1, x, y, z, u);
}

/// u += velocity and g += gradient (g[a + 3b] = ∂u_a/∂x_b) of particles j0..j1−1.
inline void p2p_particles_gradient(const ParticleSoA& s, int j0, int j1, double x, double y,
                                   double z, double* u, double* g) {
  const double* sx = s.x.data();
  const double* sy = s.y.data();
  const double* sz = s.z.data();
  const double* qx = s.ax.data();
  const double* qy = s.ay.data();
  const double* qz = s.az.data();
  const double* d2 = s.d2.data();
  double ux = 0.0, uy = 0.0, uz = 0.0;
  double g00 = 0, g10 = 0, g20 = 0, g01 = 0, g11 = 0, g21 = 0, g02 = 0, g12 = 0, g22 = 0;
#pragma omp simd reduction(+ : ux, uy, uz, g00, g10, g20, g01, g11, g21, g02, g12, g22)
  for (int j = j0; j < j1; ++j) {
    const double dx = x - sx[j], dy = y - sy[j], dz = z - sz[j];
    const double r2 = dx * dx + dy * dy + dz * dz + d2[j];
    const double inv = r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
    const double inv3 = inv * inv * inv;
    const double inv5 = 3.0 * inv3 * inv * inv;
    const double cx = qy[j] * dz - qz[j] * dy;
    const double cy = qz[j] * dx - qx[j] * dz;
    const double cz = qx[j] * dy - qy[j] * dx;
    ux += cx * inv3;
    uy += cy * inv3;
    uz += cz * inv3;
    // (α × e_b)_a ρ^-3 − 3 (α × r)_a r_b ρ^-5
    g00 += -cx * dx * inv5;
    g10 += qz[j] * inv3 - cy * dx * inv5;
    g20 += -qy[j] * inv3 - cz * dx * inv5;
    g01 += -qz[j] * inv3 - cx * dy * inv5;
    g11 += -cy * dy * inv5;
    g21 += qx[j] * inv3 - cz * dy * inv5;
    g02 += qy[j] * inv3 - cx * dz * inv5;
    g12 += -qx[j] * inv3 - cy * dz * inv5;
    g22 += -cz * dz * inv5;
  }
  u[0] += kInvFourPi * ux;
  u[1] += kInvFourPi * uy;
  u[2] += kInvFourPi * uz;
  const double gs[9] = {g00, g10, g20, g01, g11, g21, g02, g12, g22};
  for (int k = 0; k < 9; ++k) g[k] += kInvFourPi * gs[k];
}

/// u += velocity of segments j0..j1−1: rotorlab/biot_savart.hpp's segment_velocity written over the
/// struct of arrays so that the compiler vectorises it (same operations, same special cases).
template <CoreModel kModel>
inline void p2p_segments_velocity(const SegmentSoA& s, int j0, int j1, double x, double y, double z,
                                  double* u) {
  const double* ax = s.ax.data();
  const double* ay = s.ay.data();
  const double* az = s.az.data();
  const double* bx = s.bx.data();
  const double* by = s.by.data();
  const double* bz = s.bz.data();
  const double* gm = s.gamma.data();
  const double* rc = s.core.data();
  double ux = 0.0, uy = 0.0, uz = 0.0;
#pragma omp simd reduction(+ : ux, uy, uz)
  for (int j = j0; j < j1; ++j) {
    const double r0x = bx[j] - ax[j], r0y = by[j] - ay[j], r0z = bz[j] - az[j];
    const double r1x = x - ax[j], r1y = y - ay[j], r1z = z - az[j];
    const double r2x = x - bx[j], r2y = y - by[j], r2z = z - bz[j];
    const double l2 = r0x * r0x + r0y * r0y + r0z * r0z;
    const double n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z);
    const double n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
    const double tiny = 1e-12 * std::sqrt(l2);
    const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
    const double il2 = l2 > 0.0 ? 1.0 / l2 : 0.0;
    const double q = (cx * cx + cy * cy + cz * cz) * il2;
    const double in1 = n1 > tiny ? 1.0 / n1 : 0.0, in2 = n2 > tiny ? 1.0 / n2 : 0.0;
    const double sdot = r0x * (r1x * in1 - r2x * in2) + r0y * (r1y * in1 - r2y * in2) +
                        r0z * (r1z * in1 - r2z * in2);
    const double rc2 = rc[j] * rc[j];
    double w;
    if constexpr (kModel == CoreModel::kVatistas) {
      w = 1.0 / std::sqrt(rc2 * rc2 + q * q);
    } else if constexpr (kModel == CoreModel::kScully) {
      w = 1.0 / (rc2 + q);
    } else {
      w = (q < rc2 || q <= tiny * tiny) ? 0.0 : 1.0 / q;
    }
    const bool on = l2 > 0.0 && n1 > tiny && n2 > tiny && std::isfinite(w);
    const double f = on ? gm[j] * sdot * w * il2 : 0.0;
    ux += f * cx;
    uy += f * cy;
    uz += f * cz;
  }
  u[0] += kInvFourPi * ux;
  u[1] += kInvFourPi * uy;
  u[2] += kInvFourPi * uz;
}

#if defined(__AVX512F__)
/// p2p_segments_velocity with AVX-512 intrinsics: the same operations and special cases, with 1/√
/// and 1/x from rsqrt14/rcp14 and two Newton steps.
template <CoreModel kModel>
inline void p2p_segments_velocity_avx512(const SegmentSoA& s, int j0, int j1, double x, double y,
                                         double z, double* u) {
  const __m512d X = _mm512_set1_pd(x), Y = _mm512_set1_pd(y), Z = _mm512_set1_pd(z);
  const __m512d zero = _mm512_setzero_pd(), tiny_rel = _mm512_set1_pd(1e-24);
  const __m512d big = _mm512_set1_pd(1e300);
  __m512d ux = zero, uy = zero, uz = zero;
  for (int j = j0; j < j1; j += 8) {
    const __mmask8 m = j1 - j >= 8 ? 0xFF : static_cast<__mmask8>((1u << (j1 - j)) - 1u);
    const __m512d ax = _mm512_maskz_loadu_pd(m, s.ax.data() + j), ay = _mm512_maskz_loadu_pd(m, s.ay.data() + j),
                  az = _mm512_maskz_loadu_pd(m, s.az.data() + j), bx = _mm512_maskz_loadu_pd(m, s.bx.data() + j),
                  by = _mm512_maskz_loadu_pd(m, s.by.data() + j), bz = _mm512_maskz_loadu_pd(m, s.bz.data() + j);
    const __m512d gm = _mm512_maskz_loadu_pd(m, s.gamma.data() + j);
    const __m512d rc = _mm512_maskz_loadu_pd(m, s.core.data() + j);
    const __m512d r0x = _mm512_sub_pd(bx, ax), r0y = _mm512_sub_pd(by, ay), r0z = _mm512_sub_pd(bz, az);
    const __m512d r1x = _mm512_sub_pd(X, ax), r1y = _mm512_sub_pd(Y, ay), r1z = _mm512_sub_pd(Z, az);
    const __m512d r2x = _mm512_sub_pd(X, bx), r2y = _mm512_sub_pd(Y, by), r2z = _mm512_sub_pd(Z, bz);
    const __m512d l2 = _mm512_fmadd_pd(r0x, r0x, _mm512_fmadd_pd(r0y, r0y, _mm512_mul_pd(r0z, r0z)));
    const __m512d m1 = _mm512_fmadd_pd(r1x, r1x, _mm512_fmadd_pd(r1y, r1y, _mm512_mul_pd(r1z, r1z)));
    const __m512d m2 = _mm512_fmadd_pd(r2x, r2x, _mm512_fmadd_pd(r2y, r2y, _mm512_mul_pd(r2z, r2z)));
    const __m512d tiny2 = _mm512_mul_pd(tiny_rel, l2);  // (1e-12 |r0|)²
    const __m512d cx = _mm512_fmsub_pd(r1y, r2z, _mm512_mul_pd(r1z, r2y));
    const __m512d cy = _mm512_fmsub_pd(r1z, r2x, _mm512_mul_pd(r1x, r2z));
    const __m512d cz = _mm512_fmsub_pd(r1x, r2y, _mm512_mul_pd(r1y, r2x));
    const __m512d il2 = rcp_pd_nr2(l2);
    const __m512d q = _mm512_mul_pd(_mm512_fmadd_pd(cx, cx, _mm512_fmadd_pd(cy, cy, _mm512_mul_pd(cz, cz))), il2);
    const __m512d in1 = rsqrt_pd_nr2(m1), in2 = rsqrt_pd_nr2(m2);
    const __m512d sdot = _mm512_fmadd_pd(
        r0x, _mm512_fmsub_pd(r1x, in1, _mm512_mul_pd(r2x, in2)),
        _mm512_fmadd_pd(r0y, _mm512_fmsub_pd(r1y, in1, _mm512_mul_pd(r2y, in2)),
                        _mm512_mul_pd(r0z, _mm512_fmsub_pd(r1z, in1, _mm512_mul_pd(r2z, in2)))));
    const __m512d rc2 = _mm512_mul_pd(rc, rc);
    __m512d w;
    __mmask8 wok;
    if constexpr (kModel == CoreModel::kVatistas) {
      const __m512d v = _mm512_fmadd_pd(rc2, rc2, _mm512_mul_pd(q, q));
      w = rsqrt_pd_nr2(v);
      wok = _mm512_cmp_pd_mask(v, zero, _CMP_GT_OQ);
    } else if constexpr (kModel == CoreModel::kScully) {
      const __m512d v = _mm512_add_pd(rc2, q);
      w = rcp_pd_nr2(v);
      wok = _mm512_cmp_pd_mask(v, zero, _CMP_GT_OQ);
    } else {
      w = rcp_pd_nr2(q);
      wok = _mm512_cmp_pd_mask(q, rc2, _CMP_GE_OQ) &
            _mm512_cmp_pd_mask(q, tiny2, _CMP_GT_OQ) &  // q > tiny² = 1e-24 l2
            _mm512_cmp_pd_mask(q, zero, _CMP_GT_OQ);
    }
    // on: l2 > 0, |r1| > tiny, |r2| > tiny, w finite (as in p2p_segments_velocity).
    const __mmask8 on = m & wok & _mm512_cmp_pd_mask(l2, zero, _CMP_GT_OQ) &
                        _mm512_cmp_pd_mask(m1, tiny2, _CMP_GT_OQ) &
                        _mm512_cmp_pd_mask(m2, tiny2, _CMP_GT_OQ) &
                        _mm512_cmp_pd_mask(w, big, _CMP_LT_OQ);
    const __m512d f = _mm512_maskz_mul_pd(on, _mm512_mul_pd(gm, sdot), _mm512_mul_pd(w, il2));
    ux = _mm512_fmadd_pd(f, cx, ux);
    uy = _mm512_fmadd_pd(f, cy, uy);
    uz = _mm512_fmadd_pd(f, cz, uz);
  }
  u[0] += kInvFourPi * _mm512_reduce_add_pd(ux);
  u[1] += kInvFourPi * _mm512_reduce_add_pd(uy);
  u[2] += kInvFourPi * _mm512_reduce_add_pd(uz);
}
#endif

inline void p2p_segments_velocity(const SegmentSoA& s, int j0, int j1, double x, double y, double z,
                                  double* u) {
#if defined(__AVX512F__)
  switch (s.model) {
    case CoreModel::kVatistas: return p2p_segments_velocity_avx512<CoreModel::kVatistas>(s, j0, j1, x, y, z, u);
    case CoreModel::kScully: return p2p_segments_velocity_avx512<CoreModel::kScully>(s, j0, j1, x, y, z, u);
    case CoreModel::kSingular: return p2p_segments_velocity_avx512<CoreModel::kSingular>(s, j0, j1, x, y, z, u);
  }
#else
  switch (s.model) {
    case CoreModel::kVatistas: return p2p_segments_velocity<CoreModel::kVatistas>(s, j0, j1, x, y, z, u);
    case CoreModel::kScully: return p2p_segments_velocity<CoreModel::kScully>(s, j0, j1, x, y, z, u);
    case CoreModel::kSingular: return p2p_segments_velocity<CoreModel::kSingular>(s, j0, j1, x, y, z, u);
  }
#endif
}

/// u += velocity (and g += gradient when g is not null) of segments j0..j1−1.
inline void p2p_segments(const SegmentSoA& s, int j0, int j1, double x, double y, double z,
                         double* u, double* g) {
  const Vec3 p(x, y, z);
  Vec3 sum = Vec3::Zero();
  Mat3 gsum = Mat3::Zero();
  for (int j = j0; j < j1; ++j) {
    const Vec3 a(s.ax[j], s.ay[j], s.az[j]);
    const Vec3 b(s.bx[j], s.by[j], s.bz[j]);
    if (g == nullptr) {
      sum += segment_velocity(p, a, b, s.gamma[j], s.core[j], s.model);
    } else {
      Vec3 uj;
      Mat3 gj;
      segment_velocity_gradient(p, a, b, s.gamma[j], s.core[j], s.model, uj, gj);
      sum += uj;
      gsum += gj;
    }
  }
  for (int k = 0; k < 3; ++k) u[k] += sum(k);
  if (g != nullptr)
    for (int k = 0; k < 9; ++k) g[k] += gsum.data()[k];
}

}  // namespace rotorlab::velocity
