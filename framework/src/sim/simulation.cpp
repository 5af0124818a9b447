#include "sim/simulation.hpp"

#include "output/json_writer.hpp"
#include "output/output_writer.hpp"

#include <rotorlab/biot_savart.hpp>
#include <rotorlab/momentum_theory.hpp>
#include <rotorlab/vtk_xml.hpp>

#include <omp.h>

#include <fcntl.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rotorlab {

void evaluate_velocity(const VelocitySource& src, PointsIn pts, PointsOut out) {
  const Eigen::Index n = pts.cols();
  if (n == 0) return;
  // Small batches are not worth a parallel region (thread wake-up costs more than cheap sources).
  if (src.batch_evaluation() || n < 512 || omp_get_max_threads() == 1 || omp_in_parallel()) {
    src.add_induced_velocity(pts, out);
    return;
  }
#pragma omp parallel
  {
    const Eigen::Index nt = omp_get_num_threads(), t = omp_get_thread_num();
    const Eigen::Index a = n * t / nt, b = n * (t + 1) / nt;
    if (b > a) src.add_induced_velocity(pts.middleCols(a, b - a), out.middleCols(a, b - a));
  }
}

namespace {

const char* kCoeffNames[6] = {"CFx", "CFy", "CFz", "CMx", "CMy", "CMz"};

struct MapRow {
  double psi;
  int station;
  double r, inflow, alpha, cl, cd, mach, gamma, dct;
};

}  // namespace

struct Simulation::Impl {
  const CaseConfig& cfg;
  PluginHost& host;
  const Services& services;
  RunOptions opts;
  Scene scene;
  std::vector<RotorSetup> setups;
  std::vector<std::unique_ptr<LiftingSurface>> surfaces;
  std::vector<std::unique_ptr<Body>> bodies;
  std::unique_ptr<WakeModel> wake;
  std::unique_ptr<TrimLaw> trim;
  std::vector<BladeSolution> solutions;
  ControlSet controls;
  long completed = 0;
  // averaging window
  std::vector<ComponentSummary> sums;
  // Elements released during the current wake step, not yet handed to the wake (see step()).
  VortexElements in_transit;
  struct TransitSource final : VelocitySource {
    const VortexElements* e = nullptr;
    void add_induced_velocity(PointsIn pts, PointsOut out) const override {
      for (Eigen::Index i = 0; i < pts.cols(); ++i) {
        const Vec3 x = pts.col(i);
        Vec3 u = Vec3::Zero();
        for (Eigen::Index s = 0; s < e->gamma.size(); ++s) {
          const double rc = e->core(s);
          u += segment_velocity(x, e->start.col(s), e->end.col(s), e->gamma(s), rc,
                                rc > 0.0 ? CoreModel::kVatistas : CoreModel::kSingular);
        }
        out.col(i) += u;
      }
    }
  } transit_source;
  bool count_transit = false;  // the wake takes released elements: they induce velocity in transit
  // Rotors and bodies by name: every sum over components and the order in which released vortex
  // elements reach the wake follow it, so the order of the YAML blocks changes no result.
  std::vector<std::size_t> rotor_order, body_order;
  long n_avg = 0;
  std::vector<BladeSolveStats> solve_stats;  // one per rotor
  long window_steps() const {  // the averaging window: the last average_revs whole revolutions
    return scene.reference_omega > 0 ? static_cast<long>(cfg.time.average_revs) * cfg.time.steps_per_rev : 1;
  }
  void count_solve(BladeSolveStats& c, const BladeSolution& s, long n) const {
    const bool bad = !(s.residual <= s.tolerance);
    const bool in_window = n >= cfg.time.steps - window_steps();
    c.tolerance = std::max(c.tolerance, s.tolerance);
    ++c.solves;
    c.unconverged += bad;
    c.max_residual = std::max(c.max_residual, s.residual);
    if (!in_window) return;
    ++c.window_solves;
    c.window_unconverged += bad;
    c.window_max_residual = std::max(c.window_max_residual, s.residual);
  }
  std::vector<std::vector<MapRow>> maps;
  double t_blades = 0, t_bodies = 0, t_trim = 0, t_wake = 0, t_output = 0;  // phase wall times [s]
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  Impl(const CaseConfig& c, PluginHost& h, const Services& s, RunOptions o)
      : cfg(c), host(h), services(s), opts(std::move(o)) {}

  RotorState rotor_state(std::size_t i, double t) const {
    RotorState st;
    st.time = t;
    st.psi = setups[i].phase + setups[i].omega * t;
    double in[3] = {0, 0, 0};
    for (const auto& m : cfg.mixing)
      if (m.rotor == static_cast<int>(i)) in[m.input] = m.base + m.row.dot(controls.values);
    st.theta0 = in[0];
    st.theta1c = in[1];
    st.theta1s = in[2];
    return st;
  }

