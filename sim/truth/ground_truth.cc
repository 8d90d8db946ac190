#include "sim/truth/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/polygon.h"
#include "sim/world/polygon_index.h"
#include "tools/common/atomic_file.h"

namespace lagr::sim {

const Settings<TrueMapOptions>& TrueMapOptions::Declaration() {
  static const Settings<TrueMapOptions> s = [] {
    Settings<TrueMapOptions> s("true_map", "the true traversability map (code defaults, not in any file)");
    s.Field("cell_m", &TrueMapOptions::cell_m, Range::Positive(), "m", "cell side");
    s.Field("max_slope_deg", &TrueMapOptions::max_slope_deg, Range{0.0, 90.0, true, true}, "deg",
            "steeper ground is not traversable");
    s.Field("drop_depth_m", &TrueMapOptions::drop_depth_m, Range::Positive(), "m",
            "steep ground whose foot lies this far below the median height of the 20 m square round it is a "
            "drop (cause `drop`), else a face (`slope`)");
    return s;
  }();
  return s;
}

void TrueMapOptions::Validate() const { Declaration().Validate(*this); }

namespace {

// Where steep ground at `p` ends below: followed down its gradient in steps of
// 0.1 m (at most 10 m) to the first place no steeper than `max_slope_rad`.
double FootHeightM(const Heightfield& hf, Eigen::Vector2d p, double max_slope_rad) {
  constexpr double kStep_m = 0.1;
  for (int k = 0; k < 100 && hf.SlopeRadAt(p.x(), p.y()) > max_slope_rad; ++k) {
    const Eigen::Vector3d n = hf.NormalAt(p.x(), p.y());
    const Eigen::Vector2d down = n.head<2>();  // the upward normal leans downhill
    if (down.norm() < 1e-9) break;
    p += kStep_m * down.normalized();
  }
  return hf.HeightAt(p.x(), p.y());
}

// The median terrain height over the 20 m square centred on `c`, sampled at 1 m.
double SurroundingsHeightM(const Heightfield& hf, const Eigen::Vector2d& c, std::vector<double>& scratch) {
  scratch.clear();
  for (int dy = -10; dy <= 10; ++dy) {
    for (int dx = -10; dx <= 10; ++dx) scratch.push_back(hf.HeightAt(c.x() + dx, c.y() + dy));
  }
  auto mid = scratch.begin() + static_cast<std::ptrdiff_t>(scratch.size() / 2);
  std::nth_element(scratch.begin(), mid, scratch.end());
  return *mid;
}

}  // namespace

const char* ToString(TrueCause cause) {
  switch (cause) {
    case TrueCause::kGround: return "ground";
    case TrueCause::kSolid: return "solid";
    case TrueCause::kVegetation: return "vegetation";
    case TrueCause::kMaterial: return "material";
    case TrueCause::kSlope: return "slope";
    case TrueCause::kDrop: return "drop";
  }
  return "?";
}

TrueMap TrueMap::Build(const World& world, const Heightfield& hf, const TrueMapOptions& options) {
  options.Validate();
  TrueMap map;
  map.options_ = options;
  map.min_m_ = hf.min_m();
  const Eigen::Vector2d extent = hf.max_m() - hf.min_m();
  map.width_ = std::max(1, static_cast<int>(std::ceil(extent.x() / options.cell_m - 1e-9)));
  map.height_ = std::max(1, static_cast<int>(std::ceil(extent.y() / options.cell_m - 1e-9)));
  const size_t n = static_cast<size_t>(map.width_) * static_cast<size_t>(map.height_);
  map.classes_.assign(n, TrueClass::kGround);
  map.materials_.assign(n, 0);
  map.causes_.assign(n, TrueCause::kGround);
  const double max_slope_rad = options.max_slope_deg * std::numbers::pi / 180.0;

  // Ground: material and slope at the cell centre.
  std::vector<double> scratch;
  for (int j = 0; j < map.height_; ++j) {
    for (int i = 0; i < map.width_; ++i) {
      const Eigen::Vector2d c = map.CellCentre(i, j);
      const size_t k = map.Index(i, j);
      const uint16_t id = hf.MaterialAt(c.x(), c.y());
      map.materials_[k] = id;
      if (world.materials.at(id).true_class == TrueClass::kObstacle) {
        map.classes_[k] = TrueClass::kObstacle;
        map.causes_[k] = TrueCause::kMaterial;
      } else if (hf.SlopeRadAt(c.x(), c.y()) > max_slope_rad) {
        map.classes_[k] = TrueClass::kObstacle;
        const bool drop =
            FootHeightM(hf, c, max_slope_rad) < SurroundingsHeightM(hf, c, scratch) - options.drop_depth_m;
        map.causes_[k] = drop ? TrueCause::kDrop : TrueCause::kSlope;
      }
    }
  }

  // The cell range [i0, i1] x [j0, j1] covering a box, clipped to the map.
  auto cell_range = [&](const Box2& box, int& i0, int& i1, int& j0, int& j1) {
    i0 = std::max(0, static_cast<int>(std::floor((box.min_m.x() - map.min_m_.x()) / options.cell_m)));
    i1 = std::min(map.width_ - 1, static_cast<int>(std::floor((box.max_m.x() - map.min_m_.x()) / options.cell_m)));
    j0 = std::max(0, static_cast<int>(std::floor((box.min_m.y() - map.min_m_.y()) / options.cell_m)));
    j1 = std::min(map.height_ - 1, static_cast<int>(std::floor((box.max_m.y() - map.min_m_.y()) / options.cell_m)));
  };

  // Vegetation: the patch at the cell centre; passable grass stays GROUND.
  for (const VegetationPatch& v : world.vegetation) {
    int i0, i1, j0, j1;
    cell_range(BoundingBox(v.polygon), i0, i1, j0, j1);
    const PolygonIndex inside(v.polygon);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d c = map.CellCentre(i, j);
        if (!inside.Contains(c)) continue;
        const size_t k = map.Index(i, j);
        map.materials_[k] = v.material_id;
        if (!v.passable) {
          map.classes_[k] = TrueClass::kObstacle;
          map.causes_[k] = TrueCause::kVegetation;
        }
      }
    }
  }

  // Solids: any overlap of the footprint with the cell.
  for (const SolidObstacle& s : world.solids) {
    const Polygon footprint = SolidFootprint(s);
    int i0, i1, j0, j1;
    cell_range(BoundingBox(footprint), i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d lo = map.min_m_ + Eigen::Vector2d(i * options.cell_m, j * options.cell_m);
        const Box2 cell{lo, lo + Eigen::Vector2d::Constant(options.cell_m)};
        if (!ConvexOverlapsBox(footprint, cell)) continue;
        const size_t k = map.Index(i, j);
        map.classes_[k] = TrueClass::kObstacle;
        map.causes_[k] = TrueCause::kSolid;
        map.materials_[k] = s.material_id;
      }
    }
  }
  return map;
}

