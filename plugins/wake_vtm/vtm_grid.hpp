// vtm_grid.hpp — the sparse Cartesian vorticity grid of the VTM plugin (plugin-private).
//
// Cells of size h hold cell-average vorticity ω [1/s]; they exist only in 8³ blocks kept in a hash
// map (Brown & Line 2005: cells only where there is vorticity, no outer boundary). The update is the
// inviscid vorticity equation in conservative ("induction") form, ∂ω/∂t = ∇ × (u × ω):
//   ∂_t ω_i + ∂_j (u_j ω_i − ω_j u_i) = 0   (shared/design/vtm.md §2.2),
// split into three one-dimensional sweeps. A sweep along x leaves ω_x unchanged and updates ω_y, ω_z
// with the face flux F = u_x ω_· − ω_x u_·: the advective part u_x ω_· by WAF (vtm_operator.hpp)
// with the face speed ½(u_L + u_R), the tilting part −ω_x u_· centrally (average of the two cells).
// Both blocks that share a face compute its flux from the same 4 cells with the same arithmetic, so
// Σ ω h³ is conserved to rounding. Sweeps alternate X Y Z / Z Y X (Strang 1968). The advective
// form (sweep with tilting = false, then stretch()) instead advects all three components by WAF in
// every sweep and adds (ω·∇)u by central differences.
// Vortex segments (the blades' released shed and trailed vorticity) are deposited exactly: a segment
// a→b of circulation Γ is cut at the cell faces and each piece ℓ adds Γ ℓ / h³ to its cell, so that
// Σ ω h³ = Γ (b − a) (shared/design/vtm.md §3.2). That moves each piece's vorticity to its cell
// centre, up to h/2: a tip vortex released 0.01 R below the rotor plane lands at h/2 = 0.031 R at
// h = R/16. Deposition::AreaWeighted (`deposition: area_weighted`) instead spreads each piece
// (cut at the planes through the cell centres) on the 8 nearest cells with the trilinear
// ("cloud-in-cell", Hockney & Eastwood 1988 §5-2; the area weighting of vortex-in-cell methods,
// Christiansen 1973) weights of its midpoint, which keeps both Σ ω h³ and the first moment
// Σ x ω h³ exact: the released vorticity stays where the blade left it.
// Adaptation: every block whose max|ω| exceeds eps_on · max|ω|_global gets its 26 neighbours
// (vorticity moves at most one cell per sweep, so it never leaves the allocated cells); a block is
// deleted after 4 consecutive adaptations below eps_off · max|ω|_global with no neighbour above
// eps_on, or when its centre is farther than max_distance from the centre point. Deleted Σ ω h³ is
// accumulated for the diagnostics.
// Nested levels (vtm_wake.hpp): a grid may be one level of several; its classifier then tells, for
// each cell centre, whether the cell is owned by this level (0), covered by finer cells (kRefined)
// or inside a coarser level's cell (k > 0: owned by the level k above). The class is computed once
// per cell when its block is created (the level layout is fixed in the vehicle frame); vorticity in
// cells this level does not own is moved to the owner by the wake after every transport step, and
// vorticity in a cell whose centre is inside a body (kInterior) is removed.
#pragma once
#include <rotorlab/state.hpp>
#include <rotorlab/types.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "vtm_operator.hpp"

namespace rotorlab::vtm {

constexpr int kB = 8;          ///< cells per block edge
constexpr int kB3 = kB * kB * kB;

struct Block {
  int b[3] = {0, 0, 0};                      ///< block coordinates
  std::array<std::array<double, kB3>, 3> w{};  ///< ω components, cell index i + 8 j + 64 k
  std::array<std::array<double, kB3>, 3> u{};  ///< velocity at the cell centres [m/s]
  int nb[27];                                ///< neighbour block indices (−1: none), (dx+1)+3(dy+1)+9(dz+1)
  int quiet = 0;
  double wmax = 0.0;
  std::array<std::int8_t, kB3> own{};        ///< cell class: 0 owned, kRefined, k > 0 coarser level
  bool all_owned = true;                     ///< every cell has class 0
  /// true if cell c carries vorticity (exactly nonzero).
  bool vortical(int c) const { return w[0][c] != 0.0 || w[1][c] != 0.0 || w[2][c] != 0.0; }
};

enum class Deposition { Cell, AreaWeighted };

/// Cell class of a cell covered by finer levels' cells (see the header comment).
constexpr std::int8_t kRefined = -1;
/// Cell class of a cell whose centre is inside a body: its vorticity is removed.
constexpr std::int8_t kInterior = -2;
/// Class of the cell centred at a point: 0 owned, kRefined, or k > 0 (owned k levels above).
using Classifier = std::function<std::int8_t(const Vec3& centre)>;

class Grid {
 public:
  Grid(double h, const Vec3& origin) : h_(h), origin_(origin) {}
  void set_deposition(Deposition d) { deposition_ = d; }
  /// Sets the cell classifier (none: every cell owned); applies to blocks created afterwards.
  void set_classifier(Classifier c) { classify_ = std::move(c); }
  double h() const { return h_; }
  std::size_t blocks() const { return blocks_.size(); }
  std::size_t cells() const { return blocks_.size() * kB3; }
  const std::vector<Block>& block_list() const { return blocks_; }
  std::vector<Block>& block_list() { return blocks_; }

