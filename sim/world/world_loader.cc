// World loader: decodes worlds/*.yaml strictly with YamlMap (every key read by
// name, unknown keys rejected, every number range-checked), then checks what
// no single key can: polygons inside the terrain and not self-intersecting,
// materials that exist, assets that exist, and a start and goal clear of every
// obstacle. Nothing half-built escapes: the first problem throws ConfigError
// with "file:line:col: dotted.key: what is wrong". docs/worlds.md is the
// reference for every key; keep the two in step.
#include "sim/world/world_loader.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "sim/world/polygon.h"
#include "sim/world/solar_position.h"
#include "tools/common/config_error.h"
#include "tools/common/lighting_spec.h"
#include "tools/common/yaml_map.h"
#include "tools/common/data_dir.h"

namespace lagr::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kMaxLightingEntries = 20;  // as many as a course has runs at most
// The light keys, of `course` and of each `course.lighting` entry.
const std::vector<std::string> kLightingKeys = {"sun_azimuth_deg", "sun_elevation_deg", "solar_time", "day_of_year",
                                                "sky_brightness", "overcast", "sky_color", "shadows"};

Material Builtin(const char* name, const char* texture, Eigen::Vector3d rgb, double jitter, TrueClass cls,
                 double friction, double rolling) {
  Material m;
  m.name = name;
  m.texture = texture;
  m.color_rgb = rgb;
  m.color_jitter = jitter;
  m.true_class = cls;
  m.friction = friction;
  m.rolling_resistance = rolling;
  return m;
}

std::vector<Material> MakeBuiltins() {
  using TC = TrueClass;
  // Colours are chosen so that what the learner must tell apart differs in
  // colour ratio or intensity (docs/worlds.md lists them); textures differ too.
  std::vector<Material> m = {
      Builtin("dirt", "dirt", {0.46, 0.37, 0.26}, 0.06, TC::kGround, 0.80, 0.030),
      Builtin("road", "road", {0.52, 0.50, 0.46}, 0.04, TC::kGround, 0.90, 0.015),
      Builtin("mown_grass", "mown_grass", {0.30, 0.48, 0.17}, 0.06, TC::kGround, 0.70, 0.040),
      Builtin("field_grass", "field_grass", {0.42, 0.47, 0.22}, 0.07, TC::kGround, 0.65, 0.050),
      Builtin("leaf_litter", "leaf_litter", {0.44, 0.31, 0.16}, 0.08, TC::kGround, 0.60, 0.050),
      Builtin("tall_grass", "tall_grass", {0.62, 0.64, 0.30}, 0.08, TC::kGround, 0.60, 0.060),
      Builtin("brush", "brush", {0.16, 0.30, 0.10}, 0.08, TC::kObstacle, 0.60, 0.100),
      Builtin("bark", "bark", {0.30, 0.22, 0.15}, 0.05, TC::kObstacle, 0.60, 0.020),
      Builtin("canopy", "canopy", {0.13, 0.33, 0.11}, 0.08, TC::kObstacle, 0.50, 0.020),
      Builtin("fence", "fence", {0.95, 0.42, 0.05}, 0.04, TC::kObstacle, 0.50, 0.020),
      Builtin("rock", "rock", {0.50, 0.49, 0.47}, 0.06, TC::kObstacle, 0.70, 0.020),
      Builtin("wall", "wall", {0.62, 0.58, 0.53}, 0.04, TC::kObstacle, 0.70, 0.020),
      Builtin("bale", "bale", {0.82, 0.71, 0.40}, 0.05, TC::kObstacle, 0.60, 0.020),
  };
  for (size_t i = 0; i < m.size(); ++i) m[i].id = static_cast<uint16_t>(i);
  return m;
}

std::string FormatPoint(const Eigen::Vector2d& p) { return fmt::format("({:g}, {:g})", p.x(), p.y()); }

class Decoder {
 public:
  explicit Decoder(std::string file) : file_(std::move(file)) {}

