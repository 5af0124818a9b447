// vtm_grid.cpp — sparse block grid: deposition, adaptation and the conservative WAF sweeps.
#include "vtm_grid.hpp"

#include <algorithm>
#include <cmath>

namespace rotorlab::vtm {

namespace {
int floordiv(long a, int b) { return static_cast<int>(a >= 0 ? a / b : -((-a + b - 1) / b)); }
int cell_index(int i, int j, int k) { return i + kB * j + kB * kB * k; }
}  // namespace

int Grid::ensure(int x, int y, int z) {
  const int f = find(x, y, z);
  if (f >= 0) return f;
  Block b;
  b.b[0] = x;
  b.b[1] = y;
  b.b[2] = z;
  std::fill(std::begin(b.nb), std::end(b.nb), -1);
  if (classify_) {
    for (int c = 0; c < kB3; ++c) {
      b.own[c] = classify_(centre(b, c));
      if (b.own[c] != 0) b.all_owned = false;
    }
  }
  blocks_.push_back(b);
  const int id = static_cast<int>(blocks_.size()) - 1;
  index_[key(x, y, z)] = id;
  return id;
}

void Grid::cell_of(const Vec3& p, long I[3]) const {
  for (int d = 0; d < 3; ++d) I[d] = static_cast<long>(std::floor((p(d) - origin_(d)) / h_));
}

Vec3 Grid::centre(const Block& k, int c) const {
  const int i = c % kB, j = (c / kB) % kB, l = c / (kB * kB);
  return origin_ + h_ * Vec3(kB * k.b[0] + i + 0.5, kB * k.b[1] + j + 0.5, kB * k.b[2] + l + 0.5);
}

Vec3 Grid::centre_containing(const Vec3& p) const {
  long I[3];
  cell_of(p, I);
  return origin_ + h_ * Vec3(I[0] + 0.5, I[1] + 0.5, I[2] + 0.5);
}

void Grid::add(const Vec3& p, const Vec3& dw) {
  long I[3];
  cell_of(p, I);
  const int id = ensure(floordiv(I[0], kB), floordiv(I[1], kB), floordiv(I[2], kB));
  Block& b = blocks_[id];
  const int c = cell_index(static_cast<int>(I[0] - kB * b.b[0]), static_cast<int>(I[1] - kB * b.b[1]),
                           static_cast<int>(I[2] - kB * b.b[2]));
  for (int d = 0; d < 3; ++d) b.w[d][c] += dw(d);
}

void Grid::deposit(const Vec3& a, const Vec3& b, double gamma) {
  const Vec3 s = b - a;
  if (s.squaredNorm() == 0.0 || gamma == 0.0) return;
  // Parameters where the segment crosses cell faces (Cell) or the planes through the cell
  // centres (AreaWeighted: each piece then lies within one 2×2×2 stencil).
  const double shift = deposition_ == Deposition::AreaWeighted ? 0.5 : 0.0;
  std::vector<double> t{0.0, 1.0};
  for (int d = 0; d < 3; ++d) {
    if (s(d) == 0.0) continue;
    const double x0 = (a(d) - origin_(d)) / h_ - shift, x1 = (b(d) - origin_(d)) / h_ - shift;
    for (double f = std::floor(std::min(x0, x1)) + 1.0; f < std::max(x0, x1); f += 1.0)
      t.push_back((f - x0) / (x1 - x0));
  }
  std::sort(t.begin(), t.end());
  const double inv_vol = 1.0 / (h_ * h_ * h_);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double dt = t[k + 1] - t[k];
    if (dt <= 0.0) continue;
    const Vec3 m = a + 0.5 * (t[k] + t[k + 1]) * s;
    const Vec3 dw = gamma * dt * inv_vol * s;
    if (deposition_ == Deposition::Cell) {
      add(m, dw);
      continue;
    }
    // Trilinear (cloud-in-cell) weights of the piece's midpoint on the 8 nearest cell centres:
    // Σ weights = 1 and Σ weights · centre = m, so Σ ω h³ and Σ x ω h³ are both exact.
    Eigen::Array3d f = (m - origin_).array() / h_ - 0.5;
    const Eigen::Array3d i0 = f.floor();
    f -= i0;
    for (int c = 0; c < 8; ++c) {
      double wgt = 1.0;
      Vec3 x;
      for (int d = 0; d < 3; ++d) {
        const int o = (c >> d) & 1;
        wgt *= o ? f(d) : 1.0 - f(d);
        x(d) = origin_(d) + (i0(d) + o + 0.5) * h_;
      }
      if (wgt != 0.0) add(x, wgt * dw);
    }
  }
}