  /// Adds Γ (b − a) / h³ to the cells the segment crosses, piece by piece (Cell), or spread
  /// trilinearly from each piece's midpoint (AreaWeighted).
  void deposit(const Vec3& a, const Vec3& b, double gamma);
  /// Adds the vector dw [1/s] to the cell containing p.
  void add(const Vec3& p, const Vec3& dw);
  /// Centre of cell c of block k.
  Vec3 centre(const Block& k, int c) const;
  /// Centre of the cell that contains p.
  Vec3 centre_containing(const Vec3& p) const;
  /// Σ ω h³ over all cells [m³/s].
  Vec3 total() const;
  /// Largest |ω| of any cell (updates each block's wmax).
  double update_max();
  /// Adaptation (see the header comment) against the largest |ω| gmax (< 0: this grid's own, from
  /// update_max()); returns the Σ ω h³ deleted, and adds Σ |ω| h³ of it to *deleted_abs when given
  /// (the vector sum cancels over closed vortex loops; the magnitude says how much left).
  Vec3 adapt(double eps_on, double eps_off, const Vec3& centre, double max_distance, double gmax = -1.0,
             double* deleted_abs = nullptr);
  /// Rebuilds the neighbour tables (after blocks were added or removed).
  void link();
  /// One sweep along axis d with time step dt, velocities from Block::u. Returns max |c|.
  /// The flux form keeps Σ ω h³ but for what crosses the open faces of the grid (a block face with
  /// no neighbour): that is added to outflow(), signed, and its magnitude to outflow_abs(), so
  /// that total() before = total() after + the outflow of the sweep, to round-off.
  /// With tilting = false the sweep advects all three components by WAF (u_d ω_· only): the
  /// advective form, whose stretching is then added by stretch().
  double sweep(int d, double dt, Limiter lim, bool tilting = true);
  /// The stretching and tilting of the advective form over dt: ω ← ω + dt (ω·∇_h)u on every owned
  /// vortical cell, ∇_h u by central differences (one-sided where a face neighbour is missing or
  /// not owned), from the values before the update. Σ ω h³ changes by what it returns [m³/s]; for a
  /// solenoidal field that is a boundary term, Σ (ω·∇)u h³ = ∮ u (ω·n) dA.
  Vec3 stretch(double dt);
  /// Σ ω h³ that left through open faces in all sweeps so far [m³/s] (negative: came in).
  const Vec3& outflow() const { return outflow_; }
  /// Σ over open faces and sweeps of |the Σ ω h³ crossing the face| [m³/s].
  double outflow_abs() const { return outflow_abs_; }
  void set_outflow(const Vec3& v, double abs) {
    outflow_ = v;
    outflow_abs_ = abs;
  }
  /// Largest |u_d| over all cells and axes [m/s].
  double max_speed() const;
  /// Where Σ |ω| h³ changes (diagnostics): the conservative form is
  ///   ∂ω/∂t = ∇ × (u × ω) = (ω·∇)u − (u·∇)ω + u (∇·ω) − ω (∇·u),
  /// so, with ω̂ = ω/|ω|, d|ω|/dt + u·∇|ω| = ω̂·(ω·∇)u + (ω̂·u)(∇·ω) − |ω|(∇·u). The three terms,
  /// by central differences of the cell values (ω after the last sweep, u of the last sub-cycle),
  /// summed times h³ over the owned vortical cells whose six face neighbours exist and are owned
  /// (`cells` of them; `abs` is their Σ |ω| h³ and `divergence_abs` their Σ h |∇·ω| h³, which is
  /// zero for a solenoidal field to O(h²) and of the order of `abs` for a field of unrelated cells).
  struct Production {
    double stretching = 0.0, divergence = 0.0, compression = 0.0;  ///< [m³/s²]
    double abs = 0.0, divergence_abs = 0.0;                        ///< [m³/s]
    long cells = 0;
  };
  Production production() const;
  /// Checkpoint: every block (coordinates, ω, velocity, cell classes, activity); the index and
  /// the neighbour links are rebuilt on loading.
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);
  /// Hash key of block coordinates (21 bits each, biased by 2^20).
  static std::uint64_t key(int x, int y, int z) {
    const auto o = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return (o(x) << 42) | (o(y) << 21) | o(z);
  }
  static std::uint64_t key(const Block& b) { return key(b.b[0], b.b[1], b.b[2]); }

 private:
  int find(int x, int y, int z) const {
    const auto it = index_.find(key(x, y, z));
    return it == index_.end() ? -1 : it->second;
  }
  int ensure(int x, int y, int z);
  /// The block holding the cell next to cell c of B along axis d (side 0: −, 1: +), or nullptr;
  /// nc is that cell's index in it.
  const Block* face_neighbour(const Block& B, int c, int d, int side, int& nc) const;
  template <bool kTilting>
  double sweep_form(int d, double dt, Limiter lim);
  void cell_of(const Vec3& p, long I[3]) const;

  double h_;
  Deposition deposition_ = Deposition::Cell;
  Classifier classify_;
  Vec3 origin_;
  std::vector<Block> blocks_;
  std::unordered_map<std::uint64_t, int> index_;
  std::vector<std::array<std::array<double, kB3>, 3>> next_;  // sweep buffer
  std::vector<std::array<double, 4>> block_outflow_;            // per block in a sweep: vector, |.|
  Vec3 outflow_ = Vec3::Zero();
  double outflow_abs_ = 0.0;
};

}  // namespace rotorlab::vtm