  World Decode(YamlMap& root) {
    root.RejectUnknownKeys(
        {"name", "description", "materials", "terrain", "vegetation", "obstacles", "course", "faults"});
    // The sensor faults are the simulated robot's (vehicle/model/fault_schedule.h,
    // which decodes them from the same file); the world only lets them stand.
    if (root.Has("faults")) root.GetMapList("faults");
    World w;
    w.source_path = file_;
    w.name = root.GetString("name", fs::path(file_).stem().string());
    if (w.name.empty()) root.Fail("name", "must not be empty");
    w.description = root.GetString("description", "");
    // A folded YAML scalar (`>`) ends in a newline; summaries print it on one line.
    while (!w.description.empty() && std::isspace(static_cast<unsigned char>(w.description.back()))) {
      w.description.pop_back();
    }
    w.materials = BuiltinMaterials();
    for (YamlMap& m : root.GetMapList("materials", WorldLimits::kMaterials)) DecodeMaterial(m, w);
    world_ = &w;
    YamlMap terrain = root.RequireMap("terrain");
    DecodeTerrain(terrain, w.terrain);
    for (YamlMap& v : root.GetMapList("vegetation", WorldLimits::kVegetationPatches)) {
      w.vegetation.push_back(DecodeVegetation(v));
    }
    for (YamlMap& o : root.GetMapList("obstacles", WorldLimits::kObstacles)) DecodeObstacle(o, w.solids);
    YamlMap course = root.RequireMap("course");
    DecodeCourse(course, w.course);
    root.Finish();
    return w;
  }

 private:
  static TrueClass ClassOf(const std::string& s) { return s == "obstacle" ? TrueClass::kObstacle : TrueClass::kGround; }

  void DecodeMaterial(YamlMap& m, World& w) {
    m.RejectUnknownKeys({"name", "texture", "color", "color_jitter", "class", "friction", "rolling_resistance"});
    const std::string name = m.RequireString("name");
    if (name.empty()) m.Fail("name", "must not be empty");
    for (const std::string& seen : declared_) {
      if (seen == name) m.Fail("name", fmt::format("material '{}' is declared twice", name));
    }
    declared_.push_back(name);
    Material* target = nullptr;
    for (Material& existing : w.materials) {
      if (existing.name == name) target = &existing;
    }
    Material fresh;
    const bool is_new = target == nullptr;
    Material& mat = is_new ? fresh : *target;
    mat.name = name;
    if (is_new && !m.Has("texture")) m.FailHere(fmt::format("new material '{}' needs a 'texture'", name));
    mat.texture = m.GetEnum("texture", mat.texture, WorldTextureNames());
    if (is_new && !m.Has("color")) m.FailHere(fmt::format("new material '{}' needs a 'color'", name));
    mat.color_rgb = m.GetVector3("color", mat.color_rgb, Range::Closed(0, 1));
    mat.color_jitter = m.Get("color_jitter", mat.color_jitter, Range::Closed(0, 1));
    if (is_new && !m.Has("class")) m.FailHere(fmt::format("new material '{}' needs a 'class'", name));
    mat.true_class = ClassOf(m.GetEnum("class", mat.true_class == TrueClass::kObstacle ? "obstacle" : "ground",
                                       {"ground", "obstacle"}));
    mat.friction = m.Get("friction", mat.friction, Range::Closed(0, 2));
    mat.rolling_resistance = m.Get("rolling_resistance", mat.rolling_resistance, Range::Closed(0, 1));
    m.Finish();
    if (is_new) {
      mat.id = static_cast<uint16_t>(w.materials.size());
      w.materials.push_back(mat);
    }
  }

  uint16_t MaterialId(YamlMap& m, const std::string& key, const std::string& name) {
    for (const Material& mat : world_->materials) {
      if (mat.name == name) return mat.id;
    }
    m.Fail(key, fmt::format("unknown material '{}'", name));
  }

