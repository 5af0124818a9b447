#include "dynamic_trim.hpp"

#include <rotorlab/error.hpp>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

using namespace rotorlab;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string matrix_text(const Eigen::MatrixXd& m) {
  std::ostringstream os;
  os.precision(5);
  os << "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    os << (i ? ", [" : "[");
    for (Eigen::Index j = 0; j < m.cols(); ++j) os << (j ? ", " : "") << m(i, j);
    os << "]";
  }
  return os.str() + "]";
}

}  // namespace

ParamSchema DynamicTrim::schema() {
  ParamSchema s("Whole-vehicle dynamic trim dθ/dt = K (C* − C) on named controls and named targets "
                "(reference study eqs. 2.24–2.29); K given, from a given sensitivity, or estimated by "
                "finite differences at start. Convergence on whole-revolution averages.");
  s.optional<std::vector<std::string>>(
      "targets", {"vehicle.CFx", "vehicle.CFz", "vehicle.CMx", "vehicle.CMy", "vehicle.CMz"},
      "Trimmed quantities <component>.<CFx|CFy|CFz|CMx|CMy|CMz|CT|CP> (component: vehicle, a rotor or a body)");
  s.required<std::vector<double>>("target", "Target values C*, one per target (main-rotor basis)", "-");
  s.optional<std::vector<std::string>>("controls", {}, "Controls moved by the law (default: every vehicle control)");
  s.optional_nodefault<std::vector<std::vector<double>>>(
      "gain", "K: one row per control, one column per target (dθ/dt = K ΔC / T_rev)", "rad/rev");
  s.optional_nodefault<std::vector<std::vector<double>>>(
      "sensitivity", "J = ∂C/∂θ: one row per target, one column per control; K = J⁺/τ", "1/rad");
  s.optional<double>("time_constant_revs", 1.0, "Time constant τ of the closed loop (K = J⁺/τ)", "rev").positive();
  s.optional<double>("tolerance", 1e-6, "Converged when max |C* − C_av| ≤ tolerance", "-").positive();
  s.optional<int>("average_revs", 1, "Whole revolutions of the convergence average").min(1);
  s.optional<double>("perturbation_deg", 0.5, "Finite-difference control perturbation δ", "deg").positive();
  s.optional<double>("settle_revs", 1.0, "Finite differences: revolutions before averaging", "rev").min(0.0);
  s.optional<double>("warmup_revs", 0.0,
                     "Finite differences: extra revolutions before the baseline (a wake's start-up)", "rev")
      .min(0.0);
  s.optional<int>("measure_revs", 1, "Finite differences: revolutions averaged per control").min(1);
  s.optional<bool>("newton_start", true, "After the estimate jump to θ + J⁺(C* − C0) (clipped)");
  s.optional<double>("max_jump_deg", 5.0, "Largest Newton jump of any control", "deg").positive();
  s.optional<double>("max_rate_deg_per_rev", 5.0, "Largest control rate", "deg/rev").positive();
  return s;
}

DynamicTrim::DynamicTrim(const Params& p, const Services& s)
    : services_(s),
      loc_(p),
      target_names_(p.get<std::vector<std::string>>("targets")),
      control_names_(p.get<std::vector<std::string>>("controls")),
      tau_revs_(p.get<double>("time_constant_revs")),
      tol_(p.get<double>("tolerance")),
      delta_(p.get<double>("perturbation_deg")),
      settle_revs_(p.get<double>("settle_revs")),
      warmup_revs_(p.get<double>("warmup_revs")),
      max_rate_rev_(deg2rad(p.get<double>("max_rate_deg_per_rev"))),
      max_jump_(p.get<double>("max_jump_deg")),
      measure_revs_(p.get<int>("measure_revs")),
      average_revs_(p.get<int>("average_revs")),
      newton_(p.get<bool>("newton_start")) {
  const auto t = p.get<std::vector<double>>("target");
  if (t.size() != target_names_.size())
    p.fail("target", "expected " + std::to_string(target_names_.size()) + " values, one per target (" +
                         join(target_names_) + ")");
  target_ = Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
  if (p.has("gain") && p.has("sensitivity"))
    p.fail("sensitivity", "give gain or sensitivity, not both");
  if (p.has("gain")) gain_yaml_ = p.get<std::vector<std::vector<double>>>("gain");
  if (p.has("sensitivity")) sens_yaml_ = p.get<std::vector<std::vector<double>>>("sensitivity");
}

