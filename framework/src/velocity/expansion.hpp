// velocity/expansion.hpp — Cartesian Taylor expansions of the regularised Laplace kernel (private).
//
// G(r) = (|r|² + δ²)^{-1/2}. Multi-indices n = (n_x, n_y, n_z) with |n| ≤ p are numbered by total
// degree, so the first C(q+3,3) coefficients are those with |n| ≤ q. For a vector charge set:
//   multipole about z:  M_n = Σ_j α_j b_j^n / n!,  b_j = y_j − z,
//   far field:          ψ(x) = Σ_n (−1)^{|n|} M_n D^n G(x − z)   (times 1/4π, applied at the end),
//   M2M (child c → parent p, d = z_c − z_p): M_n(p) = Σ_{k ≤ n} M_k(c) d^{n−k}/(n−k)!,
//   M2L (source A → target B): L_m = (−1)^{|m|} Σ_{|n| ≤ p−|m|} M_n D^{n+m} G(z_A − z_B), L_m = D^m ψ(z_B),
//   L2L / L2P (d = x − z_B):   D^m ψ(x) = Σ_{|k| ≤ p−|m|} L_{m+k} d^k / k!.
// The Taylor coefficients a_n = D^n G / n! obey (Lindsay & Krasny 2001, JCP 172:879, eq. 18, written for
// derivatives in r; valid for δ > 0):
//   |n| ρ² a_n + (2|n| − 1) Σ_i r_i a_{n−e_i} + (|n| − 1) Σ_i a_{n−2e_i} = 0,   ρ² = |r|² + δ².
// Coefficient arrays are laid out [component 0..2][coefficient], i.e. 3·size() doubles.
#pragma once
#include <vector>

#include "rotorlab/export.hpp"

namespace rotorlab::velocity {

class ROTORLAB_API Expansion {  // exported for the unit tests
 public:
  explicit Expansion(int order);

  int order() const { return p_; }
  int size() const { return n_; }  ///< coefficients per component, C(p+3,3)

  /// out[n] = b^n / n! for |n| ≤ p.
  void monomials(double bx, double by, double bz, double* out) const;
  /// D[n] = D^n G(r) for |n| ≤ p, with ρ² = |r|² + delta2.
  void derivatives(double rx, double ry, double rz, double delta2, double* D) const;
  /// M += α b^n/n! (b = source − centre); scratch holds size() doubles.
  void p2m(double bx, double by, double bz, const double alpha[3], double* M, double* scratch) const;
  /// M += Σ_i s α_i b_i^n/n! over count particles (b_i = (x_i, y_i, z_i) − centre), eight particles
  /// in SIMD lanes and one lane sum per coefficient at the end. scratch: m2m_scratch() doubles.
  void p2m_particles(const double* x, const double* y, const double* z, const double* ax,
                     const double* ay, const double* az, int count, const double centre[3],
                     double s, double* M, double* scratch) const;
  /// parent += child shifted by d = z_child − z_parent; scratch holds size() doubles.
  void m2m(const double* child, double dx, double dy, double dz, double* parent,
           double* scratch) const;
  /// parent += Σ_l child[l] shifted by d_l = z_child,l − z_parent, for count ≤ 8 children at once
  /// (children in SIMD lanes: the same sums as m2m(), in gather form, with 8× fewer instructions).
  /// scratch holds m2m_scratch() doubles.
  void m2m_children(const double* const* child, const double* dx, const double* dy,
                    const double* dz, int count, double* parent, double* scratch) const;
  int m2m_scratch() const { return 8 * (4 * n_ + 3) + 8; }
  /// child[l] += parent shifted by d_l = z_child,l − z_parent for count ≤ 8 children at once
  /// (children in SIMD lanes, the parent coefficients broadcast). scratch: m2m_scratch() doubles.
  void l2l_children(const double* parent, const double* dx, const double* dy, const double* dz,
                    int count, double* const* child, double* scratch) const;
  /// L += M2L(M) for r = z_source − z_target; scratch holds 5·size()+1 doubles.
  void m2l(const double* M, double rx, double ry, double rz, double delta2, double* L,
           double* scratch) const;
  /// child += parent shifted by d = z_child − z_parent; scratch holds size() doubles.
  void l2l(const double* parent, double dx, double dy, double dz, double* child,
           double* scratch) const;
  /// At d = x − z: grad[3c + k] = ∂ψ_c/∂x_k; if hess is not null, hess[6c + s] = ∂²ψ_c/∂x_k∂x_l for
  /// s over (xx, xy, xz, yy, yz, zz). scratch holds size() doubles.
  void l2p(const double* L, double dx, double dy, double dz, double* grad, double* hess,
           double* scratch) const;
  /// Velocity u = ∇ × ψ of the local expansion L (about z) at count targets d_i = x_i − z, added to
  /// u[3i..3i+2]. The curl is taken on the coefficients first, V_a[j] = ε_abc L_c[j + e_b] for
  /// |j| ≤ p − 1, so each target costs one monomial table and 3·C(p+2,3) multiply-adds, with eight
  /// targets per SIMD lane set. scratch holds vel_scratch() doubles.
  void l2p_velocity(const double* L, const double* dx, const double* dy, const double* dz, int count,
                    double* u, double* scratch) const;
  int vel_scratch() const { return 3 * n_ + 8 * n_ + 8 * 3; }
  /// Interactions per batched M2L (SIMD lanes).
  static constexpr int kBatch = 8;
  /// Doubles of scratch for m2l_batch().
  int batch_scratch() const { return (n_ + 1) * kBatch + 3 * n_ * kBatch + 4 * kBatch; }
  /// acc += M2L of count ≤ kBatch source expansions M[l] at r_l = z_source − z_target (δ² d2[l]) onto one
  /// target, lane l kept apart: acc[(c·size() + m)·kBatch + l] (3·size()·kBatch doubles). The sign
  /// (−1)^{|m|} and the sum over lanes are applied by m2l_reduce().
  void m2l_batch(const double* const* M, const double* rx, const double* ry, const double* rz,
                 const double* d2, int count, double* acc, double* scratch) const;
  /// L += the lane sums of acc (with the sign (−1)^{|m|}).
  void m2l_reduce(const double* acc, double* L) const;

