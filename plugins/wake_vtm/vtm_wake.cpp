// vtm_wake.cpp — the VTM wake model: parameters, velocity, sub-cycled transport, release, output.
#include "vtm_wake.hpp"

#include <rotorlab/error.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

using namespace rotorlab;

ParamSchema VorticityTransportWake::schema() {
  ParamSchema s("Vorticity Transport Model wake: cell vorticity on a sparse Cartesian grid, "
                "conservative WAF transport, Biot-Savart velocity by FMM (docs/vtm.md)");
  s.optional<double>("cells_per_radius", 16.0, "Cell size h = R / cells_per_radius of the reference "
                     "rotor (ignored when cell_size is set)", "-").range(2.0, 512.0);
  s.optional<double>("cell_size", 0.0, "Cell size h (0: from cells_per_radius)", "m").min(0.0);
  s.optional<double>("core_factor", 0.7071067811865476, "Rosenhead-Moore core delta / h (1/sqrt 2: "
                     "a cell's peak induced velocity at its edge)", "-").range(0.1, 4.0);
  s.optional<double>("cfl", 0.8, "Largest Courant number of a sweep: the wake step is sub-cycled to "
                     "keep it", "-").range(0.05, 1.0);
  s.optional<std::string>("limiter", "superbee", "WAF flux limiter")
      .one_of({"superbee", "van_leer", "minmod", "upwind", "lax_wendroff"});
  s.optional<std::string>("deposition", "cell",
                          "How released vortex segments enter the cells: area_weighted (trilinear "
                          "weights of each piece on the 8 nearest cells: circulation and its centroid "
                          "exact) or cell (each piece into the cell containing it: circulation exact, "
                          "moved up to h/2)")
      .one_of({"area_weighted", "cell"});
  s.optional<double>("activation", 1e-5, "Blocks above this fraction of max|omega| get neighbours", "-")
      .range(0.0, 1.0);
  s.optional<double>("deletion", 1e-6, "Blocks below this fraction of max|omega| (4 adaptations, no "
                     "active neighbour) are deleted", "-").range(0.0, 1.0);
  s.optional<double>("max_distance_radii", 8.0, "Vorticity farther than this many radii from the "
                     "reference point is deleted (one grid level)", "-").range(0.5, 1000.0);
  s.optional<int>("max_cells", 4000000, "Stop with an error if the grid grows beyond this").min(512);
  // 1e-3: the Caradonna–Tung VTM case gives C_T 0.004525990 against 0.004525980 at 1e-4 (2e-6
  // relative, far below the grid's few per cent) in 14 % less time (docs/vtm.md).
  s.optional<double>("fast_tolerance", 1e-3, "Relative tolerance of the fast Biot-Savart summation", "-")
      .range(1e-10, 0.1);
  return s;
}

VorticityTransportWake::VorticityTransportWake(const Params& p, const Services& s)
    : services_(&s),
      h_(p.get<double>("cell_size")),
      cells_per_radius_(p.get<double>("cells_per_radius")),
      core_factor_(p.get<double>("core_factor")),
      cfl_(p.get<double>("cfl")),
      eps_on_(p.get<double>("activation")),
      eps_off_(p.get<double>("deletion")),
      max_distance_r_(p.get<double>("max_distance_radii")),
      tolerance_(p.get<double>("fast_tolerance")),
      max_cells_(p.get<int>("max_cells")),
      limiter_(vtm::limiter_from(p.get<std::string>("limiter"))),
      deposition_(p.get<std::string>("deposition") == "cell" ? vtm::Deposition::Cell
                                                            : vtm::Deposition::AreaWeighted) {
  if (eps_off_ > eps_on_) p.fail("deletion", "must not exceed activation (" + std::to_string(eps_on_) + ")");
}

double VorticityTransportWake::core() const { return core_factor_ * grid_->h(); }

void VorticityTransportWake::initialize(const Scene& scene) {
  double R = scene.basis.radius;
  if (h_ <= 0.0) h_ = R / cells_per_radius_;
  centre_ = scene.reference_point;
  max_distance_ = max_distance_r_ * R;
  // Cell faces through the reference point, so that a symmetric configuration stays symmetric.
  grid_ = std::make_unique<vtm::Grid>(h_, centre_);
  grid_->set_deposition(deposition_);
  invalidate();
}

