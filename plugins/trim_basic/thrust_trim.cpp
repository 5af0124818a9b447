#include "thrust_trim.hpp"

#include <cmath>
#include <numeric>

using namespace rotorlab;

ParamSchema ThrustTrim::schema() {
  ParamSchema s("Collective trim to a thrust coefficient target; a coaxial pair's differential "
                "collective drives the yawing moment to zero.");
  s.required<double>("target_ct", "Target C_T of the trimmed rotors together (reference basis)", "-");
  s.optional<std::vector<std::string>>("rotors", {}, "Rotors to trim (default: every rotor)");
  s.optional<bool>("torque_balance", true, "Trim C_Mz to zero with the differential collective "
                   "(needs two rotors of opposite sense)");
  s.optional<double>("time_constant_revs", 1.0, "Time constant τ of the trim dynamics", "rev").positive();
  s.optional<double>("tolerance", 1e-6, "Convergence tolerance on |ΔC_T| and |C_Mz|", "-").positive();
  s.optional<double>("lift_slope", 5.73, "Section lift slope a used in the sensitivity estimate", "1/rad")
      .positive();
  return s;
}

ThrustTrim::ThrustTrim(const Params& p, const Services&)
    : target_(p.get<double>("target_ct")),
      tau_revs_(p.get<double>("time_constant_revs")),
      tol_(p.get<double>("tolerance")),
      lift_slope_(p.get<double>("lift_slope")),
      names_(p.get<std::vector<std::string>>("rotors")),
      torque_(p.get<bool>("torque_balance")) {
  loc_ = p;
}

void ThrustTrim::initialize(const Scene& scene, const ControlSet& controls) {
  std::vector<std::string> all;
  for (const auto& r : scene.rotors) all.push_back(r.setup->name);
  if (names_.empty()) names_ = all;
  for (const auto& n : names_) {
    int i = -1;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k] == n) i = static_cast<int>(k);
    if (i < 0) loc_.fail("rotors", "no rotor named '" + n + "'", "rotors: " + [&] {
                           std::string s;
                           for (const auto& a : all) s += (s.empty() ? "" : ", ") + a;
                           return s;
                         }());
    const int c = controls.index(n + ".theta0");
    if (c < 0)
      loc_.fail("rotors", "control '" + n + ".theta0' does not exist",
                "the thrust law needs the default per-rotor controls (no vehicle.controls block); use "
                "trim type 'dynamic' with custom controls");
    rotor_idx_.push_back(i);
    ctrl_idx_.push_back(c);
    const RotorSetup& su = *scene.rotors[static_cast<std::size_t>(i)].setup;
    sense_.push_back(su.e3.z() * su.sense > 0 ? 1 : -1);
  }
  if (torque_ && !(rotor_idx_.size() == 2 && sense_[0] != sense_[1]))
    loc_.fail("torque_balance", "torque balance needs exactly two trimmed rotors of opposite sense",
              "set torque_balance: false, or list the coaxial pair in rotors");
  // sensitivities (blade-element momentum theory), per unit radian, on the reference basis
  const double ref_area = scene.basis.area(), ref_vt = scene.basis.tip_speed;
  const double lambda = std::sqrt(std::abs(target_) / 2.0) + 1e-3;
  jt_ = jq_ = 0;
  for (std::size_t k = 0; k < rotor_idx_.size(); ++k) {
    const RotorSetup& su = *scene.rotors[static_cast<std::size_t>(rotor_idx_[k])].setup;
    const double sa = su.solidity() * lift_slope_;
    const double scale = (kPi * su.radius * su.radius / ref_area) * std::pow(su.tip_speed() / ref_vt, 2);
    const double dct = scale * (sa / 6.0) / (1.0 + sa / (16.0 * lambda));
    jt_ += dct;
    const double dcq = 1.5 * lambda * dct * (su.radius / scene.basis.radius);
    jq_ += -sense_[k] * dcq * (k == 0 ? 1.0 : -1.0);  // Δθ0 raises rotor 0, lowers rotor 1
  }
  const double omega = scene.reference_omega > 0 ? scene.reference_omega : 1.0;
  tau_ = tau_revs_ * 2.0 * kPi / omega;
  steps_per_rev_ = 1;
}

void ThrustTrim::update(const Step& step, const Scene& scene, ControlSet& controls) {
  double ct = 0;
  for (int i : rotor_idx_) ct += scene.rotors[static_cast<std::size_t>(i)].loads.ct;
  const double cmz = scene.vehicle(5);
  const double d_mean = step.dt / tau_ * (target_ - ct) / jt_;
  const double d_diff = torque_ ? step.dt / tau_ * (0.0 - cmz) / jq_ : 0.0;
  for (std::size_t k = 0; k < ctrl_idx_.size(); ++k)
    controls.values(ctrl_idx_[k]) += d_mean + (k == 0 ? d_diff : -d_diff);
  const double omega = scene.reference_omega > 0 ? scene.reference_omega : 2.0 * kPi / step.dt;
  steps_per_rev_ = std::max(1L, std::lround(2.0 * kPi / (omega * step.dt)));
  window_.emplace_back(ct, cmz);
  while (static_cast<long>(window_.size()) > steps_per_rev_) window_.pop_front();
}

TrimStatus ThrustTrim::status() const {
  TrimStatus s;
  s.has_targets = true;
  double ct = 0, cmz = 0;
  for (const auto& w : window_) ct += w.first, cmz += w.second;
  const double n = std::max<std::size_t>(1, window_.size());
  ct /= n;
  cmz /= n;
  s.target_names = {"CT"};
  s.targets = Eigen::VectorXd::Constant(1, target_);
  s.averages = Eigen::VectorXd::Constant(1, ct);
  s.residual = std::abs(target_ - ct);
  if (torque_) {
    s.target_names.push_back("CMz");
    s.targets.conservativeResize(2);
    s.averages.conservativeResize(2);
    s.targets(1) = 0.0;
    s.averages(1) = cmz;
    s.residual = std::max(s.residual, std::abs(cmz));
  }
  s.tolerance = tol_;
  s.converged = !window_.empty() && s.residual <= tol_;
  return s;
}

// State: the steps per revolution (set at the first update) and the convergence window.
template <class A, class S>
void ThrustTrim::state_io(A& a, S& s) {
  io(a, "steps_per_rev", s.steps_per_rev_);
  io_size(a, "window", s.window_);
  for (auto& [ct, cmz] : s.window_) {
    io(a, "window.ct", ct);
    io(a, "window.cmz", cmz);
  }
}

void ThrustTrim::save_state(StateWriter& out) const { state_io(out, *this); }
void ThrustTrim::load_state(StateReader& in) { state_io(in, *this); }