  void DecodeTerrain(YamlMap& t, TerrainSpec& spec) {
    t.RejectUnknownKeys({"min", "max", "resolution_m", "base_material", "noise", "heightmap", "ramps", "regions"});
    spec.min_m = t.GetVector2("min", spec.min_m);
    spec.max_m = t.GetVector2("max", spec.max_m);
    for (int a = 0; a < 2; ++a) {
      if (!(spec.max_m[a] > spec.min_m[a])) {
        t.Fail("max", fmt::format("{} must exceed min {} in both axes", FormatPoint(spec.max_m), FormatPoint(spec.min_m)));
      }
    }
    spec.resolution_m = t.Get("resolution_m", spec.resolution_m, Range::LeftOpen(0, 5));
    const Eigen::Vector2d cells = (spec.max_m - spec.min_m) / spec.resolution_m;
    for (int a = 0; a < 2; ++a) {
      if (std::abs(cells[a] - std::round(cells[a])) > 1e-6 * std::max(1.0, cells[a])) {
        t.Fail("resolution_m", fmt::format("{:g} does not divide the extent {:g} m x {:g} m into whole cells",
                                           spec.resolution_m, spec.max_m.x() - spec.min_m.x(),
                                           spec.max_m.y() - spec.min_m.y()));
      }
    }
    if ((cells.x() + 1) * (cells.y() + 1) > WorldLimits::kGridVertices) {
      t.Fail("resolution_m", fmt::format("{:g} m gives {:.0f} x {:.0f} vertices; at most {:g} are allowed",
                                         spec.resolution_m, cells.x() + 1, cells.y() + 1, WorldLimits::kGridVertices));
    }
    spec.base_material = t.GetString("base_material", "dirt");
    spec.base_material_id = MaterialId(t, "base_material", spec.base_material);
    if (auto n = t.GetMap("noise")) {
      n->RejectUnknownKeys({"amplitude_m", "wavelength_m", "octaves", "persistence"});
      spec.noise.amplitude_m = n->Get("amplitude_m", spec.noise.amplitude_m, Range::Closed(0, 50));
      spec.noise.wavelength_m = n->Get("wavelength_m", spec.noise.wavelength_m, Range::LeftOpen(0, 10000));
      spec.noise.octaves = n->GetInt("octaves", spec.noise.octaves, Range::Closed(1, 12));
      spec.noise.persistence = n->Get("persistence", spec.noise.persistence, Range::LeftOpen(0, 1));
      n->Finish();
    }
    if (auto h = t.GetMap("heightmap")) {
      h->RejectUnknownKeys({"png", "height_scale_m"});
      spec.has_heightmap = true;
      const std::string png = h->RequireString("png");
      spec.heightmap.png_path = ResolveAsset(*h, "png", png);
      spec.heightmap.height_scale_m = h->Get("height_scale_m", spec.heightmap.height_scale_m, Range::Closed(-100, 100));
      h->Finish();
    }
    for (YamlMap& r : t.GetMapList("ramps", WorldLimits::kRamps)) {
      r.RejectUnknownKeys({"start", "heading_deg", "length_m", "width_m", "slope_deg", "plateau"});
      RampSpec ramp;
      ramp.start_m = r.RequireVector2("start");
      ramp.heading_rad = r.Get("heading_deg", 0.0, Range::Closed(-360, 360)) * kDegToRad;
      ramp.length_m = r.Get("length_m", ramp.length_m, Range::LeftOpen(0, 1000));
      ramp.width_m = r.Get("width_m", ramp.width_m, Range::LeftOpen(0, 1000));
      ramp.slope_rad = r.Require("slope_deg", Range::Closed(-60, 60)) * kDegToRad;
      ramp.plateau = r.GetBool("plateau", ramp.plateau);
      r.Finish();
      CheckInsideTerrain(r, "start", ramp.start_m, spec);
      spec.ramps.push_back(ramp);
    }
    for (YamlMap& g : t.GetMapList("regions", WorldLimits::kRegions)) {
      g.RejectUnknownKeys({"material", "polygon"});
      GroundRegion region;
      region.material = g.RequireString("material");
      region.material_id = MaterialId(g, "material", region.material);
      region.polygon = DecodePolygon(g, "polygon", spec);
      g.Finish();
      spec.regions.push_back(region);
    }
    t.Finish();
  }

  std::string ResolveAsset(YamlMap& m, const std::string& key, const std::string& rel) {
    std::vector<fs::path> tried;
    if (fs::path(rel).is_absolute()) {
      tried.push_back(rel);
    } else {
      tried.push_back(fs::path(DataDir()) / "assets" / rel);
      tried.push_back(fs::path(file_).parent_path() / rel);
    }
    std::vector<std::string> names;
    for (const fs::path& p : tried) {
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
      names.push_back(p.lexically_normal().string());
    }
    m.Fail(key, fmt::format("asset '{}' not found (looked for {})", rel, fmt::join(names, ", ")));
  }

