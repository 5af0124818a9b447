// vtm_wake.cpp — the VTM wake model: parameters, velocity, sub-cycled transport, release, output.
#include "vtm_wake.hpp"

#include <rotorlab/error.hpp>
#include <rotorlab/output_file.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

using namespace rotorlab;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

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
  s.optional<std::string>("transport_form", "advective",
                          "flux: curl(u x omega) in flux form, Sigma omega h^3 exact, stretching and tilting "
                          "as fluxes; advective: every component advected by WAF, then (omega . grad) u "
                          "added by central differences (Sigma omega h^3 changes by what the ledger counts "
                          "as stretched; docs/vtm.md)")
      .one_of({"flux", "advective"});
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
  s.optional<int>("levels", 1, "Number of nested grid levels; the cell size doubles from one to the "
                  "next with distance from the rotors (1: one level at cell_size)").range(1, 10);
  s.optional<double>("level_radius", 1.25, "Radius of each rotor's finest region in its own radii; "
                     "each coarser level doubles it", "-").range(0.5, 100.0);
  s.optional<double>("cells_per_rotor_radius", 0.0, "Every rotor gets a finest level with at least this "
                     "many cells per its own radius (0: all at the reference cell size)", "-").range(0.0, 512.0);
  s.optional<double>("max_distance_radii", 8.0, "Vorticity farther than this many radii from the "
                     "reference point is deleted (one grid level)", "-").range(0.5, 1000.0);
  s.optional<double>("flush", 1e-8, "Cells below this fraction of max|omega| are set to zero (the "
                     "numerical tails of the transport; counted as deleted)", "-").range(0.0, 1e-3);
  s.optional<int>("max_cells", 4000000, "Stop with an error if the grid grows beyond this").min(512);
  // 1e-3: the Caradonna–Tung VTM case gives C_T 0.004525990 against 0.004525980 at 1e-4 (2e-6
  // relative, far below the grid's few per cent) in 14 % less time (docs/vtm.md).
  s.optional<double>("fast_tolerance", 1e-3, "Relative tolerance of the fast Biot-Savart summation", "-")
      .range(1e-10, 0.1);
  s.optional<bool>("write_cells_csv", false, "Also write wake/vtm_cells.csv (x, y, z, omega, h of every "
                   "vortical cell) at the end, for tools/plot_vtm.py and tools/vtm_tip_vortex.py");
  return s;
}

VorticityTransportWake::VorticityTransportWake(const Params& p, const Services& s)
    : params_(p),
      services_(&s),
      h_(p.get<double>("cell_size")),
      cells_per_radius_(p.get<double>("cells_per_radius")),
      core_factor_(p.get<double>("core_factor")),
      cfl_(p.get<double>("cfl")),
      eps_on_(p.get<double>("activation")),
      eps_off_(p.get<double>("deletion")),
      max_distance_r_(p.get<double>("max_distance_radii")),
      tolerance_(p.get<double>("fast_tolerance")),
      max_cells_(p.get<int>("max_cells")),
      nlevels_(p.get<int>("levels")),
      level_radius_(p.get<double>("level_radius")),
      cells_per_rotor_radius_(p.get<double>("cells_per_rotor_radius")),
      limiter_(vtm::limiter_from(p.get<std::string>("limiter"))),
      deposition_(p.get<std::string>("deposition") == "cell" ? vtm::Deposition::Cell
                                                            : vtm::Deposition::AreaWeighted),
      flush_(p.get<double>("flush")) {
  if (flush_ > eps_off_ && eps_off_ > 0.0) p.fail("flush", "must not exceed deletion (" + std::to_string(eps_off_) + ")");
  if (eps_off_ > eps_on_) p.fail("deletion", "must not exceed activation (" + std::to_string(eps_on_) + ")");
  write_cells_csv_ = p.get<bool>("write_cells_csv");
  advective_ = p.get<std::string>("transport_form") == "advective";
}

double VorticityTransportWake::core() const { return core_factor_ * levels_.front().grid->h(); }