void VorticityTransportWake::velocity_at_cells(const ExternalVelocity& external, bool new_step) {
  auto& blocks = grid_->block_list();
  const std::size_t nb = blocks.size();
  // Cells whose velocity can matter: a WAF face flux involves 4 cells along the sweep and the cell
  // update 5, so u is needed only within 3 cells of vorticity. Blocks with vorticity need all their
  // cells; an empty block needs the 3-cell slabs (edges, corners) next to neighbours with vorticity.
  // Elsewhere u is set to 0, which changes nothing: every flux there is u · 0.
  std::vector<char> has(nb, 0);
  for (std::size_t b = 0; b < nb; ++b)
    for (int c = 0; c < vtm::kB3 && !has[b]; ++c)
      has[b] = blocks[b].vortical(c);
  std::vector<char> need(nb * vtm::kB3, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    char* nd = need.data() + b * vtm::kB3;
    if (has[b]) {
      std::fill(nd, nd + vtm::kB3, 1);
      continue;
    }
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const int nbr = blocks[b].nb[(dx + 1) + 3 * (dy + 1) + 9 * (dz + 1)];
          if (nbr < 0 || !has[static_cast<std::size_t>(nbr)]) continue;
          const auto in = [](int d, int i) { return d == 0 || (d < 0 ? i < 3 : i >= vtm::kB - 3); };
          for (int c = 0; c < vtm::kB3; ++c)
            if (in(dx, c % vtm::kB) && in(dy, (c / vtm::kB) % vtm::kB) && in(dz, c / (vtm::kB * vtm::kB))) nd[c] = 1;
        }
  }
  // The external part (blades, bodies, freestream) is evaluated once per wake step, at the blades'
  // position of the step's end, and kept for the sub-cycles (the blades do not move between
  // sub-cycles in the kernel's data flow); cells that become needed later get it then.
  std::unordered_map<std::uint64_t, int> old;
  if (!new_step)
    for (std::size_t b = 0; b < ext_keys_.size(); ++b) old[ext_keys_[b]] = static_cast<int>(b);
  std::vector<std::uint64_t> keys(nb);
  Points ext_new = Points::Zero(3, static_cast<Eigen::Index>(nb * vtm::kB3));
  std::vector<char> valid(nb * vtm::kB3, 0);
  std::vector<Eigen::Index> todo, targets;
  for (std::size_t b = 0; b < nb; ++b) {
    keys[b] = vtm::Grid::key(blocks[b]);
    const auto it = old.find(keys[b]);
    for (int c = 0; c < vtm::kB3; ++c) {
      const std::size_t k = b * vtm::kB3 + c;
      if (it != old.end()) {
        const std::size_t ko = static_cast<std::size_t>(it->second) * vtm::kB3 + c;
        if (ext_valid_[ko]) {
          ext_new.col(static_cast<Eigen::Index>(k)) = ext_.col(static_cast<Eigen::Index>(ko));
          valid[k] = 1;
        }
      }
      if (!need[k]) continue;
      targets.push_back(static_cast<Eigen::Index>(k));
      if (!valid[k]) todo.push_back(static_cast<Eigen::Index>(k));
    }
  }
  const auto centre_of = [&](Eigen::Index k) {
    return grid_->centre(blocks[static_cast<std::size_t>(k) / vtm::kB3], static_cast<int>(k % vtm::kB3));
  };
  if (!todo.empty()) {
    Points xm(3, static_cast<Eigen::Index>(todo.size()));
    for (std::size_t q = 0; q < todo.size(); ++q) xm.col(static_cast<Eigen::Index>(q)) = centre_of(todo[q]);
    Points um = Points::Zero(3, xm.cols());
    if (external) external(xm, um);
    for (std::size_t q = 0; q < todo.size(); ++q) {
      ext_new.col(todo[q]) = um.col(static_cast<Eigen::Index>(q));
      valid[static_cast<std::size_t>(todo[q])] = 1;
    }
  }
  ext_.swap(ext_new);
  ext_keys_.swap(keys);
  ext_valid_.swap(valid);
  // Own induced velocity at the needed cells.
  Points x(3, static_cast<Eigen::Index>(targets.size()));
  Points u(3, x.cols());
  for (std::size_t q = 0; q < targets.size(); ++q) {
    x.col(static_cast<Eigen::Index>(q)) = centre_of(targets[q]);
    u.col(static_cast<Eigen::Index>(q)) = ext_.col(targets[q]);
  }
  ensure_source();
  if (fmm_ && x.cols() > 0) fmm_->evaluate(x, u);
  for (auto& blk : blocks)
    for (int d = 0; d < 3; ++d) blk.u[d].fill(0.0);
  for (std::size_t q = 0; q < targets.size(); ++q) {
    auto& blk = blocks[static_cast<std::size_t>(targets[q]) / vtm::kB3];
    const int c = static_cast<int>(targets[q] % vtm::kB3);
    for (int d = 0; d < 3; ++d) blk.u[d][c] = u(d, static_cast<Eigen::Index>(q));
  }
}