  void CheckInsideTerrain(YamlMap& m, const std::string& key, const Eigen::Vector2d& p, const TerrainSpec& t,
                          const std::string& what = "") {
    if (p.x() < t.min_m.x() || p.x() > t.max_m.x() || p.y() < t.min_m.y() || p.y() > t.max_m.y()) {
      m.Fail(key, fmt::format("{}{} is outside the terrain [{:g}, {:g}] x [{:g}, {:g}]", what, FormatPoint(p),
                              t.min_m.x(), t.max_m.x(), t.min_m.y(), t.max_m.y()));
    }
  }

  Polygon DecodePolygon(YamlMap& m, const std::string& key, const TerrainSpec& t) {
    Polygon poly;
    poly.vertices_m = m.RequirePointList(key, 3, WorldLimits::kPolygonPoints);
    for (size_t i = 0; i < poly.vertices_m.size(); ++i) {
      CheckInsideTerrain(m, key, poly.vertices_m[i], t, fmt::format("point {} ", i));
    }
    for (size_t i = 0; i < poly.vertices_m.size(); ++i) {
      const size_t next = (i + 1) % poly.vertices_m.size();
      if (poly.vertices_m[i] == poly.vertices_m[next]) {
        m.Fail(key, fmt::format("points {} and {} are the same point {}: a polygon's points must differ from the next",
                                i, next, FormatPoint(poly.vertices_m[i])));
      }
    }
    const SelfIntersection si = FindSelfIntersection(poly);
    if (si.found) {
      const int n = static_cast<int>(poly.vertices_m.size());
      m.Fail(key, fmt::format("the polygon is self-intersecting: edge {} (point {} to {}) meets edge {} (point {} to {})",
                              si.edge_a, si.edge_a, (si.edge_a + 1) % n, si.edge_b, si.edge_b, (si.edge_b + 1) % n));
    }
    if (PolygonArea(poly) < 1e-6) m.Fail(key, "the polygon has zero area");
    return poly;
  }

  VegetationPatch DecodeVegetation(YamlMap& v) {
    v.RejectUnknownKeys({"name", "polygon", "passable", "material", "blade_height_m", "density_per_m2", "color",
                         "color_jitter", "drag_coefficient"});
    VegetationPatch p;
    p.name = v.GetString("name", v.key_path());
    p.polygon = DecodePolygon(v, "polygon", world_->terrain);
    p.passable = v.GetBool("passable", true);
    p.material = v.GetString("material", p.passable ? "tall_grass" : "brush");
    p.material_id = MaterialId(v, "material", p.material);
    const Material& mat = world_->materials[p.material_id];
    p.blade_height_m = v.Get("blade_height_m", p.passable ? 0.8 : 1.2, Range::LeftOpen(0, 5));
    p.density_per_m2 = v.Get("density_per_m2", p.passable ? 250.0 : 600.0, Range::LeftOpen(0, 5000));
    p.color_rgb = v.GetVector3("color", mat.color_rgb, Range::Closed(0, 1));
    p.color_jitter = v.Get("color_jitter", mat.color_jitter, Range::Closed(0, 1));
    p.drag_coefficient = v.Get("drag_coefficient", p.drag_coefficient, Range::Closed(0, 100));
    v.Finish();
    return p;
  }

  // A straight panel from `from` to `to`, lengthened by its thickness so that
  // panels of a polyline overlap at the corners and leave no gap.
  SolidObstacle Panel(SolidKind kind, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double thickness_m,
                      double height_m) {
    SolidObstacle s;
    s.kind = kind;
    s.position_m = 0.5 * (from + to);
    s.yaw_rad = std::atan2(to.y() - from.y(), to.x() - from.x());
    s.size_m = Eigen::Vector3d((to - from).norm() + thickness_m, thickness_m, height_m);
    return s;
  }