void VorticityTransportWake::initialize(const Scene& scene) {
  const double R = scene.basis.radius;
  double h_ref = h_ > 0.0 ? h_ : R / cells_per_radius_;
  centre_ = scene.reference_point;
  max_distance_ = max_distance_r_ * R;
  // Each rotor's cell size: the reference one, or R_c / cells_per_rotor_radius where that is finer;
  // the finest level is the finest of them, and rotor c sits k_c levels above it.
  std::vector<int> finer(scene.rotors.size(), 0);
  int kmax = 0;
  for (std::size_t i = 0; i < scene.rotors.size(); ++i) {
    const RotorSetup* su = scene.rotors[i].setup;
    if (!su || cells_per_rotor_radius_ <= 0.0) continue;
    const double want = su->radius / cells_per_rotor_radius_;
    if (want < h_ref) finer[i] = static_cast<int>(std::ceil(std::log2(h_ref / want) - 1e-12));
    kmax = std::max(kmax, finer[i]);
  }
  if (kmax >= nlevels_) {
    std::ostringstream os;
    os << "vtm: cells_per_rotor_radius = " << cells_per_rotor_radius_ << " needs " << kmax + 1
       << " nested levels below the reference cell size " << h_ref << " m; set levels >= " << kmax + 1;
    params_.fail("levels", os.str());
  }
  const double h0 = h_ref / std::ldexp(1.0, kmax);
  regions_.clear();
  if (nlevels_ > 1)
    for (std::size_t i = 0; i < scene.rotors.size(); ++i)
      if (const RotorSetup* su = scene.rotors[i].setup)
        regions_.push_back({su->hub, level_radius_ * su->radius, kmax - finer[i]});
  interior_ = scene.bodies.empty() ? InteriorTest() : scene.body_interior;
  classified_ = nlevels_ > 1 || static_cast<bool>(interior_);
  levels_.clear();
  // Cell faces through the reference point, so that a symmetric configuration stays symmetric;
  // every level shares that origin, so its faces are also faces of each finer level.
  for (int l = 0; l < nlevels_; ++l) {
    Level lv;
    lv.grid = std::make_unique<vtm::Grid>(std::ldexp(h0, l), centre_);
    lv.grid->set_deposition(deposition_);
    if (classified_) lv.grid->set_classifier([this, l](const Vec3& x) { return classify(l, x); });
    levels_.push_back(std::move(lv));
  }
  invalidate();
}

int VorticityTransportWake::desired_level(const Vec3& y) const {
  int d = nlevels_ - 1;
  for (const Region& r : regions_) {
    const double dist = (y - r.centre).norm();
    const int k = dist <= r.radius ? 0 : static_cast<int>(std::ceil(std::log2(dist / r.radius)));
    d = std::min(d, r.level + k);
  }
  return d;
}

std::int8_t VorticityTransportWake::classify(int level, const Vec3& x) const {
  // Descend the octree of levels from the top: a level-L cell is refined where the level wanted at
  // its centre is finer than L.
  for (int L = nlevels_ - 1;; --L) {
    const Vec3 y = levels_[static_cast<std::size_t>(L)].grid->centre_containing(x);
    const bool refined = L > 0 && desired_level(y) < L;
    if (L == level) {
      if (refined) return vtm::kRefined;
      if (interior_) {
        std::vector<char> in(1, 0);
        interior_(x, in);
        if (in[0]) return vtm::kInterior;
      }
      return 0;
    }
    if (!refined) return static_cast<std::int8_t>(L - level);
  }
}

int VorticityTransportWake::owner(const Vec3& x) const {
  for (int L = nlevels_ - 1; L > 0; --L)
    if (desired_level(levels_[static_cast<std::size_t>(L)].grid->centre_containing(x)) >= L) return L;
  return 0;
}

Vec3 VorticityTransportWake::total() const {
  Vec3 t = Vec3::Zero();
  for (const Level& lv : levels_) t += lv.grid->total();
  return t;
}

void VorticityTransportWake::prolong(int level, const Vec3& parent, const Vec3& strength) {
  // The 8 level-`level` cells of a refined level-(level+1) cell get an equal share of its Σ ω h³;
  // a share whose cell is itself refined goes one level down.
  vtm::Grid& g = *levels_[static_cast<std::size_t>(level)].grid;
  const double q = 0.5 * g.h(), inv_vol = 1.0 / (g.h() * g.h() * g.h());
  const Vec3 share = strength / 8.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x = parent + q * Vec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
    if (level > 0 && classify(level, x) == vtm::kRefined) prolong(level - 1, x, share);
    else g.add(x, share * inv_vol);
  }
}