  void build() {
    scene.flight = cfg.flight;
    scene.basis = cfg.basis;
    scene.reference_point = cfg.reference_point;
    setups.reserve(cfg.rotors.size());
    for (const auto& r : cfg.rotors) setups.push_back(r.setup);
    if (cfg.reference_rotor >= 0) scene.reference_omega = setups[static_cast<std::size_t>(cfg.reference_rotor)].omega;
    controls = cfg.controls;
    if (cfg.has_wake) {
      wake = host.create<WakeModel>(*cfg.wake.entry, cfg.wake.params, services);
      for (auto& su : setups) su.wake_resolves_tip_vortices = wake->resolves_tip_vortices();
      count_transit = wake->takes_released();
      transit_source.e = &in_transit;
    }
    for (std::size_t i = 0; i < cfg.rotors.size(); ++i) {
      surfaces.push_back(host.create<LiftingSurface>(*cfg.rotors[i].blade.entry, cfg.rotors[i].blade.params, services));
      surfaces.back()->initialize(setups[i], cfg.flight);
      setups[i].near_wake = surfaces.back()->near_wake();
      if (wake && count_transit && setups[i].near_wake.extent <= 0.0)
        cfg.rotors[i].blade.params.fail(
            "type",
            "the " + cfg.wake.entry->type + " wake takes its vorticity from the rows a blade model's near lattice "
                "releases, and " + cfg.rotors[i].blade.entry->type + " keeps no near lattice: the rotor would feel no "
                "induced velocity",
            "use a lifting line that releases its wake: blade: {type: weissinger_l, near_wake_closure: closed} "
            "(configs/presets/wake/" + cfg.wake.entry->type + ".yaml)");
      if (wake && setups[i].near_wake.extent > 0.0) {
        const WakeModel::Closure need = wake->required_closure();
        const bool closed = setups[i].near_wake.closed;
        if ((need == WakeModel::Closure::kOpen && closed) || (need == WakeModel::Closure::kClosed && !closed))
          cfg.rotors[i].blade.params.fail(
              "near_wake_closure",
              std::string("the ") + cfg.wake.entry->type + " wake needs the near lattice " +
                  (closed ? "open (it starts its own filaments where the lattice ends; a kept shed side "
                            "would be a spurious spanwise vortex)"
                          : "closed (it takes the released rows; an open end drops each row's last shed vortex)"),
              std::string("set near_wake_closure: ") + (closed ? "open" : "closed"));
      }
    }
    solutions.resize(setups.size());
    solve_stats.resize(setups.size());
    for (std::size_t i = 0; i < setups.size(); ++i) solve_stats[i].name = setups[i].name;
    for (const auto& b : cfg.bodies) {
      bodies.push_back(host.create<Body>(*b.entry, b.params, services));
      BodySetup bs;
      bs.name = b.name;
      bs.basis = cfg.basis;
      bs.reference_point = cfg.reference_point;
      bs.reference_omega = scene.reference_omega;
      bodies.back()->initialize(bs, cfg.flight);
    }
    scene.rotors.resize(setups.size());
    for (std::size_t i = 0; i < setups.size(); ++i) {
      scene.rotors[i].setup = &setups[i];
      scene.rotors[i].state = rotor_state(i, 0.0);
      scene.rotors[i].loads.name = setups[i].name;
      scene.rotors[i].loads.kind = "rotor";
    }
    scene.bodies.resize(bodies.size());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      scene.bodies[i].name = cfg.bodies[i].name;
      scene.bodies[i].kind = "body";
    }
    auto by_name = [](std::size_t n, auto&& name) {
      std::vector<std::size_t> o(n);
      for (std::size_t i = 0; i < n; ++i) o[i] = i;
      std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return name(a) < name(b); });
      return o;
    };
    rotor_order = by_name(setups.size(), [&](std::size_t i) { return setups[i].name; });
    body_order = by_name(bodies.size(), [&](std::size_t i) { return cfg.bodies[i].name; });
    scene.external_velocity = [this](PointsIn pts, PointsOut out) {
      out += onset_at(pts, wake.get());
    };
    scene.body_interior = [this](PointsIn pts, std::vector<char>& inside) {
      for (const auto& b : bodies) b->mark_interior(pts, inside);
    };
    if (wake) wake->initialize(scene);
    if (cfg.trim.entry) {
      trim = host.create<TrimLaw>(*cfg.trim.entry, cfg.trim.params, services);
      trim->initialize(scene, controls);
    }
    for (std::size_t i = 0; i < setups.size(); ++i) sums.push_back({setups[i].name, "rotor"});
    for (const auto& b : cfg.bodies) sums.push_back({b.name, "body"});
    sums.push_back({"vehicle", "vehicle"});
    maps.resize(setups.size());
  }

  // V∞ + in transit + wake + bodies at pts, leaving out `self`. With `wake_part`, the wake's share
  // of it is returned there as well (zero without a wake).
  Points onset_without_surfaces(PointsIn pts, const VelocitySource* self, Points* wake_part = nullptr) const {
    Points u(3, pts.cols());
    u.colwise() = cfg.flight.freestream;
    if (count_transit && in_transit.size() > 0) evaluate_velocity(transit_source, pts, u);
    if (wake_part) {
      wake_part->setZero(3, pts.cols());
      if (wake && wake.get() != self) evaluate_velocity(*wake, pts, *wake_part);
      u += *wake_part;
    } else if (wake && wake.get() != self) {
      evaluate_velocity(*wake, pts, u);
    }
    for (std::size_t i : body_order)
      if (bodies[i].get() != self) evaluate_velocity(*bodies[i], pts, u);
    return u;
  }
  // Adds every lifting surface but `self` at pts, in the order of their names.
  void add_surfaces(PointsIn pts, const VelocitySource* self, Points& u) const {
    for (std::size_t i : rotor_order)
      if (surfaces[i].get() != self) evaluate_velocity(*surfaces[i], pts, u);
  }
  // The whole onset at pts, leaving out `self`.
  Points onset_at(PointsIn pts, const VelocitySource* self) const {
    Points u = onset_without_surfaces(pts, self);
    add_surfaces(pts, self, u);
    return u;
  }

  void fill_loads(ComponentLoads& cl, const Loads& raw) const {
    const Loads l = raw.about(scene.reference_point);
    cl.loads = l;
    cl.cf.head<3>() = l.force / scene.basis.force_scale();
    cl.cf.tail<3>() = l.moment / scene.basis.moment_scale();
    cl.cp = l.power / scene.basis.power_scale();
  }

  static void check_finite(const Coeff6& c, double extra, const std::string& what, const Step& st) {
    if (!c.allFinite() || !std::isfinite(extra)) {
      std::ostringstream os;
      os << "run diverged: " << what << " loads are not finite at step " << st.index + 1
         << " (t = " << st.time << " s); the files written so far are kept";
      throw Error(os.str());
    }
  }

  // The sectional results too: a blade model can return finite (even zero) forces from a NaN
  // inflow or angle of attack.
  static void check_solution(const BladeSolution& s, const RotorSetup& su, const Step& st) {
    const Eigen::Index n = s.alpha.size();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double v[6] = {s.alpha(j), s.cl(j), s.cd(j), s.gamma(j), s.inflow(j), s.mach(j)};
      bool ok = s.force.col(j).allFinite();
      for (double x : v) ok = ok && std::isfinite(x);
      if (ok) continue;
      std::ostringstream os;
      os << "run diverged: rotor '" << su.name << "' blade solution is not finite at step " << st.index + 1
         << " (t = " << st.time << " s): blade " << j / s.stations << ", r/R = "
         << s.r(j % s.stations) / su.radius << ": inflow " << s.inflow(j) << ", alpha " << s.alpha(j) << " rad, cl "
         << s.cl(j) << ", gamma " << s.gamma(j) << " m^2/s; the files written so far are kept";
      throw Error(os.str());
    }
  }

  // The lifting surfaces of one sub-step (coupling: block). What does not change within the
  // sub-step (V∞, in transit, wake, bodies) is evaluated once per surface; each pass adds the other
  // surfaces' velocity and solves. Jacobi: all onsets from the same state (the others' previous
  // sub-step, or previous pass), then all solves; Gauss–Seidel: one surface after the other, each
  // from the latest circulation; symmetric: a forward and a backward sweep. The rotors go in the
  // order of their names, so the order of the YAML changes nothing.
  void solve_surfaces(const SubStep& ss, long n, VortexElements& released) {
    const std::size_t ns = surfaces.size();
    std::vector<Points> fixed(ns), wake_parts(ns);
    for (std::size_t i = 0; i < ns; ++i)
      fixed[i] = onset_without_surfaces(surfaces[i]->control_points(), surfaces[i].get(), &wake_parts[i]);
    auto onset = [&](std::size_t i) {
      Points u = fixed[i];
      add_surfaces(surfaces[i]->control_points(), surfaces[i].get(), u);
      return u;
    };
    auto solve = [&](std::size_t i, const Points& u, bool count) {
      surfaces[i]->solve(ss, u, wake_parts[i], solutions[i]);
      surfaces[i]->release(released);
      if (count) count_solve(solve_stats[i], solutions[i], n);
    };
    using S = CouplingConfig::Surfaces;
    const int passes = 1 + cfg.coupling.corrections;
    for (int p = 0; p < passes; ++p) {
      const bool last = p + 1 == passes;  // the solve statistics count each surface once per sub-step
      if (cfg.coupling.surfaces == S::kJacobi) {
        std::vector<Points> onsets(ns);
        for (std::size_t i = 0; i < ns; ++i) onsets[i] = onset(i);
        for (std::size_t i : rotor_order) solve(i, onsets[i], last);
        continue;
      }
      for (std::size_t i : rotor_order) solve(i, onset(i), last && cfg.coupling.surfaces == S::kGaussSeidel);
      if (cfg.coupling.surfaces == S::kSymmetricGaussSeidel)
        for (auto it = rotor_order.rbegin(); it != rotor_order.rend(); ++it) solve(*it, onset(*it), last);
    }
  }

  void step(long n, std::ofstream& csv) {
    const double dt = cfg.time.dt;
    Step st{n, (n + 1) * dt, dt};
    // Released elements are held in transit (and induce velocity when the wake takes them) from
    // their release in set_kinematics until wake->advance hands them over: one owner at a time.
    VortexElements& released = in_transit;
    released = VortexElements();
    double t0 = now();
    const int m = cfg.time.substeps;
    for (int k = 1; k <= m; ++k) {
      SubStep ss{st, k, m, n * dt + k * dt / m, dt / m};
      for (std::size_t i : rotor_order) {
        surfaces[i]->set_kinematics(ss, rotor_state(i, ss.time));
        surfaces[i]->release(released);
      }
      solve_surfaces(ss, n, released);
    }
    double t1 = now();
    t_blades += t1 - t0;
    std::vector<Points> body_onsets(bodies.size());  // Jacobi, as the surfaces
    for (std::size_t i = 0; i < bodies.size(); ++i)
      body_onsets[i] = onset_at(bodies[i]->control_points(), bodies[i].get());
    for (std::size_t i : body_order) {
      bodies[i]->solve(st, body_onsets[i]);
      bodies[i]->release(released);
    }
    t0 = now();
    t_bodies += t0 - t1;
    // loads
    Coeff6 vehicle = Coeff6::Zero();
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const BladeSolution& s = solutions[i];
      Loads l;
      l.point = scene.reference_point;
      for (Eigen::Index j = 0; j < s.force.cols(); ++j) {
        l.force += s.force.col(j);
        l.moment += (s.position.col(j) - l.point).cross(s.force.col(j));
        l.power -= s.force.col(j).dot(s.velocity.col(j));
      }
      RotorView& rv = scene.rotors[i];
      rv.state = rotor_state(i, st.time);
      rv.solution = &solutions[i];
      fill_loads(rv.loads, l);
      rv.loads.ct = l.force.dot(setups[i].e3) / scene.basis.force_scale();
      const RotorSetup& su = setups[i];
      rv.own_ct = l.force.dot(su.e3) / (cfg.flight.density * kPi * su.radius * su.radius *
                                        su.tip_speed() * su.tip_speed());
      check_finite(rv.loads.cf, rv.loads.cp, "rotor '" + su.name + "'", st);
      check_solution(s, su, st);
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      fill_loads(scene.bodies[i], bodies[i]->loads());
      check_finite(scene.bodies[i].cf, 0.0, "body '" + scene.bodies[i].name + "'", st);
    }
    for (std::size_t i : rotor_order) vehicle += scene.rotors[i].loads.cf;
    for (std::size_t i : body_order) vehicle += scene.bodies[i].cf;
    scene.vehicle = vehicle;
    scene.time = st.time;
    scene.step = n + 1;
    if (trim) trim->update(st, scene, controls);
    if (!controls.values.allFinite()) throw Error("trim law produced non-finite controls at step " + std::to_string(n + 1));
    t1 = now();
    t_trim += t1 - t0;
    if (wake) {
      const VortexElements handed = std::move(in_transit);
      in_transit = VortexElements();  // the wake owns them from here on
      wake->advance(st, scene, handed);
    }
    t0 = now();
    t_wake += t0 - t1;
    record(n, st, csv);
    record_wake(n, st);
    const long every = cfg.vtk_every_steps;
    if (!opts.output_dir.empty() && ((every > 0 && (n + 1) % every == 0) || n + 1 == cfg.time.steps))
      snapshot(n + 1, st.time);
    t_output += now() - t0;
    completed = n + 1;
  }

  // wake/history.csv: the wake's diagnostics after every step (cell counts, vorticity kept,
  // deleted far away, removed inside bodies, flushed), so a run's losses can be followed in time.
  std::ofstream wake_csv;
  void record_wake(long n, const Step& st) {
    if (!wake || opts.output_dir.empty()) return;
    WakeDiagnostics d;
    wake->diagnostics(d);
    if (d.empty()) return;
    const std::string path = history_path(opts.output_dir);
    if (!wake_csv.is_open()) {
      std::error_code ec;
      fs::create_directories(fs::path(opts.output_dir) / "wake", ec);
      fs::remove(path, ec);  // a link or an old file is replaced, never written through
      wake_csv.open(path);
      wake_csv << "step,time";
      for (const auto& [k, v] : d) wake_csv << "," << k;
      wake_csv << "\n";
    }
    wake_csv << std::setprecision(10) << n + 1 << "," << st.time;
    for (const auto& [k, v] : d) wake_csv << "," << v;
    wake_csv << "\n";
    wake_csv.flush();
    if (!wake_csv) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  }

  // VTK snapshots (docs/output.md): DIR/vtk/<series>_<step>.vtp|.vtu, and DIR/vtk/<series>.pvd
  // rewritten after each, so that a stopped run leaves a readable series.
  std::map<std::string, VtkSeries> series;
  void write_snapshot(const std::string& name, const VtkDataset& d, long step, double time) {
    const fs::path dir = fs::path(opts.output_dir) / "vtk";
    fs::create_directories(dir);
    char num[32];
    std::snprintf(num, sizeof num, "_%06ld", step);
    const std::string file = name + num + d.extension();
    write_vtk_xml((dir / file).string(), d);
    VtkSeries& s = series[name];
    s.add(time, file);
    write_file_atomic((dir / (name + ".pvd")).string(), s.xml());
  }

  void snapshot(long step, double time) {
    if (!surfaces.empty()) write_snapshot("blades", blade_dataset(), step, time);
    if (wake) {
      VtkDataset d;
      if (wake->snapshot(scene, d)) write_snapshot("wake", d, step, time);
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      VtkDataset d;
      if (bodies[i]->snapshot(d)) write_snapshot("body_" + cfg.bodies[i].name, d, step, time);
    }
  }

  // Every rotor's blades as one quadrilateral per BladeSolution station: the chord (leading edge
  // 0.25c ahead of the station's quarter-chord point along the direction of motion, tilted by
  // the pitch θ) times the station width along the blade, with the station's results as cell data.
  VtkDataset blade_dataset() const {
    static const char* kScalars[] = {"rotor", "blade", "r_over_R", "gamma", "cl", "cd", "cm", "alpha_deg", "mach", "inflow"};
    constexpr int kN = sizeof kScalars / sizeof kScalars[0];
    VtkDataset d;
    std::vector<std::vector<double>> scalars(kN);
    std::vector<double> force, velocity;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const BladeSolution& s = solutions[i];
      const RotorSetup& su = setups[i];
      const RotorState& state = scene.rotors[i].state;  // at the end of the step, before the trim update
      for (int b = 0; b < s.blades; ++b) {
        const double psi_b = su.blade_azimuth(state.psi, b);
        const Vec3 rhat = su.blade_direction(psi_b), that = su.sense * su.e3.cross(rhat);
        for (int j = 0; j < s.stations; ++j) {
          const Eigen::Index k = b * s.stations + j;
          const double c = su.chord(s.r(j)), theta = state.pitch(su, psi_b, s.r(j));
          const Vec3 chord = std::cos(theta) * that + std::sin(theta) * su.e3, half = 0.5 * s.dr(j) * rhat;
          const Vec3 le = s.position.col(k) + 0.25 * c * chord, te = s.position.col(k) - 0.75 * c * chord;
          const std::int64_t p0 = d.add_point(le - half);
          d.add_point(le + half);
          d.add_point(te + half);
          d.add_point(te - half);
          d.add_cell(VtkCellType::kQuad, {p0, p0 + 1, p0 + 2, p0 + 3});
          const double v[kN] = {static_cast<double>(i), static_cast<double>(b), s.r(j) / su.radius, s.gamma(k),
                                s.cl(k), s.cd(k), s.cm(k), rad2deg(s.alpha(k)), s.mach(k), s.inflow(k)};
          for (int q = 0; q < kN; ++q) scalars[q].push_back(v[q]);
          for (int q = 0; q < 3; ++q) {
            force.push_back(s.force(q, k));
            velocity.push_back(s.velocity(q, k));
          }
        }
      }
    }
    for (int q = 0; q < kN; ++q) d.add_cell_array(kScalars[q], 1, std::move(scalars[q]));
    d.add_cell_array("force", 3, std::move(force));
    d.add_cell_array("blade_velocity", 3, std::move(velocity));
    return d;
  }

  std::string loads_path() const { return (fs::path(opts.output_dir) / "loads.csv").string(); }

  void record(long n, const Step& st, std::ofstream& csv) {
    const double psi_main = scene.reference_omega > 0
                                ? rad2deg(setups[static_cast<std::size_t>(cfg.reference_rotor)].phase +
                                          scene.reference_omega * st.time)
                                : 0.0;
    csv << std::setprecision(10) << n + 1 << "," << st.time << "," << std::fmod(psi_main, 360.0);
    auto put = [&](const ComponentLoads& c, bool rotor) {
      if (rotor) csv << "," << c.ct << "," << c.cp;
      for (int k = 0; k < 6; ++k) csv << "," << c.cf(k);
    };
    for (const auto& r : scene.rotors) put(r.loads, true);
    for (const auto& b : scene.bodies) put(b, false);
    for (int k = 0; k < 6; ++k) csv << "," << scene.vehicle(k);
    for (Eigen::Index k = 0; k < controls.values.size(); ++k) csv << "," << rad2deg(controls.values(k));
    csv << "\n";
    csv.flush();
    if (!csv) throw Error("cannot write '" + loads_path() + "': " + std::strerror(errno));
    // averaging window: the last average_revs whole revolutions (or the last step without rotors)
    if (n >= cfg.time.steps - window_steps()) {
      std::size_t k = 0;
      for (const auto& r : scene.rotors) {
        sums[k].ct += r.loads.ct;
        sums[k].cp += r.loads.cp;
        sums[k++].cf += r.loads.cf;
      }
      for (const auto& b : scene.bodies) sums[k++].cf += b.cf;
      for (std::size_t i : rotor_order) sums[k].cp += scene.rotors[i].loads.cp;
      sums[k].cf += scene.vehicle;
      ++n_avg;
    }
    // blade maps: blade 0 over the last revolution
    if (cfg.blade_maps && scene.reference_omega > 0 &&
        n >= cfg.time.steps - static_cast<long>(cfg.blade_map_revs) * cfg.time.steps_per_rev) {
      for (std::size_t i = 0; i < setups.size(); ++i) {
        const BladeSolution& s = solutions[i];
        // unwrapped azimuth within the map window, so several revolutions stay distinct
        const double psi = rad2deg(scene.rotors[i].state.psi);
        for (int j = 0; j < s.stations; ++j) {
          const double dct = s.force.col(j).dot(setups[i].e3) / scene.basis.force_scale() /
                             (s.dr(j) / setups[i].radius);
          maps[i].push_back({cfg.blade_map_revs > 1 ? psi : std::fmod(psi, 360.0), j, s.r(j) / setups[i].radius, s.inflow(j),
                             rad2deg(s.alpha(j)), s.cl(j), s.cd(j), s.mach(j), s.gamma(j), dct});
        }
      }
    }
  }

  std::string csv_header() const {
    std::string h = "step,time,psi_main_deg";
    auto put = [&](const std::string& name, bool rotor) {
      if (rotor) h += "," + name + ".CT," + name + ".CP";
      for (const char* c : kCoeffNames) h += "," + name + "." + c;
    };
    for (const auto& s : setups) put(s.name, true);
    for (const auto& b : cfg.bodies) put(b.name, false);
    for (const char* c : kCoeffNames) h += std::string(",vehicle.") + c;
    for (const auto& c : controls.names) h += ",control." + c + "_deg";
    return h + "\n";
  }

  void write_maps() const {
    if (!cfg.blade_maps || scene.reference_omega <= 0) return;
    fs::create_directories(fs::path(opts.output_dir) / "blade");
    for (std::size_t i = 0; i < setups.size(); ++i) {
      std::ostringstream os;
      os << "psi_deg,r_over_R,inflow,alpha_deg,cl,cd,mach,gamma,dCT_dr\n" << std::setprecision(8);
      for (const auto& r : maps[i])
        os << r.psi << "," << r.r << "," << r.inflow << "," << r.alpha << "," << r.cl << "," << r.cd
           << "," << r.mach << "," << r.gamma << "," << r.dct << "\n";
      // The map's metadata beside it (the CSV itself is plain: its header is the first line).
      JsonWriter j;
      j.begin_object();
      j.value("rotor", setups[i].name);
      j.value("blade", 0);
      j.value("revolutions", cfg.blade_map_revs);
      j.value("psi_unwrapped", cfg.blade_map_revs > 1);
      j.begin_object("columns");
      j.value("psi_deg", "azimuth of blade 0 [deg], in [0, 360) or unwrapped when revolutions > 1");
      j.value("r_over_R", "station radius / R [-]");
      j.value("inflow", "inflow ratio lambda = -(u_onset . e3)/(Omega R), positive down through the disk [-]");
      j.value("alpha_deg", "angle of attack [deg]");
      j.value("cl", "section lift coefficient [-]");
      j.value("cd", "section drag coefficient [-]");
      j.value("mach", "section Mach number [-]");
      j.value("gamma", "bound circulation [m^2/s]");
      j.value("dCT_dr", "dC_T/d(r/R) on the reference basis [-]");
      j.end_object();
      j.end_object();
      write_file_atomic((fs::path(opts.output_dir) / "blade" / (setups[i].name + ".json")).string(), j.str());
      write_file_atomic((fs::path(opts.output_dir) / "blade" / (setups[i].name + ".csv")).string(), os.str());
    }
  }

  // Checkpoint and restart (docs/design.md §Checkpoint and restart). The kernel's state: the step
  // count, controls, averaging sums, solve statistics, blade-map rows, the Scene's last loads and
  // blade solutions, the VTK series so far and the sizes of the CSV files; phase timers are not
  // kept. Every plugin's state follows in its own section.
  std::uint64_t loads_bytes = 0, history_bytes = 0;  // the CSV files' sizes after the last step
  static std::string history_path(const std::string& out) { return (fs::path(out) / "wake" / "history.csv").string(); }

  template <class A>
  static void loads_io(A& a, const std::string& name, ComponentLoads& c) {
    a.begin(name);
    io(a, "force", c.loads.force);
    io(a, "moment", c.loads.moment);
    io(a, "point", c.loads.point);
    io(a, "power", c.loads.power);
    io(a, "ct", c.ct);
    io(a, "cp", c.cp);
    io(a, "cf", c.cf);
    a.end();
  }
  template <class A>
  static void solution_io(A& a, BladeSolution& b) {
    a.begin("solution");
    io(a, "blades", b.blades);
    io(a, "stations", b.stations);
    io(a, "r", b.r);
    io(a, "dr", b.dr);
    io(a, "position", b.position);
    io(a, "force", b.force);
    io(a, "velocity", b.velocity);
    io(a, "alpha", b.alpha);
    io(a, "mach", b.mach);
    io(a, "cl", b.cl);
    io(a, "cd", b.cd);
    io(a, "cm", b.cm);
    io(a, "gamma", b.gamma);
    io(a, "inflow", b.inflow);
    io(a, "residual", b.residual);
    io(a, "tolerance", b.tolerance);
    a.end();
  }
  // Written by save (A = StateWriter) and read by restore (A = StateReader) from one description;
  // the names in this order are the archive's layout.
  template <class A>
  void kernel_io(A& a) {
    a.begin("kernel");
    long steps = cfg.time.steps, rotors = static_cast<long>(setups.size()), nbodies = static_cast<long>(bodies.size());
    io(a, "steps", steps);
    io(a, "rotors", rotors);
    io(a, "bodies", nbodies);
    if (steps != cfg.time.steps || rotors != static_cast<long>(setups.size()) ||
        nbodies != static_cast<long>(bodies.size()))
      throw Error("the checkpoint's state is of a run of " + std::to_string(steps) + " steps with " +
                  std::to_string(rotors) + " rotors and " + std::to_string(nbodies) + " bodies, the case has " +
                  std::to_string(cfg.time.steps) + ", " + std::to_string(setups.size()) + " and " +
                  std::to_string(bodies.size()));
    io(a, "completed", completed);
    io(a, "controls", controls.values);
    io(a, "n_avg", n_avg);
    for (auto& c : sums) {
      a.begin("sum " + c.name);
      io(a, "ct", c.ct);
      io(a, "cp", c.cp);
      io(a, "cf", c.cf);
      a.end();
    }
    for (std::size_t i = 0; i < setups.size(); ++i) {
      a.begin("rotor " + setups[i].name);
      BladeSolveStats& c = solve_stats[i];
      io(a, "solves", c.solves);
      io(a, "unconverged", c.unconverged);
      io(a, "window_solves", c.window_solves);
      io(a, "window_unconverged", c.window_unconverged);
      io(a, "max_residual", c.max_residual);
      io(a, "window_max_residual", c.window_max_residual);
      io(a, "tolerance", c.tolerance);
      solution_io(a, solutions[i]);
      RotorView& rv = scene.rotors[i];
      io(a, "state.time", rv.state.time);
      io(a, "state.psi", rv.state.psi);
      io(a, "state.theta0", rv.state.theta0);
      io(a, "state.theta1c", rv.state.theta1c);
      io(a, "state.theta1s", rv.state.theta1s);
      io(a, "own_ct", rv.own_ct);
      loads_io(a, "loads", rv.loads);
      Eigen::MatrixXd rows(10, static_cast<Eigen::Index>(maps[i].size()));
      for (std::size_t k = 0; k < maps[i].size(); ++k) {
        const MapRow& m = maps[i][k];
        rows.col(static_cast<Eigen::Index>(k)) << m.psi, m.station, m.r, m.inflow, m.alpha, m.cl, m.cd, m.mach,
            m.gamma, m.dct;
      }
      io(a, "blade_map", rows);
      maps[i].resize(static_cast<std::size_t>(rows.cols()));
      for (std::size_t k = 0; k < maps[i].size(); ++k) {
        const auto c = rows.col(static_cast<Eigen::Index>(k));
        maps[i][k] = {c(0), static_cast<int>(c(1)), c(2), c(3), c(4), c(5), c(6), c(7), c(8), c(9)};
      }
      a.end();
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) loads_io(a, "body " + scene.bodies[i].name, scene.bodies[i]);
    io(a, "vehicle", scene.vehicle);
    io(a, "time", scene.time);
    io(a, "step", scene.step);
    io(a, "in_transit.start", in_transit.start);
    io(a, "in_transit.end", in_transit.end);
    io(a, "in_transit.gamma", in_transit.gamma);
    io(a, "in_transit.core", in_transit.core);
    std::vector<std::string> names;
    for (const auto& [name, ser] : series) names.push_back(name);
    io_sequence(a, "vtk_series", names);
    for (const auto& name : names) {
      a.begin("vtk " + name);
      std::vector<double> times;
      std::vector<std::string> files;
      for (const auto& [t, f] : series[name].entries()) {
        times.push_back(t);
        files.push_back(f);
      }
      io_sequence(a, "times", times);
      io_sequence(a, "files", files);
      if (times.size() != files.size()) throw Error("vtk series '" + name + "': times and files differ in number");
      VtkSeries fresh;
      for (std::size_t k = 0; k < times.size(); ++k) fresh.add(times[k], files[k]);
      series[name] = fresh;
      a.end();
    }
    io(a, "loads_bytes", loads_bytes);
    io(a, "history_bytes", history_bytes);
    a.end();
  }

  // Plugins in their sections, by component name.
  template <class A, class F>
  void plugins_io(A& a, F&& each) {
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      a.begin("blade " + setups[i].name + " (" + cfg.rotors[i].blade.entry->type + ")");
      each(*surfaces[i]);
      a.end();
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      a.begin("body " + cfg.bodies[i].name + " (" + cfg.bodies[i].entry->type + ")");
      each(*bodies[i]);
      a.end();
    }
    if (wake) {
      a.begin("wake (" + cfg.wake.entry->type + ")");
      each(*wake);
      a.end();
    }
    if (trim) {
      a.begin("trim (" + cfg.trim.entry->type + ")");
      each(*trim);
      a.end();
    }
  }

  std::string save_state() {
    StateWriter w;
    kernel_io(w);
    plugins_io(w, [&](const auto& p) { p.save_state(w); });
    return w.bytes();
  }

  void load_state(const std::string& bytes, const std::string& source) {
    StateReader r(bytes, source);
    kernel_io(r);
    plugins_io(r, [&](auto& p) { p.load_state(r); });
    if (!r.at_end()) r.fail("entries remain after the last plugin's state");
    for (std::size_t i = 0; i < setups.size(); ++i) scene.rotors[i].solution = &solutions[i];
  }

  long checkpoints_written = 0;
  bool restored = false;  // restore() ran: run() continues from `completed`
  void write_checkpoint() {
    const fs::path out(opts.output_dir), dir = out / "checkpoint", tmp = out / "checkpoint.tmp",
                                         old = out / "checkpoint.old";
    std::error_code ec;
    if (!fs::exists(dir) && fs::exists(old / "state.bin")) fs::rename(old, dir);  // a restart from it
    fs::remove_all(tmp, ec);
    fs::create_directory(tmp, ec);
    if (ec) throw Error("cannot create '" + tmp.string() + "': " + ec.message());
    sync_path(loads_path(), false);
    loads_bytes = fs::file_size(loads_path());
    history_bytes = 0;
    if (wake_csv.is_open()) {
      sync_path(history_path(opts.output_dir), false);
      history_bytes = fs::file_size(history_path(opts.output_dir));
    }
    const std::string state = save_state();
    ++checkpoints_written;
    const char* pause = std::getenv("ROTORLAB_TEST_CHECKPOINT_PAUSE");  // tests/cli/checkpoint_restart.sh
    if (pause && std::atol(pause) == checkpoints_written) {
      // A test kills the run here, with state.bin half written: the previous checkpoint must stay.
      write_synced((tmp / "state.bin").string(), state.substr(0, state.size() / 2));
      write_synced((tmp / "paused").string(), "");
      for (;;) ::pause();
    }
    write_synced((tmp / "state.bin").string(), state);
    for (const auto& [name, content] : opts.checkpoint_files) write_synced((tmp / name).string(), content);
    sync_path(tmp.string(), true);
    // Keep the previous checkpoint until the new one is in place: find_checkpoint takes
    // checkpoint.old when a kill falls between the two renames.
    fs::remove_all(old, ec);
    if (fs::exists(dir)) fs::rename(dir, old);
    fs::rename(tmp, dir);
    sync_path(out.string(), true);
    fs::remove_all(old, ec);
  }

  static void sync_path(const std::string& path, bool directory) {
    const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      const std::string why = std::strerror(errno);
      if (fd >= 0) ::close(fd);
      throw Error("cannot sync '" + path + "': " + why);
    }
    ::close(fd);
  }

  static void write_synced(const std::string& path, const std::string& content) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    bool ok = fd >= 0;
    for (std::size_t done = 0; ok && done < content.size();) {
      const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      ok = n > 0;
      if (ok) done += static_cast<std::size_t>(n);
    }
    ok = ok && ::fsync(fd) == 0;
    const std::string why = std::strerror(errno);
    if (fd >= 0 && ::close(fd) != 0) ok = false;
    if (!ok) throw Error("cannot write '" + path + "': " + why);
  }
};