  void DecodeObstacle(YamlMap& o, std::vector<SolidObstacle>& out) {
    static const std::vector<std::string> kKinds = {"box", "fence", "wall", "bale", "tree", "rock"};
    if (!o.Has("kind")) o.FailHere(fmt::format("missing required key 'kind' (one of: {})", fmt::join(kKinds, ", ")));
    const std::string kind_name = o.GetEnum("kind", "", kKinds);
    if (kind_name == "fence" || kind_name == "wall") {
      o.RejectUnknownKeys({"kind", "name", "material", "from", "to", "path", "height_m", "thickness_m"});
    } else if (kind_name == "tree") {
      o.RejectUnknownKeys({"kind", "name", "material", "position", "trunk_diameter_m", "trunk_height_m",
                           "canopy_radius_m", "canopy_material"});
    } else {
      o.RejectUnknownKeys({"kind", "name", "material", "position", "yaw_deg", "size"});
    }
    const std::string name = o.GetString("name", o.key_path());
    const TerrainSpec& t = world_->terrain;
    std::vector<SolidObstacle> made;
    std::string default_material;
    if (kind_name == "fence" || kind_name == "wall") {
      const bool fence = kind_name == "fence";
      const SolidKind kind = fence ? SolidKind::kFence : SolidKind::kWall;
      default_material = fence ? "fence" : "wall";
      const double height_m = o.Get("height_m", fence ? 1.0 : 1.5, Range::LeftOpen(0, 20));
      const double thickness_m = o.Get("thickness_m", fence ? 0.05 : 0.3, Range::LeftOpen(0, 5));
      std::vector<Eigen::Vector2d> points;
      const std::string geometry_key = o.Has("path") ? "path" : "from";
      if (o.Has("path")) {
        if (o.Has("from") || o.Has("to")) o.Fail("path", "give either 'path' or 'from' and 'to', not both");
        points = o.RequirePointList("path", 2, WorldLimits::kObstacles + 1);
      } else {
        if (!o.Has("from") || !o.Has("to")) o.FailHere(fmt::format("a {} needs 'from' and 'to' (or 'path')", kind_name));
        points = {o.RequireVector2("from"), o.RequireVector2("to")};
      }
      for (size_t i = 0; i < points.size(); ++i) {
        CheckInsideTerrain(o, geometry_key, points[i], t, fmt::format("point {} ", i));
        if (i + 1 < points.size()) {
          if ((points[i + 1] - points[i]).norm() < 1e-6) {
            o.Fail(geometry_key, fmt::format("points {} and {} coincide: a {} panel needs a length", i, i + 1, kind_name));
          }
          made.push_back(Panel(kind, points[i], points[i + 1], thickness_m, height_m));
          made.back().name = points.size() == 2 ? name : fmt::format("{}/{}", name, i);
        }
      }
    } else if (kind_name == "tree") {
      default_material = "bark";
      SolidObstacle s;
      s.kind = SolidKind::kTree;
      s.name = name;
      s.position_m = o.RequireVector2("position");
      const double d = o.Get("trunk_diameter_m", 0.3, Range::LeftOpen(0, 5));
      const double h = o.Get("trunk_height_m", 3.0, Range::LeftOpen(0, 50));
      s.size_m = Eigen::Vector3d(d, d, h);
      s.canopy_radius_m = o.Get("canopy_radius_m", 2.0, Range::Closed(0, 20));
      s.canopy_material = o.GetString("canopy_material", "canopy");
      s.canopy_material_id = MaterialId(o, "canopy_material", s.canopy_material);
      made.push_back(s);
    } else {
      SolidObstacle s;
      s.kind = kind_name == "box" ? SolidKind::kBox : kind_name == "bale" ? SolidKind::kBale : SolidKind::kRock;
      default_material = kind_name == "box" ? "wall" : kind_name;
      s.name = name;
      s.position_m = o.RequireVector2("position");
      s.yaw_rad = o.Get("yaw_deg", 0.0, Range::Closed(-360, 360)) * kDegToRad;
      const Eigen::Vector3d default_size = kind_name == "bale"  ? Eigen::Vector3d(1.2, 0.9, 0.9)
                                           : kind_name == "rock" ? Eigen::Vector3d(0.8, 0.6, 0.5)
                                                                 : Eigen::Vector3d(1, 1, 1);
      if (kind_name == "box" && !o.Has("size")) o.FailHere("a box needs a 'size' [length, width, height]");
      s.size_m = o.GetVector3("size", default_size, Range::LeftOpen(0, 100));
      made.push_back(s);
    }
    const std::string material = o.GetString("material", default_material);
    const uint16_t material_id = MaterialId(o, "material", material);
    o.Finish();
    if (out.size() + made.size() > static_cast<size_t>(WorldLimits::kObstacles)) {
      o.FailHere(fmt::format("{} solids in all so far (a fence or wall path makes one per panel): at most {} are "
                             "allowed", out.size() + made.size(), WorldLimits::kObstacles));
    }
    for (SolidObstacle& s : made) {
      s.material = material;
      s.material_id = material_id;
      for (const Eigen::Vector2d& corner : SolidFootprint(s).vertices_m) {
        CheckInsideTerrain(o, kind_name == "fence" || kind_name == "wall" ? (o.Has("path") ? "path" : "from") : "position",
                           corner, t, "footprint corner ");
      }
      out.push_back(std::move(s));
    }
  }