void VorticityTransportWake::transfer() {
  if (!classified_) return;
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    vtm::Grid& g = *levels_[l].grid;
    const double vol = g.h() * g.h() * g.h();
    for (auto& b : g.block_list()) {
      if (b.all_owned) continue;
      for (int c = 0; c < vtm::kB3; ++c) {
        const std::int8_t code = b.own[c];
        if (code == 0 || !b.vortical(c)) continue;
        const Vec3 x = g.centre(b, c);
        const Vec3 strength = vol * Vec3(b.w[0][c], b.w[1][c], b.w[2][c]);
        for (int d = 0; d < 3; ++d) b.w[d][c] = 0.0;
        if (code == vtm::kInterior) {  // inside a body: removed
          clipped_ += strength;
          clipped_abs_ += strength.norm();
        } else if (code > 0) {  // restriction: into the coarser cell that contains this one
          vtm::Grid& m = *levels_[l + static_cast<std::size_t>(code)].grid;
          m.add(x, strength / (m.h() * m.h() * m.h()));
        } else {
          prolong(static_cast<int>(l) - 1, x, strength);
        }
      }
    }
  }
  invalidate();
}

Vec3 VorticityTransportWake::outflow() const {
  Vec3 o = Vec3::Zero();
  for (const Level& lv : levels_) o += lv.grid->outflow();
  return o;
}

double VorticityTransportWake::outflow_abs() const {
  double o = 0.0;
  for (const Level& lv : levels_) o += lv.grid->outflow_abs();
  return o;
}

Vec3 VorticityTransportWake::adapt_all() {
  const double t0 = now();
  double g = 0.0;
  for (Level& lv : levels_) g = std::max(g, lv.grid->update_max());
  Vec3 del = Vec3::Zero();
  if (flush_ > 0.0 && g > 0.0) {
    // The transport's numerical tails: far below every physical scale (measured on the ABC rotor
    // after 32 revolutions: 62 % of the vortical cells below 1e-8 max|ω| held 1.3e-7 of Σ|ω|h³),
    // but each would be a source and give its neighbours velocity targets.
    const double lim2 = flush_ * flush_ * g * g;
    for (Level& lv : levels_) {
      const double vol = std::pow(lv.grid->h(), 3);
      for (auto& b : lv.grid->block_list())
        for (int c = 0; c < vtm::kB3; ++c) {
          const double w2 = b.w[0][c] * b.w[0][c] + b.w[1][c] * b.w[1][c] + b.w[2][c] * b.w[2][c];
          if (w2 == 0.0 || w2 >= lim2) continue;
          for (int d = 0; d < 3; ++d) {
            del(d) += vol * b.w[d][c];
            b.w[d][c] = 0.0;
          }
          flushed_abs_ += vol * std::sqrt(w2);
        }
    }
  }
  for (Level& lv : levels_) del += lv.grid->adapt(eps_on_, eps_off_, centre_, max_distance_, g, &deleted_abs_);
  invalidate();
  time_adapt_ += now() - t0;
  return del;
}