void DynamicTrim::initialize(const Scene& scene, const ControlSet& controls) {
  q_.resize(target_names_.size());
  for (std::size_t i = 0; i < target_names_.size(); ++i) {
    const std::string err = resolve_quantity(target_names_[i], scene, q_[i]);
    if (!err.empty()) loc_.fail("targets", err);
  }
  if (control_names_.empty()) control_names_ = controls.names;
  for (const auto& n : control_names_) {
    const int c = controls.index(n);
    if (c < 0) loc_.fail("controls", "no control named '" + n + "'", "vehicle controls: " + join(controls.names));
    ctrl_.push_back(c);
  }
  const auto nt = static_cast<Eigen::Index>(q_.size()), nc = static_cast<Eigen::Index>(ctrl_.size());
  auto table = [&](const std::vector<std::vector<double>>& rows, Eigen::Index r, Eigen::Index c,
                   const std::string& key, const std::string& what) {
    Eigen::MatrixXd m(r, c);
    if (static_cast<Eigen::Index>(rows.size()) != r)
      loc_.fail(key, "expected " + std::to_string(r) + " rows (" + what + ")");
    for (Eigen::Index i = 0; i < r; ++i) {
      if (static_cast<Eigen::Index>(rows[static_cast<std::size_t>(i)].size()) != c)
        loc_.fail(key, "row " + std::to_string(i + 1) + " needs " + std::to_string(c) + " numbers");
      for (Eigen::Index j = 0; j < c; ++j) m(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
    return m;
  };
  if (!gain_yaml_.empty()) gain_ = table(gain_yaml_, nc, nt, "gain", "one per control: " + join(control_names_));
  if (!sens_yaml_.empty()) sens_ = table(sens_yaml_, nt, nc, "sensitivity", "one per target: " + join(target_names_));
  phase_ = (gain_yaml_.empty() && sens_yaml_.empty()) ? 0 : -1;
  acc_ = Eigen::VectorXd::Zero(nt);
  theta_start_ = controls.values;
}

Eigen::VectorXd DynamicTrim::measure(const Scene& scene) const {
  Eigen::VectorXd c(static_cast<Eigen::Index>(q_.size()));
  for (std::size_t i = 0; i < q_.size(); ++i) c(static_cast<Eigen::Index>(i)) = q_[i].value(scene);
  return c;
}

void DynamicTrim::finish_estimate(ControlSet& controls) {
  const Eigen::MatrixXd pinv = sens_.completeOrthogonalDecomposition().pseudoInverse();
  if (!pinv.allFinite()) throw Error("dynamic trim: the sensitivity matrix has no pseudo-inverse");
  gain_ = pinv / (tau_revs_ * t_rev_);
  std::ostringstream os;
  os << "dynamic trim: J = dC/dtheta [1/rad] (rows " << join(target_names_) << "; columns "
     << join(control_names_) << ") = " << matrix_text(sens_) << "; K = " << matrix_text(gain_ * t_rev_)
     << " rad/rev";
  services_.log(LogLevel::Info, os.str());
  if (newton_ && base_.size() == target_.size()) {
    Eigen::VectorXd jump = pinv * (target_ - base_);
    const double m = jump.cwiseAbs().maxCoeff();
    if (m > max_jump_) jump *= max_jump_ / m;
    for (std::size_t k = 0; k < ctrl_.size(); ++k) controls.values(ctrl_[k]) += jump(static_cast<Eigen::Index>(k));
  }
}

void DynamicTrim::update(const Step& step, const Scene& scene, ControlSet& controls) {
  if (steps_per_rev_ == 0) {
    const double omega = scene.reference_omega > 0 ? scene.reference_omega : 2.0 * kPi / (72.0 * step.dt);
    t_rev_ = 2.0 * kPi / omega;
    steps_per_rev_ = std::max(1L, std::lround(t_rev_ / step.dt));
    if (phase_ < 0) {  // K known: YAML gain is per revolution, or K = J⁺/τ
      if (gain_.size() != 0) gain_ /= t_rev_;
      else gain_ = sens_.completeOrthogonalDecomposition().pseudoInverse() / (tau_revs_ * t_rev_);
    }
  }
  const Eigen::VectorXd c = measure(scene);
  last_ = c;
  const auto nc = static_cast<Eigen::Index>(ctrl_.size());
  if (phase_ >= 0) {  // finite-difference estimate of J
    const double hold = settle_revs_ + (phase_ == 0 ? warmup_revs_ : 0.0);
    const long settle = std::lround(hold * static_cast<double>(steps_per_rev_));
    const long meas = measure_revs_ * steps_per_rev_;
    ++phase_step_;
    if (phase_step_ > settle) {
      acc_ += c;
      ++n_acc_;
    }
    if (phase_step_ >= settle + meas) {
      const Eigen::VectorXd mean = acc_ / static_cast<double>(n_acc_);
      if (phase_ == 0) {
        base_ = mean;
        sens_.setZero(static_cast<Eigen::Index>(q_.size()), nc);
      } else {
        const int k = phase_ - 1;
        sens_.col(k) = (mean - base_) / delta_;
        controls.values(ctrl_[static_cast<std::size_t>(k)]) -= delta_;
      }
      acc_.setZero();
      n_acc_ = 0;
      phase_step_ = 0;
      if (phase_ < nc) {
        controls.values(ctrl_[static_cast<std::size_t>(phase_)]) += delta_;
        ++phase_;
      } else {
        phase_ = -1;
        finish_estimate(controls);
      }
    }
    return;
  }
  // dθ/dt = K (C* − C), rate-limited
  Eigen::VectorXd rate = gain_ * (target_ - c);
  const double lim = max_rate_rev_ / t_rev_, m = rate.cwiseAbs().maxCoeff();
  if (m > lim) rate *= lim / m;
  for (Eigen::Index k = 0; k < nc; ++k) controls.values(ctrl_[static_cast<std::size_t>(k)]) += step.dt * rate(k);
  window_.push_back(c);
  while (static_cast<long>(window_.size()) > average_revs_ * steps_per_rev_) window_.pop_front();
}

TrimStatus DynamicTrim::status() const {
  TrimStatus s;
  s.has_targets = true;
  s.target_names = target_names_;
  s.targets = target_;
  s.averages = Eigen::VectorXd::Zero(target_.size());
  for (const auto& w : window_) s.averages += w;
  if (!window_.empty()) s.averages /= static_cast<double>(window_.size());
  if (window_.empty()) s.averages = last_.size() ? last_ : Eigen::VectorXd::Zero(target_.size());
  s.residual = (target_ - s.averages).cwiseAbs().maxCoeff();
  s.tolerance = tol_;
  s.converged = phase_ < 0 && static_cast<long>(window_.size()) == average_revs_ * steps_per_rev_ &&
                s.residual <= tol_;
  return s;
}

// State: J and K (estimated or given), the estimate's phase and accumulators, the last targets
// and the convergence window; targets and control indices come from initialize.
template <class A, class S>
void DynamicTrim::state_io(A& a, S& s) {
  io(a, "sensitivity", s.sens_);
  io(a, "gain", s.gain_);
  io(a, "steps_per_rev", s.steps_per_rev_);
  io(a, "t_rev", s.t_rev_);
  io(a, "phase", s.phase_);
  io(a, "phase_step", s.phase_step_);
  io(a, "acc", s.acc_);
  io(a, "base", s.base_);
  io(a, "theta_start", s.theta_start_);
  io(a, "last", s.last_);
  io(a, "n_acc", s.n_acc_);
  io_sequence(a, "window", s.window_);
}

void DynamicTrim::save_state(StateWriter& out) const { state_io(out, *this); }
void DynamicTrim::load_state(StateReader& in) { state_io(in, *this); }