Vec3 Grid::total() const {
  Vec3 sum = Vec3::Zero();
  for (const Block& b : blocks_)
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < kB3; ++c) sum(d) += b.w[d][c];
  return sum * h_ * h_ * h_;
}

double Grid::update_max() {
  double g = 0.0;
  for (Block& b : blocks_) {
    double m2 = 0.0;
    for (int c = 0; c < kB3; ++c)
      m2 = std::max(m2, b.w[0][c] * b.w[0][c] + b.w[1][c] * b.w[1][c] + b.w[2][c] * b.w[2][c]);
    b.wmax = std::sqrt(m2);
    g = std::max(g, b.wmax);
  }
  return g;
}

void Grid::link() {
  for (Block& b : blocks_)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          b.nb[(dx + 1) + 3 * (dy + 1) + 9 * (dz + 1)] = find(b.b[0] + dx, b.b[1] + dy, b.b[2] + dz);
}

Vec3 Grid::adapt(double eps_on, double eps_off, const Vec3& c, double max_distance, double gmax,
                 double* deleted_abs) {
  const double own_max = update_max();
  const double g = gmax < 0.0 ? own_max : gmax;
  Vec3 deleted = Vec3::Zero();
  if (g == 0.0) return deleted;
  // Activation: neighbours of vortical blocks (new blocks are appended; iterate the old ones only).
  const std::size_t n0 = blocks_.size();
  for (std::size_t i = 0; i < n0; ++i) {
    if (blocks_[i].wmax <= eps_on * g) continue;
    const int x = blocks_[i].b[0], y = blocks_[i].b[1], z = blocks_[i].b[2];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) ensure(x + dx, y + dy, z + dz);
  }
  link();
  // Deletion: quiet blocks (hysteresis) and blocks beyond max_distance.
  std::vector<char> drop(blocks_.size(), 0);
  const double half = 0.5 * kB * h_;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    Block& b = blocks_[i];
    const Vec3 bc = origin_ + h_ * kB * Vec3(b.b[0], b.b[1], b.b[2]) + Vec3::Constant(half);
    if (max_distance > 0.0 && (bc - c).norm() > max_distance) {
      drop[i] = 1;
      continue;
    }
    bool loud_neighbour = false;
    for (int n : b.nb)
      if (n >= 0 && blocks_[n].wmax > eps_on * g) loud_neighbour = true;
    if (b.wmax < eps_off * g && !loud_neighbour) {
      if (++b.quiet >= 4) drop[i] = 1;
    } else {
      b.quiet = 0;
    }
  }
  if (std::find(drop.begin(), drop.end(), 1) == drop.end()) return deleted;
  std::vector<Block> kept;
  kept.reserve(blocks_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (!drop[i]) {
      kept.push_back(blocks_[i]);
      continue;
    }
    for (int c2 = 0; c2 < kB3; ++c2) {
      const Vec3 w(blocks_[i].w[0][c2], blocks_[i].w[1][c2], blocks_[i].w[2][c2]);
      deleted += w;
      if (deleted_abs) *deleted_abs += w.norm() * h_ * h_ * h_;
    }
  }
  blocks_.swap(kept);
  index_.clear();
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    index_[key(blocks_[i])] = static_cast<int>(i);
  link();
  return deleted * h_ * h_ * h_;
}

double Grid::max_speed() const {
  double m = 0.0;
  for (const Block& b : blocks_)
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < kB3; ++c) m = std::max(m, std::abs(b.u[d][c]));
  return m;
}

const Block* Grid::face_neighbour(const Block& B, int c, int d, int side, int& nc) const {
  int q[3] = {c % kB, (c / kB) % kB, c / (kB * kB)}, o[3] = {0, 0, 0};
  q[d] += side == 0 ? -1 : 1;
  if (q[d] < 0) {
    q[d] += kB;
    o[d] = -1;
  } else if (q[d] >= kB) {
    q[d] -= kB;
    o[d] = 1;
  }
  nc = cell_index(q[0], q[1], q[2]);
  if (o[d] == 0) return &B;
  const int id = B.nb[(o[0] + 1) + 3 * (o[1] + 1) + 9 * (o[2] + 1)];
  return id >= 0 ? &blocks_[static_cast<std::size_t>(id)] : nullptr;
}