void VorticityTransportWake::velocity_at_cells(const ExternalVelocity& external, bool new_step,
                                               const std::vector<char>& stepping) {
  // Targets of all stepping levels in one list, so that the cells' own velocity is one evaluation.
  Points x(3, 0), u(3, 0);
  std::vector<std::size_t> offset(levels_.size() + 1, 0);
  std::vector<std::vector<Eigen::Index>> level_targets(levels_.size()), level_todo(levels_.size());
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    offset[l + 1] = offset[l];
    if (!stepping[l]) continue;
    Level& lv = levels_[l];
    auto& blocks = lv.grid->block_list();
    const std::size_t nb = blocks.size();
    // Cells whose velocity can matter. A face flux is zero unless one of its two cells carries
    // vorticity (WAF: ½a(q0 + q1) − ½ sgn(c) a A (q1 − q0) = 0 for q0 = q1 = 0; the tilting part is
    // weighted by the cells' ω), and it uses the velocity of those two cells only. A sweep moves
    // vorticity at most one cell, so over the X, Y, Z sweeps of a sub-cycle u is needed only on the
    // vortical cells dilated by one cell in each direction (the 3×3×3 neighbourhood). Elsewhere u is
    // set to 0, which changes no flux.
    std::vector<char> need(nb * vtm::kB3, 0);
    constexpr int E = vtm::kB + 2;  // block with a one-cell halo
    std::vector<char> halo(E * E * E);
    for (std::size_t b = 0; b < nb; ++b) {
      std::fill(halo.begin(), halo.end(), 0);
      bool any = false;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nbr = blocks[b].nb[(dx + 1) + 3 * (dy + 1) + 9 * (dz + 1)];
            if (nbr < 0) continue;
            const vtm::Block& B = blocks[static_cast<std::size_t>(nbr)];
            // The cells of this neighbour that fall in the halo: i in [lo, hi) of the neighbour.
            const auto lo = [](int d) { return d < 0 ? vtm::kB - 1 : 0; };
            const auto hi = [](int d) { return d > 0 ? 1 : vtm::kB; };
            for (int k = lo(dz); k < hi(dz); ++k)
              for (int j = lo(dy); j < hi(dy); ++j)
                for (int i = lo(dx); i < hi(dx); ++i)
                  if (B.vortical(i + vtm::kB * j + vtm::kB * vtm::kB * k)) {
                    halo[(i + dx * vtm::kB + 1) + E * (j + dy * vtm::kB + 1) + E * E * (k + dz * vtm::kB + 1)] = 1;
                    any = true;
                  }
          }
      if (!any) continue;
      char* nd = need.data() + b * vtm::kB3;
      for (int k = 0; k < vtm::kB; ++k)
        for (int j = 0; j < vtm::kB; ++j)
          for (int i = 0; i < vtm::kB; ++i) {
            bool v = false;
            for (int c = 0; c < 27 && !v; ++c)
              v = halo[(i + 1 + c % 3 - 1) + E * (j + 1 + (c / 3) % 3 - 1) + E * E * (k + 1 + c / 9 - 1)];
            nd[i + vtm::kB * j + vtm::kB * vtm::kB * k] = v;
          }
    }
    // The external part (blades, bodies, freestream) is evaluated once per wake step, at the blades'
    // position of the step's end, and kept for the sub-cycles (the blades do not move between
    // sub-cycles in the kernel's data flow); cells that become needed later get it then.
    std::unordered_map<std::uint64_t, int> old;
    if (!new_step)
      for (std::size_t b = 0; b < lv.ext_keys.size(); ++b) old[lv.ext_keys[b]] = static_cast<int>(b);
    std::vector<std::uint64_t> keys(nb);
    Points ext_new = Points::Zero(3, static_cast<Eigen::Index>(nb * vtm::kB3));
    std::vector<char> valid(nb * vtm::kB3, 0);
    std::vector<Eigen::Index>& todo = level_todo[l];
    std::vector<Eigen::Index>& targets = level_targets[l];
    for (std::size_t b = 0; b < nb; ++b) {
      keys[b] = vtm::Grid::key(blocks[b]);
      const auto it = old.find(keys[b]);
      for (int c = 0; c < vtm::kB3; ++c) {
        const std::size_t k = b * vtm::kB3 + c;
        if (it != old.end()) {
          const std::size_t ko = static_cast<std::size_t>(it->second) * vtm::kB3 + c;
          if (lv.ext_valid[ko]) {
            ext_new.col(static_cast<Eigen::Index>(k)) = lv.ext.col(static_cast<Eigen::Index>(ko));
            valid[k] = 1;
          }
        }
        if (!need[k]) continue;
        targets.push_back(static_cast<Eigen::Index>(k));
        if (!valid[k]) todo.push_back(static_cast<Eigen::Index>(k));
      }
    }
    lv.ext.swap(ext_new);
    lv.ext_keys.swap(keys);
    lv.ext_valid.swap(valid);
    offset[l + 1] = offset[l] + targets.size();
  }
  // The external part at the cells that lack it, all levels in one evaluation (so that each
  // surface's and body's fast summation builds one target tree).
  std::size_t ntodo = 0;
  for (const auto& t : level_todo) ntodo += t.size();
  if (ntodo > 0) {
    Points xm(3, static_cast<Eigen::Index>(ntodo));
    Eigen::Index q = 0;
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      const auto& blocks = levels_[l].grid->block_list();
      for (const Eigen::Index k : level_todo[l])
        xm.col(q++) = levels_[l].grid->centre(blocks[static_cast<std::size_t>(k) / vtm::kB3], static_cast<int>(k % vtm::kB3));
    }
    Points um = Points::Zero(3, xm.cols());
    const double t0 = now();
    if (external) external(xm, um);
    time_external_ += now() - t0;
    q = 0;
    for (std::size_t l = 0; l < levels_.size(); ++l)
      for (const Eigen::Index k : level_todo[l]) {
        levels_[l].ext.col(k) = um.col(q++);
        levels_[l].ext_valid[static_cast<std::size_t>(k)] = 1;
      }
  }
  // Own induced velocity at the needed cells of every stepping level.
  x.resize(3, static_cast<Eigen::Index>(offset.back()));
  u.resize(3, x.cols());
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const auto& blocks = levels_[l].grid->block_list();
    for (std::size_t q = 0; q < level_targets[l].size(); ++q) {
      const Eigen::Index k = level_targets[l][q], o = static_cast<Eigen::Index>(offset[l] + q);
      x.col(o) = levels_[l].grid->centre(blocks[static_cast<std::size_t>(k) / vtm::kB3], static_cast<int>(k % vtm::kB3));
      u.col(o) = levels_[l].ext.col(k);
    }
  }
  const double t0 = now();
  ensure_source();
  if (fmm_ && x.cols() > 0) fmm_->evaluate(x, u);
  time_own_ += now() - t0;
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    if (!stepping[l]) continue;
    auto& blocks = levels_[l].grid->block_list();
    for (auto& blk : blocks)
      for (int d = 0; d < 3; ++d) blk.u[d].fill(0.0);
    for (std::size_t q = 0; q < level_targets[l].size(); ++q) {
      const Eigen::Index k = level_targets[l][q];
      auto& blk = blocks[static_cast<std::size_t>(k) / vtm::kB3];
      const int c = static_cast<int>(k % vtm::kB3);
      for (int d = 0; d < 3; ++d) blk.u[d][c] = u(d, static_cast<Eigen::Index>(offset[l] + q));
    }
  }
}