std::optional<Eigen::Vector2i> TrueMap::CellAt(double x_m, double y_m) const {
  const double gx = (x_m - min_m_.x()) / options_.cell_m;
  const double gy = (y_m - min_m_.y()) / options_.cell_m;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(gx), static_cast<int>(gy));
}

Eigen::Vector2d TrueMap::CellCentre(int i, int j) const {
  return min_m_ + Eigen::Vector2d((i + 0.5) * options_.cell_m, (j + 0.5) * options_.cell_m);
}

TrueClass TrueMap::TrueClassAt(double x_m, double y_m) const {
  const auto c = CellAt(x_m, y_m);
  return c ? cell_class(c->x(), c->y()) : TrueClass::kNone;
}

std::optional<uint16_t> TrueMap::MaterialIdAt(double x_m, double y_m) const {
  const auto c = CellAt(x_m, y_m);
  if (!c) return std::nullopt;
  return cell_material_id(c->x(), c->y());
}

int64_t TrueMap::CountObstacleCells() const {
  return std::count(classes_.begin(), classes_.end(), TrueClass::kObstacle);
}

std::optional<double> TrueShortestPathLength(const TrueMap& map, const Eigen::Vector2d& start_m,
                                             const Eigen::Vector2d& goal_m, double clearance_m,
                                             const std::vector<Polygon>& blocked) {
  const auto start = map.CellAt(start_m.x(), start_m.y());
  const auto goal = map.CellAt(goal_m.x(), goal_m.y());
  if (!start || !goal) return std::nullopt;
  const int w = map.width();
  const int h = map.height();
  const double cell = map.cell_m();
  std::vector<uint8_t> free(static_cast<size_t>(w) * h, 1);
  // Inflate every obstacle cell by a disc of radius clearance_m (centre to centre).
  const int r = static_cast<int>(std::floor(clearance_m / cell));
  std::vector<Eigen::Vector2i> disc;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if (std::hypot(di, dj) * cell <= clearance_m) disc.emplace_back(di, dj);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (map.cell_class(i, j) != TrueClass::kObstacle) continue;
      for (const Eigen::Vector2i& d : disc) {
        const int a = i + d.x(), b = j + d.y();
        if (a >= 0 && b >= 0 && a < w && b < h) free[static_cast<size_t>(b) * w + a] = 0;
      }
    }
  }
  for (const Polygon& poly : blocked) {
    const Box2 box = BoundingBox(poly);
    const PolygonIndex inside(poly);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const Eigen::Vector2d c = map.CellCentre(i, j);
        if (box.Contains(c) && inside.Contains(c)) free[static_cast<size_t>(j) * w + i] = 0;
      }
    }
  }
  auto index = [w](int i, int j) { return static_cast<size_t>(j) * w + i; };
  if (!free[index(start->x(), start->y())] || !free[index(goal->x(), goal->y())]) return std::nullopt;
  std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const size_t s = index(start->x(), start->y());
  const size_t g = index(goal->x(), goal->y());
  dist[s] = 0.0;
  open.push({0.0, s});
  const double diag = std::sqrt(2.0) * cell;
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[k]) continue;
    if (k == g) return d;
    const int i = static_cast<int>(k % w);
    const int j = static_cast<int>(k / w);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= w || b >= h) continue;
        const size_t n = index(a, b);
        if (!free[n]) continue;
        // No corner cutting: a diagonal step needs both side cells free.
        if (di != 0 && dj != 0 && (!free[index(i + di, j)] || !free[index(i, j + dj)])) continue;
        const double nd = d + ((di != 0 && dj != 0) ? diag : cell);
        if (nd < dist[n]) {
          dist[n] = nd;
          open.push({nd, n});
        }
      }
    }
  }
  return std::nullopt;
}