Grid::Production Grid::production() const {
  Production P;
  const double vol = h_ * h_ * h_, inv2h = 0.5 / h_;
  for (const Block& B : blocks_)
    for (int c = 0; c < kB3; ++c) {
      if (!B.vortical(c) || B.own[c] != 0) continue;
      // The cells at ±1 along each axis: block and index.
      const Block* nbB[3][2];
      int nbc[3][2];
      bool ok = true;
      for (int d = 0; d < 3 && ok; ++d)
        for (int s = 0; s < 2 && ok; ++s) {
          nbB[d][s] = face_neighbour(B, c, d, s, nbc[d][s]);
          ok = nbB[d][s] != nullptr && nbB[d][s]->own[nbc[d][s]] == 0;
        }
      if (!ok) continue;
      const Vec3 w(B.w[0][c], B.w[1][c], B.w[2][c]), u(B.u[0][c], B.u[1][c], B.u[2][c]);
      double g[3][3], divw = 0.0;  // g[a][d] = ∂_d u_a
      for (int d = 0; d < 3; ++d) {
        const Block &m = *nbB[d][0], &p = *nbB[d][1];
        for (int a = 0; a < 3; ++a) g[a][d] = inv2h * (p.u[a][nbc[d][1]] - m.u[a][nbc[d][0]]);
        divw += inv2h * (p.w[d][nbc[d][1]] - m.w[d][nbc[d][0]]);
      }
      const double wn = w.norm();
      const Vec3 e = w / wn;
      double st = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int d = 0; d < 3; ++d) st += e(a) * w(d) * g[a][d];
      P.stretching += vol * st;
      P.divergence += vol * e.dot(u) * divw;
      P.compression -= vol * wn * (g[0][0] + g[1][1] + g[2][2]);
      P.abs += vol * wn;
      P.divergence_abs += vol * h_ * std::abs(divw);
      ++P.cells;
    }
  return P;
}

Vec3 Grid::stretch(double dt) {
  const int n = static_cast<int>(blocks_.size());
  next_.resize(blocks_.size());
  const double inv_h = 1.0 / h_;
#pragma omp parallel for schedule(dynamic, 4)
  for (int bi = 0; bi < n; ++bi) {
    const Block& B = blocks_[static_cast<std::size_t>(bi)];
    auto& out = next_[static_cast<std::size_t>(bi)];
    out = B.w;
    for (int c = 0; c < kB3; ++c) {
      if (!B.vortical(c) || B.own[c] != 0) continue;
      double g[3][3];  // g[a][d] = ∂_d u_a: central, or one-sided where a neighbour is missing or not owned
      for (int d = 0; d < 3; ++d) {
        const double* um[3] = {nullptr, nullptr, nullptr};
        const double* up[3] = {nullptr, nullptr, nullptr};
        int cm = -1, cp = -1;
        for (int side = 0; side < 2; ++side) {
          int nc = 0;
          const Block* N = face_neighbour(B, c, d, side, nc);
          if (!N || N->own[nc] != 0) continue;
          for (int a = 0; a < 3; ++a) (side == 0 ? um : up)[a] = &N->u[a][nc];
          (side == 0 ? cm : cp) = nc;
        }
        for (int a = 0; a < 3; ++a) {
          if (cm >= 0 && cp >= 0) g[a][d] = 0.5 * inv_h * (*up[a] - *um[a]);
          else if (cp >= 0) g[a][d] = inv_h * (*up[a] - B.u[a][c]);
          else if (cm >= 0) g[a][d] = inv_h * (B.u[a][c] - *um[a]);
          else g[a][d] = 0.0;
        }
      }
      for (int a = 0; a < 3; ++a)
        out[a][c] += dt * (B.w[0][c] * g[a][0] + B.w[1][c] * g[a][1] + B.w[2][c] * g[a][2]);
    }
  }
  Vec3 added = Vec3::Zero();
  const double vol = h_ * h_ * h_;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {  // in block order: the same sum for any thread count
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < kB3; ++c) added(a) += vol * (next_[bi][a][c] - blocks_[bi].w[a][c]);
    blocks_[bi].w = next_[bi];
  }
  return added;
}

double Grid::sweep(int d, double dt, Limiter lim, bool tilting) {
  return tilting ? sweep_form<true>(d, dt, lim) : sweep_form<false>(d, dt, lim);
}

