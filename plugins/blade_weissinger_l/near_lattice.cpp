// near_lattice.cpp — Weissinger-L lattice bookkeeping, influence matrix and non-linear solve.
#include "near_lattice.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rotorlab::wl {

void SegmentSet::clear() {
  a.clear(); b.clear(); g.clear();
  origin.clear(); direction.clear(); g_inf.clear();
}

void SegmentSet::add(const Vec3& a0, const Vec3& b0, double g0) {
  a.push_back(a0); b.push_back(b0); g.push_back(g0);
}

void SegmentSet::add_semi_infinite(const Vec3& o, const Vec3& d, double g0) {
  origin.push_back(o); direction.push_back(d.normalized()); g_inf.push_back(g0);
}

void SegmentSet::append_to(VortexElements& out) const {
  const Eigen::Index n0 = out.start.cols(), n = static_cast<Eigen::Index>(a.size());
  out.start.conservativeResize(3, n0 + n);
  out.end.conservativeResize(3, n0 + n);
  out.gamma.conservativeResize(n0 + n);
  out.core.conservativeResize(n0 + n);
  for (Eigen::Index s = 0; s < n; ++s) {
    out.start.col(n0 + s) = a[s];
    out.end.col(n0 + s) = b[s];
    out.gamma(n0 + s) = g[s];
    out.core(n0 + s) = core;
  }
}

Vec3 semi_infinite_velocity(const Vec3& x, const Vec3& o, const Vec3& d, double gamma, double rc) {
  const Vec3 r = x - o;
  const double rn = r.norm();
  if (!(rn > 0.0)) return Vec3::Zero();
  const double along = d.dot(r);
  const double h2 = std::max(rn * rn - along * along, 0.0);
  const double rc2 = rc * rc;
  const double den = std::sqrt(rc2 * rc2 + h2 * h2);
  if (!(den > 1e-24 * rn * rn)) return Vec3::Zero();
  return (kInvFourPi * gamma * (1.0 + along / rn) / den) * d.cross(r);
}

Vec3 SegmentSet::induce(const Vec3& x) const {
  const CoreModel model = core > 0.0 ? CoreModel::kVatistas : CoreModel::kSingular;
  Vec3 u = Vec3::Zero();
  for (std::size_t s = 0; s < a.size(); ++s) u += segment_velocity(x, a[s], b[s], g[s], core, model);
  for (std::size_t s = 0; s < origin.size(); ++s)
    u += semi_infinite_velocity(x, origin[s], direction[s], g_inf[s], core);
  return u;
}

void SegmentSet::induce_semi_infinite(PointsIn x, PointsOut out) const {
  if (origin.empty()) return;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (std::size_t s = 0; s < origin.size(); ++s)
      out.col(i) += semi_infinite_velocity(Vec3(x.col(i)), origin[s], direction[s], g_inf[s], core);
}

void SegmentSet::induce(PointsIn x, PointsOut out) const {
  const Eigen::Index m = x.cols();
#pragma omp parallel for schedule(static) if (m * static_cast<Eigen::Index>(a.size() + 1) > 20000)
  for (Eigen::Index i = 0; i < m; ++i) out.col(i) += induce(Vec3(x.col(i)));
}

void NearLattice::add_induced_velocity(PointsIn points, PointsOut out) const {
  const double work = static_cast<double>(points.cols()) * static_cast<double>(all_.a.size());
  if (points.cols() < 256 || work < kFastWork) return all_.induce(points, out);
  {
    const std::lock_guard<std::mutex> lock(fast_mutex_);
    if (!fast_) {
      BiotSavartSources src;
      all_.append_to(src.segments);
      src.segment_model = all_.core > 0.0 ? CoreModel::kVatistas : CoreModel::kSingular;
      FastSummationOptions o;
      o.tolerance = kFastTolerance;
      fast_ = std::make_unique<FastBiotSavart>(src, o);
    }
  }
  fast_->evaluate(points, out);
  all_.induce_semi_infinite(points, out);
}