std::vector<uint8_t> EncodeTrueMapPng(const TrueMap& map, const World& world) {
  cv::Mat img(map.height(), map.width(), CV_8UC3);
  for (int j = 0; j < map.height(); ++j) {
    const int row = map.height() - 1 - j;  // north up
    for (int i = 0; i < map.width(); ++i) {
      const Eigen::Vector3d rgb = world.materials.at(map.cell_material_id(i, j)).color_rgb;
      const Eigen::Vector3d shown = map.cell_class(i, j) == TrueClass::kObstacle
                                        ? Eigen::Vector3d(0.3 * rgb)
                                        : Eigen::Vector3d(0.55 * Eigen::Vector3d::Ones() + 0.45 * rgb);
      auto to8 = [](double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
      img.at<cv::Vec3b>(row, i) = cv::Vec3b(to8(shown.z()), to8(shown.y()), to8(shown.x()));  // BGR
    }
  }
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("EncodeTrueMapPng: PNG encoding failed");
  return png;
}

void WriteTrueMapPng(const TrueMap& map, const World& world, const std::string& path) {
  const std::vector<uint8_t> png = EncodeTrueMapPng(map, world);
  WriteFileAtomically(path, std::span<const uint8_t>(png.data(), png.size()));
}

}  // namespace lagr::sim