Simulation::Simulation(const CaseConfig& config, PluginHost& host, const Services& services, RunOptions opts)
    : impl_(std::make_unique<Impl>(config, host, services, std::move(opts))) {
  impl_->build();
}

Simulation::~Simulation() = default;

long Simulation::completed_steps() const { return impl_->completed; }

namespace {
// Cuts `path` back to `bytes`, the size it had when the checkpoint was written.
void truncate_to(const std::string& path, std::uintmax_t bytes) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size < bytes)
    throw Error("cannot restart: '" + path + "' " + (ec ? "cannot be read (" + ec.message() + ")" :
                "has " + std::to_string(size) + " bytes, fewer than the " + std::to_string(bytes) +
                " it had at the checkpoint"));
  fs::resize_file(path, bytes, ec);
  if (ec) throw Error("cannot truncate '" + path + "': " + ec.message());
}
}  // namespace

void Simulation::restore(const std::string& dir) {
  Impl& s = *impl_;
  const std::string path = (fs::path(dir) / "state.bin").string();
  std::ifstream f(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << f.rdbuf();
  if (!f) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  s.load_state(bytes.str(), path);
  truncate_to(s.loads_path(), s.loads_bytes);
  if (s.history_bytes > 0) {
    const std::string h = Impl::history_path(s.opts.output_dir);
    truncate_to(h, s.history_bytes);
    s.wake_csv.open(h, std::ios::app);
    if (!s.wake_csv) throw Error("cannot write '" + h + "': " + std::strerror(errno));
  }
  s.restored = true;
}

std::string find_checkpoint(const std::string& output_dir) {
  std::error_code ec;
  for (const char* name : {"checkpoint", "checkpoint.old"}) {
    const fs::path d = fs::path(output_dir) / name;
    if (fs::is_regular_file(d / "state.bin", ec)) return d.string();
  }
  return "";
}
const Scene& Simulation::scene() const { return impl_->scene; }

namespace {
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set from a signal handler");
}  // namespace

void request_stop(int signal) noexcept { g_stop_signal.store(signal, std::memory_order_relaxed); }
int stop_signal() noexcept { return g_stop_signal.load(std::memory_order_relaxed); }

RunResult Simulation::run() {
  Impl& s = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  std::ofstream csv;
  if (s.restored) {
    csv.open(s.loads_path(), std::ios::app);  // truncated to the checkpoint's rows by restore()
  } else {
    // A link (or an old file) at loads.csv is removed, not written through; the file is new.
    std::error_code ec;
    fs::remove(s.loads_path(), ec);
    csv.open(s.loads_path());
    csv << s.csv_header();
  }
  if (!csv) throw Error("cannot write '" + s.loads_path() + "': " + std::strerror(errno));
  const long N = s.cfg.time.steps;
  const long every = s.opts.checkpoint_every_steps;
  const bool tty = isatty(2);
  auto last = t0;
  long last_decile = -1;
  RunResult res;
  const long first = s.completed;  // 0, or the checkpoint's step after restore()
  for (long n = first; n < N; ++n) {
    s.step(n, csv);
    if (every > 0 && (n + 1) % every == 0 && n + 1 < N) {
      const double tc = s.now();
      s.write_checkpoint();
      s.t_output += s.now() - tc;
    }
    if (const int sig = g_stop_signal.load(std::memory_order_relaxed))
      throw Error("interrupted by signal " + std::to_string(sig) + " (" + strsignal(sig) + ") after step " +
                  std::to_string(n + 1) + " of " + std::to_string(N) + "; the files written so far are kept");
    if (!s.opts.quiet) {
      const auto now = std::chrono::steady_clock::now();
      const double el = std::chrono::duration<double>(now - t0).count();
      const long decile = (10 * (n + 1)) / N;
      // a terminal: twice a second; a log: every tenth of the run, and at least every 30 s
      const double since = std::chrono::duration<double>(now - last).count();
      const bool show = tty ? since > 0.5 || n + 1 == N : decile != last_decile || since > 30.0;
      if (show) {
        last = now;
        last_decile = decile;
        const double eta = el / static_cast<double>(n + 1 - first) * static_cast<double>(N - n - 1);
        const double rev = s.cfg.time.steps_per_rev > 0 && s.scene.reference_omega > 0
                               ? double(n + 1) / s.cfg.time.steps_per_rev : 0.0;
        std::fprintf(stderr, "%s[rotorlab] rev %.2f/%.2f  step %ld/%ld  elapsed %.1f s  ETA %.1f s%s",
                     tty ? "\r" : "", rev, s.cfg.time.revolutions, n + 1, N, el, eta, tty ? "" : "\n");
        std::fflush(stderr);
      }
    }
  }
  if (!s.opts.quiet && tty) std::fprintf(stderr, "\n");
  csv.close();
  if (!csv) throw Error("cannot write '" + s.loads_path() + "': " + std::strerror(errno));
  s.write_maps();
  if (s.wake) {
    fs::create_directories(fs::path(s.opts.output_dir) / "wake");
    s.wake->write_output((fs::path(s.opts.output_dir) / "wake").string(), s.scene);
  }
  if (!s.bodies.empty()) fs::create_directories(fs::path(s.opts.output_dir) / "body");
  for (const auto& b : s.bodies) b->write_output((fs::path(s.opts.output_dir) / "body").string());
  if (s.n_avg == 0) throw Error("no step fell in the averaging window (time.average_revs): nothing to average");
  for (auto& c : s.sums) {
    c.ct /= static_cast<double>(s.n_avg);
    c.cp /= static_cast<double>(s.n_avg);
    c.cf /= static_cast<double>(s.n_avg);
    res.components.push_back(c);
  }
  for (std::size_t i = 0; i < s.setups.size() && i < res.components.size(); ++i) {
    const RotorSetup& su = s.setups[i];
    res.components[i].pitch_075 = s.rotor_state(i, s.scene.time).theta0 + su.twist_at(0.75 * su.radius);
  }
  if (s.wake) s.wake->diagnostics(res.wake);
  res.phases = {{"blades", s.t_blades}, {"bodies", s.t_bodies}, {"trim", s.t_trim},
                {"wake", s.t_wake}, {"output", s.t_output}};
  res.controls = s.controls;
  res.blade_solves = s.solve_stats;
  if (s.trim) res.trim = s.trim->status();
  assess_result(s.cfg, s.setups, res);
  res.steps = N;
  res.averaged_steps = s.n_avg;
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

void assess_result(const CaseConfig& cfg, const std::vector<RotorSetup>& rotors, RunResult& r) {
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  const CoefficientBasis& basis = cfg.basis;
  const Vec3 vinf = cfg.flight.freestream;
  auto rank = [](const std::string& st) {
    return st == "failed" ? 3 : st == "implausible" ? 2 : st == "ok" ? 0 : 1;
  };
  auto set = [&](const char* status, std::string why) {
    if (rank(status) > rank(r.status)) r.status = status;
    r.status_reasons.push_back(std::move(why));
  };
  for (const ComponentSummary& c : r.components)
    if (!std::isfinite(c.ct) || !std::isfinite(c.cp) || !c.cf.allFinite())
      set("failed", "the mean loads of '" + c.name + "' are not finite");
  for (Eigen::Index k = 0; k < r.controls.values.size(); ++k)
    if (!(std::abs(r.controls.values(k)) <= 0.5 * kPi))
      set("implausible", "control '" + (k < static_cast<Eigen::Index>(r.controls.names.size())
                                            ? r.controls.names[static_cast<std::size_t>(k)]
                                            : std::to_string(k)) +
                             "' = " + num(rad2deg(r.controls.values(k))) + " deg is beyond +-90 deg");
  for (std::size_t i = 0; i < rotors.size() && i < r.components.size(); ++i) {
    // Blade loading C_T/σ on the rotor's own basis: a mean section C_l of about 6 C_T/σ, so C_T/σ
    // above 1 is beyond any airfoil (a slowed rotor stays below 0.2).
    const ComponentSummary& c = r.components[i];
    const RotorSetup& su = rotors[i];
    const double own = basis.force_scale() / (cfg.flight.density * kPi * su.radius * su.radius *
                                              su.tip_speed() * su.tip_speed());
    const double loading = c.cf.head<3>().norm() * own / su.solidity();
    if (su.solidity() > 0 && su.tip_speed() > 0 && !(loading <= 1.0))
      set("implausible", "rotor '" + c.name + "': blade loading |C_F|/sigma = " + num(loading) +
                             " on its own basis is above 1 (a mean section lift coefficient of about 6 |C_F|/sigma)");
  }
  for (std::size_t i = 0; i < rotors.size() && i < r.components.size(); ++i) {
    const ComponentSummary& c = r.components[i];
    if (!std::isfinite(c.pitch_075)) continue;
    const RotorSetup& su = rotors[i];
    const double ct = c.cf.head<3>().dot(su.e3);
    const double lambda_c = -vinf.dot(su.e3) / su.tip_speed();
    const double phi = std::atan(lambda_c / 0.75);
    if (c.pitch_075 > phi + deg2rad(2.0) && !(ct > 0.0))
      set("implausible", "rotor '" + c.name + "': thrust C_T = " + num(ct) + " is not positive at blade pitch " +
                             num(rad2deg(c.pitch_075)) + " deg at 0.75R (inflow angle of its axial flight " +
                             num(rad2deg(phi) + 0.0) + " deg)");
  }
  std::vector<char> done(rotors.size(), 0);
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    if (done[i] || i >= r.components.size()) continue;
    std::vector<std::size_t> group{i};
    for (std::size_t k = i + 1; k < rotors.size(); ++k)
      if (!done[k] && on_one_shaft_axis(rotors[i].hub, rotors[i].e3, rotors[k].hub, rotors[k].e3, rotors[i].radius) &&
          rotors[k].e3.dot(rotors[i].e3) > 0)
        group.push_back(k);
    double thrust = 0.0, energy = 0.0;  // [N], [W]
    std::string names;
    for (std::size_t k : group) {
      done[k] = 1;
      const ComponentSummary& c = r.components[k];
      const Vec3 f = c.cf.head<3>() * basis.force_scale();
      thrust += f.dot(rotors[i].e3);
      energy += c.cp * basis.power_scale() + f.dot(vinf);
      names += (names.empty() ? "'" : " + '") + c.name + "'";
    }
    if (!(thrust > 0.0)) continue;
    const RotorSetup& su = rotors[i];
    const double vt = su.tip_speed(), area = kPi * su.radius * su.radius;
    const double ct_own = thrust / (cfg.flight.density * area * vt * vt);
    const double vn = vinf.dot(su.e3);  // freestream along the thrust: air flowing down through the disk is < 0
    const double mu = (vinf - vn * su.e3).norm() / vt, lambda_c = -vn / vt;
    const double ideal = thrust * glauert_inflow(ct_own, mu, lambda_c) * vt;  // [W]
    // A pair is a biplane: its gap lets it go below the one-disk minimum (Prandtl 1924: about 0.85
    // of a monoplane's induced drag at gap/span 0.07), so the pair's bound is 0.8 of the ideal.
    const double share = group.size() > 1 ? 0.8 : 1.0;
    if (energy < share * ideal) {
      set("implausible",
          "rotor " + names + ": power into the air C_P + C_F.V/(OmegaR) = " + num(energy / basis.power_scale()) +
          " is below " + (group.size() > 1 ? "0.8 of " : "") + "the ideal induced power " +
          num(ideal / basis.power_scale()) + " of its thrust C_T = " + num(thrust / basis.force_scale()) +
          " (Glauert momentum theory; in hover: figure of merit above 1)");
    }
  }
  for (const BladeSolveStats& b : r.blade_solves)
    if (b.window_unconverged > 0)
      set("unconverged", "rotor '" + b.name + "': blade solve not converged in " + std::to_string(b.window_unconverged) +
                             " of " + std::to_string(b.window_solves) +
                             " sub-steps of the averaging window (largest residual " + num(b.window_max_residual) +
                             ", tolerance " + num(b.tolerance) + ")");
  if (r.trim.has_targets && !r.trim.converged)
    set("untrimmed", "trim not converged: residual " + num(r.trim.residual) + " above the tolerance " +
                         num(r.trim.tolerance));
}

}  // namespace rotorlab