  // The light keys of `course` and of each entry of `course.lighting`, over
  // `light` (the course's own, for an entry). The sun is given by angles or
  // by a local solar time (and day of the year) at the origin's latitude.
  static void DecodeLighting(YamlMap& m, double latitude_deg, Lighting& light) {
    if (m.Has("solar_time")) {
      for (const char* key : {"sun_azimuth_deg", "sun_elevation_deg"}) {
        if (m.Has(key)) m.Fail(key, "give the sun by solar_time or by angles, not both");
      }
      const std::string text = m.GetString("solar_time", "");
      const std::optional<double> hours = ParseTimeOfDayH(text);
      if (!hours) m.Fail("solar_time", fmt::format("'{}' is not a time of day HH:MM (00:00 to 23:59)", text));
      const int day = m.GetInt("day_of_year", kDefaultDayOfYear, Range::Closed(1, 366));
      const SunAngles sun = SolarPosition(latitude_deg, day, *hours);
      if (sun.elevation_rad < kMinLightingSunElevationRad) {
        m.Fail("solar_time", fmt::format("at {} on day {} at latitude {:g} deg the sun stands {:.1f} deg high; "
                                         "lighting needs it at least {:g} deg above the horizon",
                                         text, day, latitude_deg, sun.elevation_rad / kDegToRad,
                                         kMinLightingSunElevationRad / kDegToRad));
      }
      light.sun_azimuth_rad = sun.azimuth_rad;
      light.sun_elevation_rad = sun.elevation_rad;
    } else {
      if (m.Has("day_of_year")) m.Fail("day_of_year", "goes with solar_time");
      light.sun_azimuth_rad =
          m.Get("sun_azimuth_deg", light.sun_azimuth_rad / kDegToRad, Range::Closed(-360, 360)) * kDegToRad;
      light.sun_elevation_rad =
          m.Get("sun_elevation_deg", light.sun_elevation_rad / kDegToRad, Range::LeftOpen(0, 90)) * kDegToRad;
    }
    light.sky_brightness = m.Get("sky_brightness", light.sky_brightness, Range::Closed(0, 4));
    light.overcast = m.Get("overcast", light.overcast, Range::Closed(0, 1));
    light.sky_color_rgb = m.GetVector3("sky_color", light.sky_color_rgb, Range::Closed(0, 2));
    light.shadows = m.GetBool("shadows", light.shadows);
  }