std::vector<double> spanwise_nodes(int panels, const std::string& spacing) {
  std::vector<double> e(panels + 1);
  for (int k = 0; k <= panels; ++k) {
    const double t = static_cast<double>(k) / panels;
    if (spacing == "uniform") e[k] = t;
    else if (spacing == "cosine") e[k] = 0.5 * (1.0 - std::cos(kPi * t));
    else if (spacing == "tip_cosine") e[k] = std::sin(0.5 * kPi * t);
    else throw Error("weissinger_l: unknown spacing '" + spacing + "'");
  }
  e.front() = 0.0;
  e.back() = 1.0;
  return e;
}

void NearLattice::build(const std::vector<const Points*>& lines,
                        const std::vector<const Eigen::VectorXd*>& g, bool lead, Closure end,
                        SegmentSet& out) const {
  const int S = pose_.strips, N = pose_.panels;
  const int m = static_cast<int>(g.size());  // rows
  auto strength = [&](int k, int s, int j) -> double {  // row k, panel j of strip s (0 outside)
    if (k < 0 || k >= m || j < 0 || j >= N) return 0.0;
    return (*g[k])(s * N + j);
  };
  for (int s = 0; s < S; ++s) {
    // spanwise sides on each line l: strength(l) − strength(l−1)
    for (int l = 0; l <= m; ++l) {
      if (l == 0 && !lead) continue;
      if (l == m && end != Closure::Closed) continue;
      const Points& L = *lines[l];
      for (int j = 0; j < N; ++j) {
        const double gs = strength(l, s, j) - strength(l - 1, s, j);
        if (gs != 0.0) out.add(L.col(pose_.node(s, j)), L.col(pose_.node(s, j + 1)), gs);
      }
    }
    // legs (trailed) between lines k and k+1 at node n: g_(n−1) − g_n
    for (int k = 0; k < m; ++k) {
      const Points& A = *lines[k];
      const Points& B = *lines[k + 1];
      for (int n = 0; n <= N; ++n) {
        const double gt = strength(k, s, n - 1) - strength(k, s, n);
        if (gt != 0.0) out.add(A.col(pose_.node(s, n)), B.col(pose_.node(s, n)), gt);
      }
    }
    if (end == Closure::SemiInfinite && m > 0) {
      const Points& L = *lines[m];
      for (int n = 0; n <= N; ++n) {
        const double gt = strength(m - 1, s, n - 1) - strength(m - 1, s, n);
        if (gt != 0.0) out.add_semi_infinite(L.col(pose_.node(s, n)), opt_.far_direction, gt);
      }
    }
  }
}

void NearLattice::release_oldest() {
  const std::size_t L = lines_.size();
  SegmentSet ring;
  build({&lines_[L - 2], &lines_[L - 1]}, {&hist_[L - 2]}, true, Closure::Closed, ring);
  ring.core = opt_.core;
  ring.append_to(released_);
  lines_.pop_back();
  vel_.pop_back();
  hist_.pop_back();
}

void NearLattice::set_pose(const SurfacePose& pose, double dt, bool new_step,
                           const Points& first_line) {
  if (new_step && solved_) {
    if (opt_.convect)
      for (std::size_t k = 0; k < lines_.size(); ++k) lines_[k] += vel_[k] * dt;
    Points line = pose_.trailing;
    if (opt_.convect) line += node_onset_ * dt;
    lines_.push_front(line);
    vel_.push_front(node_onset_);
    hist_.push_front(sigma_.cwiseProduct(st_.gamma));
    while (static_cast<int>(lines_.size()) > std::max(opt_.rows, 1)) release_oldest();
  }
  pose_ = pose;
  if (lines_.empty()) {
    lines_.push_back(first_line);
    vel_.push_back(Points::Zero(3, pose.nodes()));
  }
  const int P = pose.count();
  sigma_.resize(P);
  for (int s = 0; s < pose.strips; ++s)
    for (int j = 0; j < pose.panels; ++j) {
      const int p = s * pose.panels + j;
      const Vec3 span = pose.bound.col(pose.node(s, j + 1)) - pose.bound.col(pose.node(s, j));
      const Vec3 shat = Vec3(pose.normal.col(p)).cross(Vec3(pose.chord_dir.col(p)));
      sigma_(p) = shat.dot(span) >= 0.0 ? 1.0 : -1.0;
    }
}