void VorticityTransportWake::ensure_source() const {
  const std::lock_guard<std::mutex> lock(fmm_mutex_);
  if (fmm_current_) return;
  fmm_current_ = true;
  BiotSavartSources src;
  std::size_t n = 0;
  for (const Level& lv : levels_)
    for (const auto& b : lv.grid->block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        if (b.vortical(c)) ++n;
  src.particle_position.resize(3, static_cast<Eigen::Index>(n));
  src.particle_strength.resize(3, static_cast<Eigen::Index>(n));
  src.particle_core.resize(static_cast<Eigen::Index>(n));
  Eigen::Index k = 0;
  for (const Level& lv : levels_) {
    const double h = lv.grid->h(), vol = h * h * h, delta = core_factor_ * h;
    for (const auto& b : lv.grid->block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        if (b.vortical(c)) {
          src.particle_position.col(k) = lv.grid->centre(b, c);
          src.particle_strength.col(k) = vol * Vec3(b.w[0][c], b.w[1][c], b.w[2][c]);
          src.particle_core(k) = delta;
          ++k;
        }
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
  std::size_t nblocks = 0, ncells = 0;
  for (const Level& lv : levels_) {
    nblocks += lv.grid->blocks();
  }
  if (nblocks == 0) return;
  deleted_ += adapt_all();
  for (const Level& lv : levels_) ncells += lv.grid->cells();
  if (static_cast<long>(ncells) > max_cells_) {
    std::ostringstream os;
    os << "vtm: the wake grid has " << ncells << " cells, more than max_cells = " << max_cells_
       << "; raise max_cells, coarsen cells_per_radius or lower max_distance_radii";
    throw Error(os.str());
  }
  const std::size_t L = levels_.size();
  velocity_at_cells(external, true, std::vector<char>(L, 1));
  // Sub-cycles: level l needs n_l sweeps of dt/n_l to keep its Courant number ≤ cfl; the wake step
  // is cut into n = max n_l sub-cycles, and level l sweeps at n_l of them (evenly spread, the first
  // at the start), each time with the velocity of that sub-cycle's start.
  int n = 1;
  for (Level& lv : levels_) {
    const double umax = lv.grid->max_speed();
    if (!std::isfinite(umax))
      throw Error("vtm: non-finite velocity in the wake grid (run diverged); the files written so far are kept");
    lv.subcycles = std::max(1, static_cast<int>(std::ceil(umax * dt / (cfl_ * lv.grid->h()))));
    n = std::max(n, lv.subcycles);
  }
  last_subcycles_ = n;
  const auto starts_at = [n](int nl, int k) {  // does a level with nl sub-steps start one at k?
    for (int j = 0; j < nl; ++j)
      if (static_cast<long>(j) * n / nl == k) return true;
    return false;
  };
  const bool forward_all = (sweeps_++ % 2) == 0;
  std::vector<long> level_sweeps(L, 0);
  for (int k = 0; k < n; ++k) {
    std::vector<char> stepping(L, 0);
    for (std::size_t l = 0; l < L; ++l) stepping[l] = starts_at(levels_[l].subcycles, k);
    if (k > 0) {
      deleted_ += adapt_all();
      velocity_at_cells(external, false, stepping);
    }
    invalidate();
    for (std::size_t l = 0; l < L; ++l) {
      if (!stepping[l]) continue;
      const bool forward = L == 1 ? (k == 0 ? forward_all : (sweeps_++ % 2) == 0)
                                  : ((level_sweeps[l]++ + (forward_all ? 0 : 1)) % 2) == 0;
      double sub = dt / levels_[l].subcycles;
      // The sub-cycles were sized on the velocity at the step's start. Where the velocity has grown
      // since (k > 0) so far that this sub-cycle's Courant number would pass 1, its sweeps are
      // split into m equal parts with the same velocity, each at Courant ≤ cfl (still conservative).
      int m = 1;
      if (k > 0) {
        const double c0 = levels_[l].grid->max_speed() * sub / levels_[l].grid->h();
        if (c0 > 1.0) {
          m = static_cast<int>(std::ceil(c0 / cfl_));
          ++split_sweeps_;
        }
      }
      sub /= m;
      const double t0 = now();
      for (int part = 0; part < m; ++part) {
        for (int s = 0; s < 3; ++s) {
          const double c = levels_[l].grid->sweep(forward ? s : 2 - s, sub, limiter_, !advective_);
          if (c > 1.0 + 1e-12) {
            std::ostringstream os;
            os << "vtm: Courant number " << c << " > 1 in a sweep (velocity grew within the step); "
               << "lower cfl or the time step";
            throw Error(os.str());
          }
        }
        if (advective_) stretched_ += levels_[l].grid->stretch(sub);
      }
      time_sweep_ += now() - t0;
    }
    const double t1 = now();
    transfer();
    time_adapt_ += now() - t1;
  }
}

void VorticityTransportWake::advance(const Step& step, const Scene& scene,
                                     const VortexElements& released) {
  // Each segment goes to the level that owns its midpoint; pieces that fall in cells that level
  // does not own are then moved to their owners (transfer), so Σ ω h³ = Σ Γ ℓ on all levels.
  for (std::size_t i = 0; i < released.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const Vec3 a = released.start.col(j), b = released.end.col(j);
    levels_[static_cast<std::size_t>(owner(0.5 * (a + b)))].grid->deposit(a, b, released.gamma(j));
    deposited_ += released.gamma(j) * (b - a);
    deposited_abs_ += std::abs(released.gamma(j)) * (b - a).norm();
  }
  transfer();
  invalidate();
  transport(step.dt, scene.external_velocity);
}

void VorticityTransportWake::add_induced_velocity(PointsIn points, PointsOut out) const {
  ensure_source();
  if (fmm_) fmm_->evaluate(points, out);
}

void VorticityTransportWake::write_output(const std::string& dir, const Scene&) const {
  if (!write_cells_csv_) return;
  // Cells with vorticity: x, y, z [m], omega [1/s], cell size h [m] (CSV, one row per cell).
  std::ostringstream f;
  f << "x,y,z,wx,wy,wz,h\n";
  for (const Level& lv : levels_)
    for (const auto& b : lv.grid->block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        if (b.vortical(c)) {
          const Vec3 p = lv.grid->centre(b, c);
          f << p.x() << "," << p.y() << "," << p.z() << "," << b.w[0][c] << "," << b.w[1][c] << ","
            << b.w[2][c] << "," << lv.grid->h() << "\n";
        }
  write_file_atomic(dir + "/vtm_cells.csv", f.str());
}

bool VorticityTransportWake::snapshot(const Scene&, VtkDataset& out) const {
  // Every vortical cell as a hexahedron; cells of one level share their corner points (keyed by
  // the corner's position in units of h/2, distinct for distinct corners of a level's lattice).
  // Float32 in the file (a field to look at): half the bytes of Float64 for points and arrays.
  out = VtkDataset(VtkDataset::Kind::kUnstructuredGrid, VtkDataset::Precision::kFloat32);
  struct Key {
    long l, i, j, k;
    bool operator==(const Key& o) const { return l == o.l && i == o.i && j == o.j && k == o.k; }
  };
  struct Hash {
    std::size_t operator()(const Key& q) const {
      return std::hash<long>()(((q.i * 73856093L) ^ (q.j * 19349663L) ^ (q.k * 83492791L)) + q.l);
    }
  };
  std::unordered_map<Key, std::int64_t, Hash> corners;
  std::vector<double> w, wmag, level, size;
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const vtm::Grid& g = *levels_[l].grid;
    const double h = g.h();
    for (const auto& b : g.block_list())
      for (int c = 0; c < vtm::kB3; ++c) {
        if (!b.vortical(c)) continue;
        const Vec3 x0 = g.centre(b, c) - Vec3::Constant(0.5 * h);
        std::vector<std::int64_t> ids;
        static const int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        for (const auto& o : kCorner) {
          const Vec3 p = x0 + h * Vec3(o[0], o[1], o[2]);
          const Key key{static_cast<long>(l), std::lround(2.0 * p.x() / h), std::lround(2.0 * p.y() / h),
                        std::lround(2.0 * p.z() / h)};
          auto [it, fresh] = corners.try_emplace(key, 0);
          if (fresh) it->second = out.add_point(p);
          ids.push_back(it->second);
        }
        out.add_cell(VtkCellType::kHexahedron, ids);
        const Vec3 wc(b.w[0][c], b.w[1][c], b.w[2][c]);
        w.insert(w.end(), {wc.x(), wc.y(), wc.z()});
        wmag.push_back(wc.norm());
        level.push_back(static_cast<double>(l));
        size.push_back(h);
      }
  }
  out.add_cell_array("vorticity", 3, std::move(w));
  out.add_cell_array("vorticity_magnitude", 1, std::move(wmag));
  out.add_cell_array("level", 1, std::move(level));
  out.add_cell_array("cell_size", 1, std::move(size));
  return true;
}

void VorticityTransportWake::diagnostics(WakeDiagnostics& out) const {
  out.emplace_back("levels", static_cast<double>(levels_.size()));
  double abs_sum = 0.0;
  long cells = 0, vortical = 0;
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const vtm::Grid& g = *levels_[l].grid;
    const double vol = g.h() * g.h() * g.h();
    long v = 0;
    for (const auto& b : g.block_list())
      for (int c = 0; c < vtm::kB3; ++c)
        if (b.vortical(c)) {
          ++v;
          abs_sum += vol * Vec3(b.w[0][c], b.w[1][c], b.w[2][c]).norm();
        }
    const std::string k = "level" + std::to_string(l) + "_";
    out.emplace_back(k + "cell_size_m", g.h());
    const vtm::Grid::Production P = g.production();  // where Σ|ω|h³ changes (vtm_grid.hpp)
    out.emplace_back(k + "stretching_m3_s2", P.stretching);
    out.emplace_back(k + "divergence_term_m3_s2", P.divergence);
    out.emplace_back(k + "compression_m3_s2", P.compression);
    out.emplace_back(k + "interior_abs_m3_s", P.abs);
    out.emplace_back(k + "divergence_abs_m3_s", P.divergence_abs);
    out.emplace_back(k + "cells", static_cast<double>(g.cells()));
    out.emplace_back(k + "vortical_cells", static_cast<double>(v));
    cells += static_cast<long>(g.cells());
    vortical += v;
  }
  out.emplace_back("cells", static_cast<double>(cells));
  out.emplace_back("vortical_cells", static_cast<double>(vortical));
  out.emplace_back("vorticity_abs_m3_s", abs_sum);            // Σ |ω| h³ kept
  out.emplace_back("deleted_far_m3_s", deleted_.norm());       // |Σ ω h³| deleted beyond max_distance or quiet
  out.emplace_back("deleted_far_abs_m3_s", deleted_abs_);      // Σ |ω| h³ of the same (no cancellation)
  out.emplace_back("removed_in_bodies_m3_s", clipped_abs_);   // Σ |ω| h³ removed inside bodies
  out.emplace_back("flushed_abs_m3_s", flushed_abs_);          // Σ |ω| h³ set to zero below flush · max|ω|
  out.emplace_back("outflow_m3_s", outflow().norm());           // |Σ ω h³| out through the grid's open faces
  out.emplace_back("outflow_abs_m3_s", outflow_abs());          // Σ over faces of |Σ ω h³| through each
  out.emplace_back("deposited_abs_m3_s", deposited_abs_);       // Σ |Γ| |ℓ| of every element taken in
  out.emplace_back("stretched_m3_s", stretched_.norm());          // |Σ ω h³| added by stretch() (advective form)
  out.emplace_back("ledger_residual_m3_s", ledger_residual().norm());  // |in + stretched − held − deleted − removed − out|
  out.emplace_back("last_subcycles", static_cast<double>(last_subcycles_));
  out.emplace_back("split_sweeps", static_cast<double>(split_sweeps_));  // sub-cycles split (velocity grew)
  // Wall time of advance's parts over the run [s].
  out.emplace_back("time_external_velocity_s", time_external_);  // blades and bodies at the cells
  out.emplace_back("time_cell_velocity_s", time_own_);           // the cells' own FMM
  out.emplace_back("time_sweeps_s", time_sweep_);
  out.emplace_back("time_adapt_transfer_s", time_adapt_);
}

// State: every level's cells and sub-cycles, and the vorticity deleted, clipped and flushed so
// far (with the counters and timers of the diagnostics); the cells' fast summation is rebuilt
// from ω when next needed, the external velocity at the cells is evaluated afresh each step.
template <class A, class S>
void VorticityTransportWake::state_io(A& a, S& s) {
  io_count(a, "levels", s.levels_.size());
  for (auto& lv : s.levels_) {
    a.begin("level");
    io(a, "subcycles", lv.subcycles);
    a.end();
  }
  io(a, "deleted", s.deleted_);
  io(a, "deleted_abs", s.deleted_abs_);
  io(a, "clipped", s.clipped_);
  io(a, "clipped_abs", s.clipped_abs_);
  io(a, "deposited", s.deposited_);
  io(a, "deposited_abs", s.deposited_abs_);
  io(a, "stretched", s.stretched_);
  io(a, "flushed_abs", s.flushed_abs_);
  io(a, "time_external", s.time_external_);
  io(a, "time_own", s.time_own_);
  io(a, "time_sweep", s.time_sweep_);
  io(a, "time_adapt", s.time_adapt_);
  io(a, "sweeps", s.sweeps_);
  io(a, "last_subcycles", s.last_subcycles_);
  io(a, "split_sweeps", s.split_sweeps_);
}

void VorticityTransportWake::save_state(StateWriter& out) const {
  state_io(out, *this);
  for (const Level& lv : levels_) lv.grid->save_state(out);
}

void VorticityTransportWake::load_state(StateReader& in) {
  state_io(in, *this);
  for (Level& lv : levels_) lv.grid->load_state(in);
  invalidate();
}