  void DecodeCourse(YamlMap& c, Course& course) {
    std::vector<std::string> keys = {"start",        "start_yaw_deg",        "goal",     "goal_tolerance_m",
                                     "time_limit_s", "origin_latitude_deg", "origin_longitude_deg", "lighting",
                                     "seed"};
    keys.insert(keys.end(), kLightingKeys.begin(), kLightingKeys.end());
    c.RejectUnknownKeys(keys);
    course.start_m = c.RequireVector2("start");
    course.start_yaw_rad = c.Get("start_yaw_deg", 0.0, Range::Closed(-360, 360)) * kDegToRad;
    course.goal_m = c.RequireVector2("goal");
    course.goal_tolerance_m = c.Get("goal_tolerance_m", course.goal_tolerance_m, Range::LeftOpen(0, 50));
    course.time_limit_s = c.Get("time_limit_s", course.time_limit_s, Range::LeftOpen(0, 100000));
    course.origin_latitude_deg = c.Get("origin_latitude_deg", course.origin_latitude_deg, Range::Closed(-89, 89));
    course.origin_longitude_deg = c.Get("origin_longitude_deg", course.origin_longitude_deg, Range::Closed(-180, 180));
    DecodeLighting(c, course.origin_latitude_deg, course.lighting);
    if (c.Has("lighting")) {
      for (YamlMap& entry : c.GetMapList("lighting", kMaxLightingEntries)) {
        entry.RejectUnknownKeys(kLightingKeys);
        Lighting l = course.lighting;
        DecodeLighting(entry, course.origin_latitude_deg, l);
        entry.Finish();
        course.run_lighting.push_back(l);
      }
    }
    course.seed = static_cast<uint64_t>(c.GetInt("seed", static_cast<int>(course.seed), Range::Closed(0, 2e9)));
    c.Finish();
    CheckPointClear(c, "start", course.start_m);
    CheckPointClear(c, "goal", course.goal_m);
    if ((course.goal_m - course.start_m).norm() <= course.goal_tolerance_m) {
      c.Fail("goal", fmt::format("{} is within goal_tolerance_m ({:g}) of the start {}", FormatPoint(course.goal_m),
                                 course.goal_tolerance_m, FormatPoint(course.start_m)));
    }
  }

  // The start and the goal must lie on the terrain, clear of every obstacle by
  // the vehicle's half-width plus a margin, or no run could begin or end.
  void CheckPointClear(YamlMap& c, const std::string& key, const Eigen::Vector2d& p) {
    const TerrainSpec& t = world_->terrain;
    const double margin = kStartGoalClearance_m;
    if (p.x() < t.min_m.x() + margin || p.x() > t.max_m.x() - margin || p.y() < t.min_m.y() + margin ||
        p.y() > t.max_m.y() - margin) {
      c.Fail(key, fmt::format("{} is outside the terrain [{:g}, {:g}] x [{:g}, {:g}] (with a {:g} m margin)",
                              FormatPoint(p), t.min_m.x(), t.max_m.x(), t.min_m.y(), t.max_m.y(), margin));
    }
    auto fail_inside = [&](const std::string& what, double distance) {
      c.Fail(key, fmt::format("{} is inside or too close to {}: {:.2f} m from it, needs at least {:g} m "
                              "(vehicle half-width 0.35 m + 0.1 m)",
                              FormatPoint(p), what, distance, margin));
    };
    for (const SolidObstacle& s : world_->solids) {
      const double d = DistanceToPolygon(SolidFootprint(s), p);
      if (d < margin) fail_inside(fmt::format("obstacle '{}'", s.name), d);
    }
    for (const VegetationPatch& v : world_->vegetation) {
      if (v.passable) continue;
      const double d = DistanceToPolygon(v.polygon, p);
      if (d < margin) fail_inside(fmt::format("impassable vegetation '{}'", v.name), d);
    }
    for (const GroundRegion& g : t.regions) {
      if (world_->materials[g.material_id].true_class != TrueClass::kObstacle) continue;
      const double d = DistanceToPolygon(g.polygon, p);
      if (d < margin) fail_inside(fmt::format("a region of obstacle material '{}'", g.material), d);
    }
  }

  std::string file_;
  World* world_ = nullptr;
  std::vector<std::string> declared_;
};

}  // namespace

const std::vector<Material>& BuiltinMaterials() {
  static const std::vector<Material> builtins = MakeBuiltins();
  return builtins;
}

const std::vector<std::string>& WorldTextureNames() {
  static const std::vector<std::string> names = {"dirt",   "road",  "mown_grass", "field_grass", "leaf_litter",
                                                 "tall_grass", "brush", "bark",   "canopy",      "fence",
                                                 "rock",   "wall",  "bale"};
  return names;
}

World LoadWorld(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  return Decoder(path).Decode(root);
}

World LoadWorldFromString(const std::string& yaml_text, const std::string& file) {
  YamlMap root = YamlMap::LoadString(yaml_text, file);
  return Decoder(file).Decode(root);
}

std::string ResolveWorldPath(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const bool bare = name_or_path.find('/') == std::string::npos && fs::path(name_or_path).extension() != ".yaml";
  if (bare && !name_or_path.empty()) return (fs::path(DataDir()) / "worlds" / (name_or_path + ".yaml")).string();
  return name_or_path;
}

}  // namespace lagr::sim