  /// Single-precision M2L, kBatchF32 interactions per call, for tolerances ≥ 1e-5. Each lane is
  /// scaled by its own distance s_l = ρ_l (G is homogeneous of degree −1, so D^kG(r) = s^{−|k|−1}
  /// D^kG(r/s) with δ/s): the float data are M_n s^{−|n|} ≤ |α| θ^{|n|} and D^kG(r/s) = O(1), free of
  /// overflow whatever the units. The lane's result, s^{|m|+1} L_m, is accumulated as
  /// acc[(c·size() + m)·kBatchF32 + l] += (R/s_l)^{|m|+1} · (s_l^{|m|+1} L_m), with R ≤ min s_l a
  /// per-target-cell scale, so acc holds R^{|m|+1} L_m with factors ≤ 1. Rounding: ~1e-7 relative.
  static constexpr int kBatchF32 = 16;
  /// Floats per cell of a scaled single-precision multipole: 3·size() rounded up to 16.
  int stride_f32() const { return (3 * n_ + 15) & ~15; }
  /// out[c·size() + n] = M[c·size() + n] / R^{|n|} in float, zero padding to stride_f32().
  void to_scaled_f32(const double* M, double R, float* out) const;
  int batch_scratch_f32() const {
    return (n_ + 1) * kBatchF32 + stride_f32() * kBatchF32 + 2 * (p_ + 6) * kBatchF32 + 16;
  }
  /// Mf[l] are to_scaled_f32() copies with scales RS[l]; r_l = z_source − z_target, δ² d2[l].
  /// order ≤ p truncates the translation to |n| + |m| ≤ order (the coefficient numbering by degree
  /// makes that a prefix of every table), for pairs well inside the acceptance criterion.
  /// first: acc is written, not accumulated (and its rows above `order` zeroed), which saves zeroing
  /// the 3·size()·16 floats per target cell; a target's first batch must have its largest order.
  void m2l_batch_f32(const float* const* Mf, const double* RS, const double* rx, const double* ry,
                     const double* rz, const double* d2, int count, double R, int order,
                     float* acc, float* scratch, bool first = false) const;
  /// L += (−1)^{|m|} R^{−|m|−1} Σ_l acc (lane sums in a fixed order, in double).
  /// assign: L is written instead of added to (a fresh local, so it need not be zeroed first).
  void m2l_reduce_f32(const float* acc, double R, double* L, bool assign = false) const;
  /// Number of multiply–adds in one M2L (for the P2P/M2L cost balance).
  long long m2l_cost() const { return m2l_cost_; }

 private:
  int index(int i, int j, int k) const { return idx_[(i * (p_ + 1) + j) * (p_ + 1) + k]; }
  // Eight-lane monomial table: b[c·8 + l] = d_l[c], mono[t·8 + l] = d_l^t / t! for t < terms
  // (lanes ≥ count get d = 0). Shared by m2m_children, l2l_children and l2p_velocity.
  void lane_monomials(const double* dx, const double* dy, const double* dz, int count, int terms,
                      double* b, double* mono) const;
  // For coefficient m: shift_[shift_begin_[m] + t] = index(n_t + m) for t < count(p − |m|).
  void shift(const double* from, const double* weights, int m, double out[3]) const;

  int p_;
  int n_;
  long long m2l_cost_ = 0;
  std::vector<int> idx_;
  std::vector<int> ex_, ey_, ez_, deg_;
  std::vector<int> row_deg_;                  // |n| of float lane row j = c·size() + n (0 for padding)
  std::vector<int> mono_from_, mono_dir_;     // mono[n] = mono[from] * b[dir] / n_dir
  std::vector<double> mono_scale_;
  std::vector<int> minus_[3], minus2_[3];     // index of n − e_i, n − 2e_i (n_ = the zero slot)
  std::vector<double> fact_;                  // n!
  std::vector<double> sign_;                  // (−1)^{|n|}
  std::vector<double> rc1_, rc2_;             // −(2|n|−1)/|n|, −(|n|−1)/|n| (recurrence weights)
  std::vector<int> shift_, shift_begin_, shift_count_;
  std::vector<int> shiftW_;                   // shift_ · kBatchF32 (float offsets into a lane table)
  std::vector<int> gather_begin_, gather_k_, gather_t_;  // M2M gather form: n ← (k, t), ×8 offsets
  template <int NB>
  int m2l_block_f32(int m, int me, int cnt, const float* gk, const float* D, const float* MB,
                    float* acc, bool first) const;
  int first_[3], second_[6];                  // indices of e_k and e_k + e_l
};

}  // namespace rotorlab::velocity