template <bool kTilting>
double Grid::sweep_form(int d, double dt, Limiter lim) {
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  const int n = static_cast<int>(blocks_.size());
  next_.resize(blocks_.size());
  block_outflow_.assign(blocks_.size(), {0.0, 0.0, 0.0, 0.0});
  const double lam = dt / h_;
  double cmax = 0.0;
  // Strides of axis d and of the two others inside a block.
  const int stride[3] = {1, kB, kB * kB};
  const int sd = stride[d], s1 = stride[e1], s2 = stride[e2];
  const int nb_minus = 13 - (d == 0 ? 1 : d == 1 ? 3 : 9), nb_plus = 13 + (d == 0 ? 1 : d == 1 ? 3 : 9);
#pragma omp parallel for schedule(dynamic, 4) reduction(max : cmax)
  for (int bi = 0; bi < n; ++bi) {
    const Block& B = blocks_[bi];
    const Block* L = B.nb[nb_minus] >= 0 ? &blocks_[B.nb[nb_minus]] : nullptr;
    const Block* R = B.nb[nb_plus] >= 0 ? &blocks_[B.nb[nb_plus]] : nullptr;
    auto& out = next_[bi];
    out[d] = B.w[d];  // the flux form leaves ω_d to the other sweeps; the advective form moves it too
    // pencil arrays, index p + 2 for p = −2..9
    double wd[12], wa[12], wb[12], ud[12], ua[12], ub[12];
    for (int j = 0; j < kB; ++j)
      for (int k = 0; k < kB; ++k) {
        const int base = j * s1 + k * s2;
        for (int p = -2; p < kB + 2; ++p) {
          const Block* S = &B;
          int q = p;
          if (p < 0) {
            S = L;
            q = p + kB;
          } else if (p >= kB) {
            S = R;
            q = p - kB;
          }
          const int c = base + q * sd;
          if (S) {
            wd[p + 2] = S->w[d][c];
            wa[p + 2] = S->w[e1][c];
            wb[p + 2] = S->w[e2][c];
            ud[p + 2] = S->u[d][c];
            ua[p + 2] = S->u[e1][c];
            ub[p + 2] = S->u[e2][c];
          } else {  // no block: no vorticity; velocity of the nearest cell of this block
            const int cc = base + (p < 0 ? 0 : kB - 1) * sd;
            wd[p + 2] = wa[p + 2] = wb[p + 2] = 0.0;
            ud[p + 2] = B.u[d][cc];
            ua[p + 2] = B.u[e1][cc];
            ub[p + 2] = B.u[e2][cc];
          }
        }
        // Faces f = 0..8 between pencil cells f−1 and f (cell index 0..7 ↔ p + 2 = 2..9).
        double Fa[9], Fb[9], Fd[9] = {};
        for (int f = 0; f <= kB; ++f) {
          const int i0 = f + 1, i1 = f + 2;  // cells p = f−1 and p = f
          const double a = 0.5 * (ud[i0] + ud[i1]);
          const double c = a * lam;
          cmax = std::max(cmax, std::abs(c));
          if constexpr (kTilting) {
            const double ta = 0.5 * (wd[i0] * ua[i0] + wd[i1] * ua[i1]);
            const double tb = 0.5 * (wd[i0] * ub[i0] + wd[i1] * ub[i1]);
            Fa[f] = waf_flux(wa[i0 - 1], wa[i0], wa[i1], wa[i1 + 1], a, c, lim) - ta;
            Fb[f] = waf_flux(wb[i0 - 1], wb[i0], wb[i1], wb[i1 + 1], a, c, lim) - tb;
          } else {
            Fa[f] = waf_flux(wa[i0 - 1], wa[i0], wa[i1], wa[i1 + 1], a, c, lim);
            Fb[f] = waf_flux(wb[i0 - 1], wb[i0], wb[i1], wb[i1 + 1], a, c, lim);
            Fd[f] = waf_flux(wd[i0 - 1], wd[i0], wd[i1], wd[i1 + 1], a, c, lim);
          }
        }
        for (int p = 0; p < kB; ++p) {
          const int c = base + p * sd;
          out[e1][c] = B.w[e1][c] - lam * (Fa[p + 1] - Fa[p]);
          out[e2][c] = B.w[e2][c] - lam * (Fb[p + 1] - Fb[p]);
          if constexpr (!kTilting) out[d][c] = B.w[d][c] - lam * (Fd[p + 1] - Fd[p]);
        }
        // Open faces: the grid loses lam·F·h³ through the + face and gains it through the − face.
        auto& o = block_outflow_[bi];
        for (int side = 0; side < 2; ++side) {
          if ((side == 0 ? L : R) != nullptr) continue;
          const int f = side == 0 ? 0 : kB;
          const double sgn = side == 0 ? -1.0 : 1.0, fa = sgn * Fa[f], fb = sgn * Fb[f];
          if constexpr (kTilting) {
            if (fa == 0.0 && fb == 0.0) continue;
            o[e1] += fa;
            o[e2] += fb;
            o[3] += std::hypot(fa, fb);
          } else {
            const double fd = sgn * Fd[f];
            if (fa == 0.0 && fb == 0.0 && fd == 0.0) continue;
            o[e1] += fa;
            o[e2] += fb;
            o[d] += fd;
            o[3] += std::sqrt(fa * fa + fb * fb + fd * fd);
          }
        }
      }
  }
  const double q = lam * h_ * h_ * h_;
  for (int bi = 0; bi < n; ++bi) {  // in block order: the same sums for any thread count
    blocks_[bi].w = next_[bi];
    for (int k = 0; k < 3; ++k) outflow_(k) += q * block_outflow_[bi][k];
    outflow_abs_ += q * block_outflow_[bi][3];
  }
  return cmax;
}