void VorticityTransportWake::ensure_source() const {
  const std::lock_guard<std::mutex> lock(fmm_mutex_);
  if (fmm_current_) return;
  fmm_current_ = true;
  BiotSavartSources src;
  const auto& blocks = grid_->block_list();
  std::size_t n = 0;
  for (const auto& b : blocks)
    for (int c = 0; c < vtm::kB3; ++c)
      if (b.vortical(c)) ++n;
  src.particle_position.resize(3, static_cast<Eigen::Index>(n));
  src.particle_strength.resize(3, static_cast<Eigen::Index>(n));
  src.particle_core = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), core());
  const double vol = grid_->h() * grid_->h() * grid_->h();
  Eigen::Index k = 0;
  for (const auto& b : blocks)
    for (int c = 0; c < vtm::kB3; ++c)
      if (b.vortical(c)) {
        src.particle_position.col(k) = grid_->centre(b, c);
        src.particle_strength.col(k) = vol * Vec3(b.w[0][c], b.w[1][c], b.w[2][c]);
        ++k;
      }
  if (n == 0) {
    fmm_.reset();
    return;
  }
  FastSummationOptions o;
  o.tolerance = tolerance_;
  fmm_ = std::make_unique<FastBiotSavart>(src, o);
}

void VorticityTransportWake::transport(double dt, const ExternalVelocity& external) {
  if (grid_->blocks() == 0) return;
  deleted_ += grid_->adapt(eps_on_, eps_off_, centre_, max_distance_);
  invalidate();
  if (static_cast<long>(grid_->cells()) > max_cells_) {
    std::ostringstream os;
    os << "vtm: the wake grid has " << grid_->cells() << " cells, more than max_cells = " << max_cells_
       << "; raise max_cells, coarsen cells_per_radius or lower max_distance_radii";
    throw Error(os.str());
  }
  velocity_at_cells(external, true);
  const double umax = grid_->max_speed();
  if (!std::isfinite(umax))
    throw Error("vtm: non-finite velocity in the wake grid (run diverged); the files written so far are kept");
  const int n = std::max(1, static_cast<int>(std::ceil(umax * dt / (cfl_ * grid_->h()))));
  last_subcycles_ = n;
  const double sub = dt / n;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      deleted_ += grid_->adapt(eps_on_, eps_off_, centre_, max_distance_);
      invalidate();
      velocity_at_cells(external, false);
    }
    const bool forward = (sweeps_++ % 2) == 0;
    invalidate();
    for (int s = 0; s < 3; ++s) {
      const double c = grid_->sweep(forward ? s : 2 - s, sub, limiter_);
      if (c > 1.0 + 1e-12) {
        std::ostringstream os;
        os << "vtm: Courant number " << c << " > 1 in a sweep (velocity grew within the step); "
           << "lower cfl or the time step";
        throw Error(os.str());
      }
    }
  }
}

void VorticityTransportWake::advance(const Step& step, const Scene& scene,
                                     const VortexElements& released) {
  for (std::size_t i = 0; i < released.size(); ++i)
    grid_->deposit(released.start.col(static_cast<Eigen::Index>(i)),
                   released.end.col(static_cast<Eigen::Index>(i)), released.gamma(static_cast<Eigen::Index>(i)));
  invalidate();
  transport(step.dt, scene.external_velocity);
}

void VorticityTransportWake::add_induced_velocity(PointsIn points, PointsOut out) const {
  ensure_source();
  if (fmm_) fmm_->evaluate(points, out);
}

void VorticityTransportWake::write_output(const std::string& dir, const Scene&) const {
  // Cells with vorticity: x, y, z [m], omega [1/s] (CSV, one row per cell).
  std::ofstream f(dir + "/vtm_cells.csv");
  f << "# vtm wake cells with nonzero vorticity, h = " << grid_->h() << " m\nx,y,z,wx,wy,wz\n";
  for (const auto& b : grid_->block_list())
    for (int c = 0; c < vtm::kB3; ++c)
      if (b.vortical(c)) {
        const Vec3 p = grid_->centre(b, c);
        f << p.x() << "," << p.y() << "," << p.z() << "," << b.w[0][c] << "," << b.w[1][c] << ","
          << b.w[2][c] << "\n";
      }
}