const SectionState& NearLattice::solve(PointsIn onset, const SectionFunction& section,
                                       double density, double speed_of_sound) {
  const int P = pose_.count(), S = pose_.strips, N = pose_.panels;
  const std::size_t L = lines_.size();
  // Known velocity: onset − motion + kept rows 1.. (strengths known).
  Points V0 = onset - pose_.motion;
  if (L > 1) {
    SegmentSet known;
    known.core = opt_.core;
    std::vector<const Points*> ln;
    std::vector<const Eigen::VectorXd*> g;
    for (std::size_t k = 0; k < L; ++k) ln.push_back(&lines_[k]);
    for (std::size_t k = 0; k + 1 < L; ++k) g.push_back(&hist_[k]);
    build(ln, g, true, opt_.closure, known);
    known.induce(pose_.colloc, V0);
  }
  // Influence of unit Γ_j: bound ring + row 0 (implicit Kutta condition).
  Eigen::MatrixXd ax(P, P), ay(P, P), az(P, P);
  const Closure ring_end = L > 1 ? Closure::Closed : opt_.closure;
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(P);
  for (int j = 0; j < P; ++j) {
    SegmentSet ring;
    ring.core = opt_.core;
    unit.setZero();
    unit(j) = sigma_(j);
    build({&pose_.bound, &pose_.trailing, &lines_[0]}, {&unit, &unit}, true, ring_end, ring);
    for (int i = 0; i < P; ++i) {
      const Vec3 v = ring.induce(Vec3(pose_.colloc.col(i)));
      ax(i, j) = v.x();
      ay(i, j) = v.y();
      az(i, j) = v.z();
    }
  }
  if (opt_.quarter_chord)  // the own bound vortex by its 2-D value at 3/4 c (see LatticeOptions)
    for (int i = 0; i < P; ++i) {
      const double k = -1.0 / (kPi * pose_.chord(i));
      ax(i, i) += k * pose_.normal(0, i);
      ay(i, i) += k * pose_.normal(1, i);
      az(i, i) += k * pose_.normal(2, i);
    }
  Eigen::MatrixXd M(P, P);
  for (int i = 0; i < P; ++i)
    M.row(i) = pose_.normal(0, i) * ax.row(i) + pose_.normal(1, i) * ay.row(i) +
               pose_.normal(2, i) * az.row(i);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  const Eigen::MatrixXd Minv = lu.inverse();  // ∂Γ/∂Δ
  Eigen::VectorXd rhs0(P);
  for (int i = 0; i < P; ++i) rhs0(i) = -pose_.normal.col(i).dot(V0.col(i));
  if (delta_.size() != P) delta_.setZero(P);

  SectionState& st = st_;
  st.gamma.resize(P); st.alpha.resize(P); st.mach.resize(P); st.speed.resize(P);
  st.cl.resize(P); st.cd.resize(P); st.cm.resize(P);
  st.force.resize(3, P); st.air.resize(3, P);
  Eigen::VectorXd q(P), vt(P), R(P), pic(P);
  for (int i = 0; i < P; ++i) pic(i) = kPi * pose_.chord(i);
  Points V(3, P);
  // Evaluates the state for a decambering vector; returns the scaled residual max|Γ − ½UcC_l|.
  auto evaluate = [&](const Eigen::VectorXd& delta) {
    st.gamma = lu.solve(delta + rhs0);
    V.row(0) = V0.row(0) + (ax * st.gamma).transpose();
    V.row(1) = V0.row(1) + (ay * st.gamma).transpose();
    V.row(2) = V0.row(2) + (az * st.gamma).transpose();
    double res = 0.0, scale = 1e-30;
    for (int i = 0; i < P; ++i) {
      const double c = pose_.chord(i);
      q(i) = V.col(i).dot(pose_.normal.col(i)) + st.gamma(i) / pic(i);
      vt(i) = V.col(i).dot(pose_.chord_dir.col(i));
      const double U = std::hypot(q(i), vt(i));
      st.speed(i) = U;
      st.alpha(i) = std::atan2(q(i), vt(i));
      st.mach(i) = U / speed_of_sound;
      const AirfoilCoefficients k = section(i, st.alpha(i), st.mach(i));
      st.cl(i) = k.cl; st.cd(i) = k.cd; st.cm(i) = k.cm;
      const double target = 0.5 * U * c * k.cl;
      res = std::max(res, std::abs(st.gamma(i) - target));
      scale = std::max({scale, std::abs(st.gamma(i)), std::abs(target), 0.01 * U * c});
      R(i) = st.gamma(i) / pic(i) - U * k.cl / (2.0 * kPi);
    }
    return res / scale;
  };
  // Newton on R(Δ) = Γ/(πc) − U C_l/(2π) = 0 with the Jacobian
  //   J = D⁻¹M⁻¹ − S (I + D⁻¹M⁻¹),  D = diag(πc),  S = diag((C_l q + C_l'(α) V_t)/(2π U))
  // (dΓ/dΔ = M⁻¹, q = Δ + Γ/(πc), dα/dq = V_t/U², dU/dq = q/U; V_t held fixed), with step
  // halving on the residual. In 2-D one step is exact in the linear range.
  const double h = deg2rad(0.5);
  st.converged = false;
  st.residual = evaluate(delta_);
  st.iterations = 0;
  Eigen::MatrixXd J(P, P);
  while (st.iterations < opt_.max_iterations) {
    if (!std::isfinite(st.residual)) throw Error("weissinger_l: non-finite circulation in solve");
    if (st.residual < opt_.tolerance) { st.converged = true; break; }
    ++st.iterations;
    J = pic.cwiseInverse().asDiagonal() * Minv;
    for (int i = 0; i < P; ++i) {
      const double slope = (section(i, st.alpha(i) + h, st.mach(i)).cl -
                            section(i, st.alpha(i) - h, st.mach(i)).cl) / (2.0 * h);
      // d(U C_l)/dq = C_l q/U + U C_l' V_t/U² (V_t held fixed)
      const double s = (st.cl(i) * q(i) + slope * vt(i)) / (2.0 * kPi * std::max(st.speed(i), 1e-300));
      J.row(i) *= (1.0 - s);
      J(i, i) -= s;
    }
    const Eigen::VectorXd step = J.partialPivLu().solve(-R);
    const Eigen::VectorXd base = delta_;
    const double n0 = R.squaredNorm();
    double lambda = opt_.relaxation, r = 0.0;
    for (int k = 0; k < 10; ++k, lambda *= 0.5) {
      r = evaluate(base + lambda * step);
      if (std::isfinite(r) && R.squaredNorm() < n0) break;
    }
    delta_ = base + lambda * step;
    st.residual = r;
  }
  if (!st.converged && std::isfinite(st.residual) && st.residual < opt_.tolerance) st.converged = true;
  // Everything this surface owns, for add_induced_velocity (and the quarter-chord velocity).
  all_.clear();
  all_.core = opt_.core;
  fast_.reset();
  const Eigen::VectorXd g0 = sigma_.cwiseProduct(st.gamma);
  {
    std::vector<const Points*> ln{&pose_.bound, &pose_.trailing};
    std::vector<const Eigen::VectorXd*> g{&g0, &g0};
    for (std::size_t k = 0; k < L; ++k) ln.push_back(&lines_[k]);
    for (std::size_t k = 0; k + 1 < L; ++k) g.push_back(&hist_[k]);
    build(ln, g, true, opt_.closure, all_);
  }
  // Loads: magnitude from the table at the 3/4-chord effective state; direction from the local
  // velocity at the bound vortex (Kutta–Joukowski; the own bound segment induces nothing there).
  Points qc(3, P);
  for (int s = 0; s < S; ++s)
    for (int j = 0; j < N; ++j)
      qc.col(s * N + j) = 0.5 * (pose_.bound.col(pose_.node(s, j)) + pose_.bound.col(pose_.node(s, j + 1)));
  // Onset (without the kept rows, which all_ holds) plus the whole lattice at the bound vortex.
  Points Vq = onset - pose_.motion;
  all_.induce(qc, Vq);
  for (int i = 0; i < P; ++i) {
    const Vec3 ch = pose_.chord_dir.col(i), nn = pose_.normal.col(i);
    const double U = std::max(st.speed(i), 1e-12);
    const double qt = Vq.col(i).dot(ch), qn = Vq.col(i).dot(nn), Uq = std::max(std::hypot(qt, qn), 1e-300);
    const Vec3 ev = (qt * ch + qn * nn) / Uq, el = (qt * nn - qn * ch) / Uq;
    const double qd = 0.5 * density * U * U * pose_.chord(i) * pose_.width(i);
    st.force.col(i) = qd * (st.cl(i) * el + st.cd(i) * ev);
    st.air.col(i) = V.col(i) + pose_.motion.col(i) + (st.gamma(i) / (kPi * pose_.chord(i))) * nn;
  }
  // Onset at the trailing-edge nodes (mean of the adjacent panels): convects the next row.
  node_onset_.resize(3, pose_.nodes());
  for (int s = 0; s < S; ++s)
    for (int n = 0; n <= N; ++n) {
      const int a = s * N + std::max(n - 1, 0), b = s * N + std::min(n, N - 1);
      node_onset_.col(pose_.node(s, n)) = 0.5 * (onset.col(a) + onset.col(b));
    }
  if (!solved_ && L == 1) vel_[0] = node_onset_;
  solved_ = true;
  return st;
}

