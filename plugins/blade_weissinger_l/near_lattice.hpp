// near_lattice.hpp — the Weissinger-L lifting line with its near-wake vortex lattice (private to
// the blade_weissinger_l plugin; used by the rotor plugin WeissingerL and the wing WeissingerWing).
//
// Concept. A lifting surface is S strips (blades, or one wing) of N spanwise panels each. Panel j
// of a strip carries a vortex ring of circulation Γ_j whose leading side is the bound vortex on
// the quarter-chord line (nodes A_j, A_j+1) and whose legs run along the chord to the trailing edge
// (T_j, T_j+1) and on into the near wake (Weissinger 1947, NACA TM 1120: bound vortex at c/4,
// flow tangency at the 3/4-chord collocation point). Every blade sub-step a new row of wake rings
// is left behind the trailing edge; row k holds the circulation the blade had k sub-steps ago.
// Between rows the spanwise sides carry the SHED vorticity Γ^(n-k) − Γ^(n-k-1) and the legs the
// TRAILED vorticity Γ_j − Γ_(j+1): the lattice is made of closed rings, so ∇·ω = 0 and Kelvin's
// theorem hold exactly (Katz & Plotkin, Low-Speed Aerodynamics, 2001, §13.10; vtm.md §3.2).
//
// Rows. lines_[0] is where the trailing edge was one sub-step ago, lines_[k] k+1 sub-steps ago,
// each convected since with the onset velocity sampled at the blade when it was shed (no
// self-induced distortion). Row 0 (trailing edge → lines_[0]) carries the current, unknown Γ
// (implicit Kutta condition); row k ≥ 1 (lines_[k-1] → lines_[k]) carries hist_[k-1]. At most
// `rows` rows are kept; the oldest is then RELEASED as a closed ring lattice (VortexElements)
// for the wake model. The end of the kept lattice is
//   * Closed: the last spanwise side −Γ_last is kept. Kept + released vorticity is then exactly
//     the total: use with wake models that take the released elements (VTM, prescribed wake).
//   * Open: the last spanwise side is dropped, the trailed legs just end. Use with wake models
//     that IGNORE released vorticity (uniform_inflow): the inflow model then stands for the far
//     wake, and a closing segment a few tens of degrees behind the blade would induce a spurious
//     upwash on it. Released elements are still emitted (closed rings), only no one uses them.
//   * SemiInfinite: the legs continue from the last line to infinity along far_direction (steady
//     wings: the classical horseshoe vortex).
//
// Non-linear section coupling. With V_i the total velocity at collocation point i (onset − surface
// motion + induced by all rings), ĉ the chord (LE→TE) and n̂ the upper normal, the section sees
//   q_i = V_i·n̂_i + Γ_i/(π c_i),  V_t = V_i·ĉ_i,  U_i = (q_i² + V_t²)^½,  α_i = atan2(q_i, V_t),
// i.e. the velocity with the 2-D self-induction of its own bound vortex at the 3/4 chord,
// −Γ/(πc) n̂, removed. (Option quarter_chord: collocation on the bound vortex, where the own
// bound segment induces nothing; its 2-D term is then added to the matrix, so that q_i is the
// velocity of all the other vorticity at c/4: Prandtl's lifting line, see LatticeOptions.)
// Thin-airfoil tangency (V_i·n̂_i = 0) is then exactly Γ = ½ U c · 2π sin α.
// For a tabulated section we require Γ_i = ½ U_i c_i C_l(α_i, M_i) by solving the Weissinger
// system with a modified right-hand side ("decambering", Mukherjee & Gopalarathnam 2006, J. Aircraft
// 43:1370; the same idea as the modified boundary condition of the reference study §2.7):
//   Σ_j n̂_i·a_ij Γ_j = Δ_i − n̂_i·V0_i,   Δ_i ← Δ_i + ω (Γ_i/(π c_i) − U_i C_l,i/(2π)),
// a_ij the velocity per unit Γ_j, V0 the known part, solved for Δ by Newton's method with the full
// Jacobian (see solve()) and step halving; the plain fixed point (one step exact in 2-D) diverges
// at the tips past stall and in reverse flow, where the 3-D coupling is strong.
// Loads per panel: F = ½ ρ U² c w (C_l ê_L + C_d ê_V), ê_V = (V_t ĉ + q n̂)/U, ê_L = (V_t n̂ − q ĉ)/U,
// with w the panel width normal to the section plane (equal to ρ U Γ w: Kutta–Joukowski).
// Segment cores: Vatistas n = 2 (rotorlab/biot_savart.hpp) with radius core [m].
#pragma once
#include <Eigen/Geometry>  // cross products (before biot_savart.hpp, which needs them)
#include <rotorlab/airfoil.hpp>
#include <rotorlab/biot_savart.hpp>
#include <rotorlab/fast_summation.hpp>
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace rotorlab::wl {

enum class Closure { Closed, Open, SemiInfinite };

/// Straight and semi-infinite vortex segments with one core radius; induces velocity.
struct SegmentSet {
  std::vector<Vec3> a, b;                   ///< finite segments a → b
  std::vector<double> g;                    ///< their Γ [m²/s]
  std::vector<Vec3> origin, direction;      ///< semi-infinite: o + t d, t ≥ 0
  std::vector<double> g_inf;
  double core = 0.0;                        ///< Vatistas core radius [m]
  void clear();
  void add(const Vec3& a, const Vec3& b, double g);
  void add_semi_infinite(const Vec3& o, const Vec3& d, double g);
  /// ADDS the induced velocity at x (3×M) into out.
  void induce(PointsIn x, PointsOut out) const;
  Vec3 induce(const Vec3& x) const;
  /// ADDS the velocity of the semi-infinite segments only.
  void induce_semi_infinite(PointsIn x, PointsOut out) const;
  /// Appends the finite segments to out (core = this core radius).
  void append_to(VortexElements& out) const;
};

/// Velocity at x of the semi-infinite vortex from o along unit d (Γ by the right-hand rule about d),
/// with the Vatistas n = 2 core rc: u = Γ/(4π) (d × r)(1 + d·r/|r|) f(h)/h², r = x − o.
Vec3 semi_infinite_velocity(const Vec3& x, const Vec3& o, const Vec3& d, double gamma, double rc);

/// Geometry of the surface at one instant: strips × (panels+1) nodes, strips × panels panels.
struct SurfacePose {
  int strips = 0, panels = 0;
  Points bound;      ///< quarter-chord nodes A (3 × strips(panels+1)) [m]
  Points trailing;   ///< trailing-edge nodes T [m]
  Points colloc;     ///< 3/4-chord collocation points at panel mid-span (3 × strips·panels) [m]
  Points chord_dir;  ///< unit chord direction LE → TE per panel
  Points normal;     ///< unit upper (suction-side) normal per panel
  Points motion;     ///< velocity of the surface at the collocation points [m/s]
  Eigen::VectorXd chord, width;  ///< chord [m]; panel width normal to the section plane [m]
  int nodes() const { return strips * (panels + 1); }
  int count() const { return strips * panels; }
  int node(int strip, int j) const { return strip * (panels + 1) + j; }
};

/// Section coefficients for panel p at (α, M); may hold per-panel state (dynamic stall).
using SectionFunction = std::function<AirfoilCoefficients(int panel, double alpha, double mach)>;

struct LatticeOptions {
  int rows = 1;                       ///< wake rows kept (≥ 1, row 0 included)
  Closure closure = Closure::Closed;
  Vec3 far_direction = Vec3::UnitX(); ///< SemiInfinite legs
  double core = 0.0;                  ///< segment core radius [m]
  int max_iterations = 100;
  double tolerance = 1e-6;            ///< on max|Γ − ½UcC_l| / max(max|Γ|, ε)
  double relaxation = 1.0;            ///< initial ω
  bool convect = true;                ///< wake lines move with the onset they were shed in
  /// Collocation on the bound vortex (c/4) instead of 3/4 c: Prandtl's lifting line. The own
  /// bound vortex then induces nothing at its point, so its 2-D value at 3/4 c, −Γ/(πc) n̂, is
  /// added to the influence matrix: the section still obeys Γ = ½ U c C_l(α), with α from the
  /// velocity of the trailed and shed vorticity at the quarter chord (the discrete Prandtl
  /// lifting line, e.g. Phillips & Snyder 2000, J. Aircraft 37:662). Callers place
  /// SurfacePose::colloc accordingly (colloc_fraction()).
  bool quarter_chord = false;
};

/// Chordwise distance of the collocation point behind the bound vortex, over the chord: 1/2
/// (3/4-chord tangency) or 0 (LatticeOptions::quarter_chord).
inline double colloc_fraction(bool quarter_chord) { return quarter_chord ? 0.0 : 0.5; }

/// Per-panel results of one solve.
struct SectionState {
  Eigen::VectorXd gamma, alpha, mach, speed, cl, cd, cm;  ///< Γ [m²/s], α [rad], M, U [m/s]
  Points force;      ///< [N], global
  Points air;        ///< air velocity at the collocation point (onset + induced, 2-D self term
                     ///< removed), global [m/s]
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
};

class NearLattice {
 public:
  explicit NearLattice(LatticeOptions o = {}) : opt_(o) {}
  const LatticeOptions& options() const { return opt_; }
  /// Sets the pose for the next solve. On the first call first_line is where the trailing edge
  /// was one step earlier (row 0's far side). With new_step the previous solution is shed: lines
  /// are convected by dt, the old trailing edge becomes lines_[0], surplus rows are released.
  void set_pose(const SurfacePose& pose, double dt, bool new_step, const Points& first_line);
  const SurfacePose& pose() const { return pose_; }
  /// Solves Γ for the external onset (3 × count, at the collocation points).
  const SectionState& solve(PointsIn onset, const SectionFunction& section, double density,
                            double speed_of_sound);
  const SectionState& state() const { return st_; }
  /// Appends the released rows since the last call and forgets them.
  void release(VortexElements& out);
  /// ADDS the velocity of the bound vortices and the kept lattice (last solution). Many points ×
  /// many segments (a wake grid) go through the kernel's fast summation (rotorlab/fast_summation.hpp,
  /// relative L2 tolerance kFastTolerance, exact segment kernels in its near field); the rest, and
  /// the semi-infinite legs, through the direct sum.
  void add_induced_velocity(PointsIn points, PointsOut out) const;
  /// Point × segment count from which add_induced_velocity uses the fast summation.
  static constexpr double kFastWork = 2e6;
  static constexpr double kFastTolerance = 1e-5;
  int rows_kept() const { return static_cast<int>(lines_.size()); }
  const SegmentSet& segments() const { return all_; }
  /// Checkpoint: pose, wake rows and their strengths and velocities, the last solve (sections,
  /// decambering, segments); the fast-summation tree is rebuilt when next needed.
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);

 private:
  /// Appends a lattice over consecutive node lines with signed row strengths g[k] (between
  /// lines[k] and lines[k+1]); lead: first spanwise side; end: closure at the last line.
  void build(const std::vector<const Points*>& lines, const std::vector<const Eigen::VectorXd*>& g,
             bool lead, Closure end, SegmentSet& out) const;
  void release_oldest();
  template <class A, class S>
  static void state_io(A& a, S& s);

  LatticeOptions opt_;
  SurfacePose pose_;
  Eigen::VectorXd sigma_;            ///< ±1: orientation of bound segment A_j→A_j+1 vs n̂ × ĉ
  std::deque<Points> lines_, vel_;   ///< wake node lines and their convection velocities
  std::deque<Eigen::VectorXd> hist_; ///< signed strengths σΓ of rows 1..
  Points node_onset_;                ///< onset interpolated at the trailing-edge nodes (last solve)
  Eigen::VectorXd delta_;            ///< decambering normal velocity (warm start)
  SectionState st_;
  SegmentSet all_;                   ///< bound + kept lattice for add_induced_velocity
  mutable std::mutex fast_mutex_;    ///< guards the lazy build of fast_
  mutable std::unique_ptr<FastBiotSavart> fast_;  ///< over all_'s finite segments (reset per solve)
  VortexElements released_;
  bool solved_ = false;
};

/// Spanwise node distribution on [0, 1]: "uniform", "cosine" (refined at both ends) or
/// "tip_cosine" (half-cosine refined at 1).
std::vector<double> spanwise_nodes(int panels, const std::string& spacing);

}  // namespace rotorlab::wl
