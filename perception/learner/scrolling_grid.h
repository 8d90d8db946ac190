// ScrollingGrid: the learner's local occupancy map (§3.1, Fig. 2). A square of
// N x N cells (201 x 201 of 0.2 m by default), fixed to the earth and aligned
// east/north, that scrolls so the vehicle always occupies the centre cell.
// Cell (ix, iy) covers the world square [ix, ix + 1) x [iy, iy + 1) times
// cell_size: cell boundaries lie on multiples of the cell size, as in the world
// model's grid (planner/world_model/grid_geometry.h snaps its origin to such a multiple), so
// at equal sizes every learner cell's centre falls inside exactly one world
// model cell. (Centred on multiples, the centres fell on the world model's cell
// boundaries, and rounding sent two learner cells to one world-model cell and
// none to its neighbour, leaving rows of cells the learner never reached.)
// Storage is a torus (index mod N), so scrolling moves no data: the rows and
// columns that scroll off are cleared and reused for the ones that scroll on,
// which therefore start empty; what left the map is forgotten, as in the paper.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace lagr::perception {

struct CellIndex {
  int ix = 0;  // east
  int iy = 0;  // north
  bool operator==(const CellIndex&) const = default;
};

template <typename Cell>
class ScrollingGrid {
 public:
  ScrollingGrid(int cells_per_side, double cell_size_m)
      : n_(cells_per_side), half_(cells_per_side / 2), cell_size_m_(cell_size_m),
        cells_(static_cast<std::size_t>(cells_per_side) * cells_per_side) {
    if (n_ < 1 || n_ % 2 == 0) throw std::invalid_argument("ScrollingGrid: cells_per_side must be odd");
    if (!(cell_size_m > 0)) throw std::invalid_argument("ScrollingGrid: cell_size_m must be positive");
  }

  // The cell whose square contains p_W (whether or not it is on the map).
  CellIndex IndexOf(const Eigen::Vector2d& p_W) const {
    return {static_cast<int>(std::floor(p_W.x() / cell_size_m_)),
            static_cast<int>(std::floor(p_W.y() / cell_size_m_))};
  }
  Eigen::Vector2d CenterOf(CellIndex c) const { return {(c.ix + 0.5) * cell_size_m_, (c.iy + 0.5) * cell_size_m_}; }
  bool Contains(CellIndex c) const {
    return c.ix >= center_.ix - half_ && c.ix <= center_.ix + half_ && c.iy >= center_.iy - half_ &&
           c.iy <= center_.iy + half_;
  }
  std::optional<CellIndex> Find(const Eigen::Vector2d& p_W) const {
    const CellIndex c = IndexOf(p_W);
    if (!Contains(c)) return std::nullopt;
    return c;
  }

  // Scrolls so the cell containing p_W is the centre; returns the number of
  // cells cleared (forgotten).
  std::size_t ScrollTo(const Eigen::Vector2d& p_W) {
    const CellIndex target = IndexOf(p_W);
    const int dx = target.ix - center_.ix;
    const int dy = target.iy - center_.iy;
    if (dx == 0 && dy == 0) return 0;
    std::size_t cleared = 0;
    if (std::abs(dx) >= n_ || std::abs(dy) >= n_) {
      for (Cell& c : cells_) c = Cell{};
      center_ = target;
      return cells_.size();
    }
    // Columns that scroll on (east-west move): their slots held the columns
    // that scrolled off.
    for (int k = 1; k <= std::abs(dx); ++k) {
      const int ix = dx > 0 ? center_.ix + half_ + k : center_.ix - half_ - k;
      const int sx = Mod(ix);
      for (int sy = 0; sy < n_; ++sy) cells_[Slot(sx, sy)] = Cell{};
      cleared += n_;
    }
    for (int k = 1; k <= std::abs(dy); ++k) {
      const int iy = dy > 0 ? center_.iy + half_ + k : center_.iy - half_ - k;
      const int sy = Mod(iy);
      for (int sx = 0; sx < n_; ++sx) cells_[Slot(sx, sy)] = Cell{};
      cleared += n_;
    }
    center_ = target;
    return cleared;
  }

  // Only for cells on the map (Contains); asserted in debug builds.
  Cell& at(CellIndex c) { return cells_[StorageIndex(c)]; }
  const Cell& at(CellIndex c) const { return cells_[StorageIndex(c)]; }
  std::size_t StorageIndex(CellIndex c) const { return Slot(Mod(c.ix), Mod(c.iy)); }
  // The cell index a storage slot currently holds.
  CellIndex IndexOfSlot(std::size_t slot) const {
    const int sx = static_cast<int>(slot % n_);
    const int sy = static_cast<int>(slot / n_);
    return {Unwrap(sx, center_.ix), Unwrap(sy, center_.iy)};
  }
  Cell& slot(std::size_t i) { return cells_[i]; }
  const Cell& slot(std::size_t i) const { return cells_[i]; }

  CellIndex center() const { return center_; }
  int cells_per_side() const { return n_; }
  double cell_size_m() const { return cell_size_m_; }
  std::size_t size() const { return cells_.size(); }

  // For restoring a saved state: sets the centre without clearing anything.
  void SetCenterForRestore(CellIndex c) { center_ = c; }

 private:
  int Mod(int i) const { return ((i % n_) + n_) % n_; }
  std::size_t Slot(int sx, int sy) const { return static_cast<std::size_t>(sy) * n_ + sx; }
  // The index in [center - half, center + half] whose Mod is s.
  int Unwrap(int s, int center) const {
    const int lo = center - half_;
    return lo + Mod(s - lo);
  }

  int n_;
  int half_;
  double cell_size_m_;
  CellIndex center_{};
  std::vector<Cell> cells_;
};

}  // namespace lagr::perception