void Grid::save_state(StateWriter& out) const {
  const auto n = static_cast<Eigen::Index>(blocks_.size());
  Eigen::MatrixXi coords(3, n), flags(2, n);
  Eigen::MatrixXd w(3 * kB3, n), u(3 * kB3, n);
  Eigen::VectorXd wmax(n);
  Eigen::Matrix<std::int8_t, kB3, Eigen::Dynamic> own(kB3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Block& b = blocks_[static_cast<std::size_t>(k)];
    for (int d = 0; d < 3; ++d) {
      coords(d, k) = b.b[d];
      for (int c = 0; c < kB3; ++c) {
        w(d * kB3 + c, k) = b.w[d][c];
        u(d * kB3 + c, k) = b.u[d][c];
      }
    }
    flags(0, k) = b.quiet;
    flags(1, k) = b.all_owned;
    wmax(k) = b.wmax;
    for (int c = 0; c < kB3; ++c) own(c, k) = b.own[c];
  }
  out.put("h", h_);
  out.put("blocks", coords);
  out.put("vorticity", w);
  out.put("velocity", u);
  out.put("quiet_owned", flags);
  out.put("wmax", wmax);
  out.put("class", own);
  out.put("outflow", outflow_);
  out.put("outflow_abs", outflow_abs_);
}

void Grid::load_state(StateReader& in) {
  if (in.read<double>("h") != h_) in.fail("the grid spacing differs from the case's");
  const auto coords = in.read<Eigen::MatrixXi>("blocks");
  const auto w = in.read<Eigen::MatrixXd>("vorticity");
  const auto u = in.read<Eigen::MatrixXd>("velocity");
  const auto flags = in.read<Eigen::MatrixXi>("quiet_owned");
  const auto wmax = in.read<Eigen::VectorXd>("wmax");
  const auto own = in.read<Eigen::Matrix<std::int8_t, kB3, Eigen::Dynamic>>("class");
  outflow_ = in.read<Vec3>("outflow");
  outflow_abs_ = in.read<double>("outflow_abs");
  const Eigen::Index n = coords.cols();
  if (coords.rows() != 3 || w.rows() != 3 * kB3 || u.rows() != 3 * kB3 || flags.rows() != 2 || w.cols() != n ||
      u.cols() != n || flags.cols() != n || wmax.size() != n || own.cols() != n)
    in.fail("the grid's block arrays differ in shape");
  blocks_.assign(static_cast<std::size_t>(n), Block{});
  index_.clear();
  for (Eigen::Index k = 0; k < n; ++k) {
    Block& b = blocks_[static_cast<std::size_t>(k)];
    for (int d = 0; d < 3; ++d) {
      b.b[d] = coords(d, k);
      for (int c = 0; c < kB3; ++c) {
        b.w[d][c] = w(d * kB3 + c, k);
        b.u[d][c] = u(d * kB3 + c, k);
      }
    }
    b.quiet = flags(0, k);
    b.all_owned = flags(1, k) != 0;
    b.wmax = wmax(k);
    for (int c = 0; c < kB3; ++c) b.own[c] = own(c, k);
    index_[key(b)] = static_cast<int>(k);
  }
  link();
}

}  // namespace rotorlab::vtm