void NearLattice::release(VortexElements& out) {
  const Eigen::Index n0 = out.start.cols(), n = released_.start.cols();
  if (n == 0) return;
  out.start.conservativeResize(3, n0 + n);
  out.end.conservativeResize(3, n0 + n);
  out.gamma.conservativeResize(n0 + n);
  out.core.conservativeResize(n0 + n);
  out.start.rightCols(n) = released_.start;
  out.end.rightCols(n) = released_.end;
  out.gamma.tail(n) = released_.gamma;
  out.core.tail(n) = released_.core;
  released_.clear();
}

template <class A, class S>
void NearLattice::state_io(A& a, S& s) {
  auto& p = s.pose_;
  io(a, "pose.strips", p.strips);
  io(a, "pose.panels", p.panels);
  io(a, "pose.bound", p.bound);
  io(a, "pose.trailing", p.trailing);
  io(a, "pose.colloc", p.colloc);
  io(a, "pose.chord_dir", p.chord_dir);
  io(a, "pose.normal", p.normal);
  io(a, "pose.motion", p.motion);
  io(a, "pose.chord", p.chord);
  io(a, "pose.width", p.width);
  io(a, "sigma", s.sigma_);
  io_sequence(a, "lines", s.lines_);
  io_sequence(a, "velocities", s.vel_);
  io_sequence(a, "strengths", s.hist_);
  io(a, "node_onset", s.node_onset_);
  io(a, "decambering", s.delta_);
  auto& t = s.st_;
  io(a, "section.gamma", t.gamma);
  io(a, "section.alpha", t.alpha);
  io(a, "section.mach", t.mach);
  io(a, "section.speed", t.speed);
  io(a, "section.cl", t.cl);
  io(a, "section.cd", t.cd);
  io(a, "section.cm", t.cm);
  io(a, "section.force", t.force);
  io(a, "section.air", t.air);
  io(a, "section.iterations", t.iterations);
  io(a, "section.residual", t.residual);
  io(a, "section.converged", t.converged);
  auto& g = s.all_;
  io_sequence(a, "segments.a", g.a);
  io_sequence(a, "segments.b", g.b);
  io_sequence(a, "segments.g", g.g);
  io_sequence(a, "segments.origin", g.origin);
  io_sequence(a, "segments.direction", g.direction);
  io_sequence(a, "segments.g_inf", g.g_inf);
  io(a, "segments.core", g.core);
  io(a, "released.start", s.released_.start);
  io(a, "released.end", s.released_.end);
  io(a, "released.gamma", s.released_.gamma);
  io(a, "released.core", s.released_.core);
  io(a, "solved", s.solved_);
}

void NearLattice::save_state(StateWriter& out) const {
  state_io(out, *this);
}

void NearLattice::load_state(StateReader& in) {
  state_io(in, *this);
  const std::lock_guard<std::mutex> lock(fast_mutex_);
  fast_.reset();
}

}  // namespace rotorlab::wl
