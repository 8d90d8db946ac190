#include "sim/render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>

#include "sim/render/gl_context.h"
#include "sim/render/procedural_texture.h"
#include "sim/render/render_scene.h"
#include "sim/render/render_shaders.h"
#include "sim/truth/ground_truth.h"

namespace lagr::sim {
namespace {

#ifndef GL_TEXTURE_MAX_ANISOTROPY
#define GL_TEXTURE_MAX_ANISOTROPY 0x84FE
#endif

const void* Offset(size_t bytes) { return reinterpret_cast<const void*>(bytes); }

// Texture units of the shadow map and of the ground's baked visibility (0, 1,
// 3 and 4 hold the material textures, the ground ids, the jitter field and the
// true classes).
constexpr int kShadowUnit = 5;
constexpr int kGroundVisUnit = 6;

// Under a full overcast, the share of the sun's direct light that reaches a
// level surface as the sky's diffuse light (the rest is absorbed and sent back
// up by the clouds): an overcast day is dimmer than a clear one.
constexpr double kOvercastSkyShare = 0.6;

// Projection of the OpenCV pinhole camera into GL clip space, with pixel centres
// at integer (u, v) and rows top-down in the image (so GL's bottom-up rows flip
// on read-back). Acts on camera-frame points (x right, y down, z forward).
Eigen::Matrix4d PinholeProjection(const PinholeIntrinsics& K, double n, double f) {
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  const double W = K.width, H = K.height;
  P(0, 0) = 2 * K.fx_px / W;
  P(0, 2) = (2 * K.cx_px + 1) / W - 1;
  P(1, 1) = -2 * K.fy_px / H;
  P(1, 2) = 1 - (2 * K.cy_px + 1) / H;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = 1;
  return P;
}

// The six frustum planes (a, b, c, d) with a*x + b*y + c*z + d >= 0 inside.
std::array<Eigen::Vector4d, 6> FrustumPlanes(const Eigen::Matrix4d& M) {
  std::array<Eigen::Vector4d, 6> planes;
  for (int k = 0; k < 3; ++k) {
    planes[2 * k] = (M.row(3) + M.row(k)).transpose();
    planes[2 * k + 1] = (M.row(3) - M.row(k)).transpose();
  }
  return planes;
}

bool BoxVisible(const std::array<Eigen::Vector4d, 6>& planes, const Eigen::AlignedBox3f& box) {
  for (const auto& p : planes) {
    const Eigen::Vector3d far_corner(p.x() >= 0 ? box.max().x() : box.min().x(), p.y() >= 0 ? box.max().y() : box.min().y(),
                                     p.z() >= 0 ? box.max().z() : box.min().z());
    if (p.head<3>().dot(far_corner) + p.w() < 0) return false;
  }
  return true;
}

double HorizontalDistance(const Eigen::AlignedBox3f& box, const Eigen::Vector3d& p) {
  const double dx = std::max({0.0, box.min().x() - p.x(), p.x() - box.max().x()});
  const double dy = std::max({0.0, box.min().y() - p.y(), p.y() - box.max().y()});
  return std::hypot(dx, dy);
}

GLuint MakeTexture2D(GLenum internal, int w, int h, GLenum format, GLenum type, const void* data, GLint filter, GLint wrap) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, type, data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  if (filter == GL_LINEAR_MIPMAP_LINEAR) glGenerateMipmap(GL_TEXTURE_2D);
  return t;
}

// Where a program keeps the shadow caster's uniforms (render_shaders.cc
// LAGR_CASTER).
struct CasterUniforms {
  GLint enabled = -1, center = -1, normals = -1, reach = -1, R_BW = -1, face = -1, inv_dir = -1, soft = -1;
  static CasterUniforms Of(GLuint p) {
    return {glGetUniformLocation(p, "u_caster"),         glGetUniformLocation(p, "u_caster_center"),
            glGetUniformLocation(p, "u_caster_normals"), glGetUniformLocation(p, "u_caster_reach"),
            glGetUniformLocation(p, "u_caster_R_BW"),    glGetUniformLocation(p, "u_caster_face"),
            glGetUniformLocation(p, "u_caster_inv_dir"), glGetUniformLocation(p, "u_caster_soft")};
  }
};

}  // namespace

const Settings<RendererOptions>& RendererOptions::Declaration() {
  using O = RendererOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive();
    Settings<O> s("renderer", "the off-screen renderer (code defaults, not in any file)");
    s.Field("near_m", &O::near_m, pos, "m", "near clip plane");
    s.Field("far_m", &O::far_m, pos, "m", "far clip plane; beyond it is sky; beyond `near_m`");
    s.Field("texture_size_px", &O::texture_size_px, Range::Closed(16, 2048), "px", "procedural texture side",
            IntRule::PowerOfTwo());
    s.Field("ground_texture_m", &O::ground_texture_m, pos, "m", "one ground texture tile spans this");
    s.Field("solid_texture_m", &O::solid_texture_m, pos, "m", "one texture tile on solids spans this");
    s.Field("ground_jitter_wavelength_m", &O::ground_jitter_wavelength_m, pos, "m",
            "scale of ground colour variation");
    s.Field("ambient", &O::ambient, Range::Closed(0, 1), "", "ambient share of the light");
    s.Field("terrain_chunk_cells", &O::terrain_chunk_cells, Range::Closed(1, 256), "cells",
            "terrain chunk side in grid cells", IntRule::PowerOfTwo());
    s.Field("terrain_lod_pixel_edge", &O::terrain_lod_pixel_edge, pos, "px",
            "coarsest on-screen triangle edge a chunk may have");
    s.Field("vegetation_tile_m", &O::vegetation_tile_m, pos, "m", "blade tile side");
    s.Field("grass_full_detail_m", &O::grass_full_detail_m, pos, "m", "tiles nearer than this draw every blade");
    s.Field("cored_full_detail_m", &O::cored_full_detail_m, pos, "m",
            "the same for patches with an opaque core (thinning would show the core)");
    s.Field("grass_min_fraction", &O::grass_min_fraction, Range::LeftOpen(0, 1), "",
            "the thinnest a distant tile gets");
    s.Field("max_blades", &O::max_blades, Range::Positive(), "blades", "densities are thinned beyond this");
    s.Field("draw_vegetation", &O::draw_vegetation, "draw grass and brush blades");
    s.Section(&O::vegetation_cores);
    s.Field("shadow_map_px", &O::shadow_map_px, Range::Closed(256, 8192), "px",
            "shadow map side, and the baked ground visibility's along the terrain's longer side, when the "
            "lighting has shadows",
            IntRule::PowerOfTwo());
    s.Field("shadow_softness_m", &O::shadow_softness_m, Range::Closed(0, 1), "m",
            "width of a shadow's soft edge on the ground");
    s.Field("shadow_bias_m", &O::shadow_bias_m, Range::Closed(0, 1), "m", "depth bias against self-shadowing");
    s.Field("ground_shadow_fragment_m", &O::ground_shadow_fragment_m, Range::Closed(0, 1000), "m",
            "terrain chunks nearer the eye than this read the ground's static shadow per pixel; farther ones per "
            "vertex, averaged over their triangles");
    s.Rules([](const O& o, const SettingsRules& r) {
      r.Require(o.far_m > o.near_m, fmt::format("far_m ({}) must exceed near_m ({})", o.far_m, o.near_m));
    });
    return s;
  }();
  return s;
}

void RendererOptions::Validate() const { Declaration().Validate(*this); }

struct Renderer::Gpu {
  // Programs and their uniform locations. The lit programs come in one set
  // per ShadowCode (render_shaders.h), indexed by it; `base` is the set a
  // light uses where the caster's shadow cannot fall, `near_caster` where it
  // may (the same set when the light has no shadows).
  // The terrain comes twice (GroundShadowRead): `terrain` reads the ground's
  // baked visibility per vertex, `terrain_near_eye` per fragment.
  struct LitPrograms {
    GLuint terrain = 0, terrain_near_eye = 0, blade = 0, solid = 0;
    GLint terrain_vis_level = -1;  // terrain's u_ground_vis_level, set per chunk; -1 where compiled out
    std::array<GLuint, 4> All() const { return {terrain, terrain_near_eye, blade, solid}; }
  };
  std::array<LitPrograms, kShadowCodeCount> lit;
  LitPrograms base, near_caster;
  GLuint sky_program = 0;
  GLuint ground_vis_program = 0;
  GLuint blade_vis_program = 0;
  void UseLitPrograms(bool shadows) {
    base = lit[static_cast<int>(shadows ? ShadowCode::kMap : ShadowCode::kNone)];
    near_caster = lit[static_cast<int>(shadows ? ShadowCode::kMapAndCaster : ShadowCode::kNone)];
  }
  const LitPrograms& ProgramsFor(bool near) const { return near ? near_caster : base; }
  // The caster's uniforms in each lit program with the caster test (it is
  // compiled out of the others), set per view: looked up once.
  std::array<std::pair<GLuint, CasterUniforms>, 4> caster_uniforms;
  // Where the caster's shadow may fall in the views drawn next (ApplyCaster):
  // a world box outside which the caster test gives exactly 1; empty without
  // a caster or without shadows, so nothing is near it when `base` and
  // `near_caster` are the same set.
  Eigen::AlignedBox3f caster_region;
  bool NearCaster(const Eigen::AlignedBox3f& box) const { return !caster_region.isEmpty() && caster_region.intersects(box); }
  // Geometry.
  GLuint terrain_vao = 0, terrain_vbo = 0, terrain_ibo = 0;
  GLuint blade_vao = 0, blade_vbo = 0;
  // Each blade's static sun visibility at its three levels, baked per sun
  // (BakeBladeVisibility) into blade_visibility, which blade_vao reads as an
  // instance attribute; blade_bake_vao has the blades without it.
  GLuint blade_visibility = 0, blade_bake_vao = 0;
  GLsizei blade_count = 0;
  GLuint solid_vao = 0, solid_vbo = 0, solid_ibo = 0, solid_instances = 0;
  GLuint sky_vao = 0;
  // Textures.
  GLuint texture_array = 0, ground_ids = 0, jitter_field = 0, true_classes = 0;
  // Draw targets (one framebuffer each), made and resized on demand, with
  // what was drawn into each and not yet read back.
  struct Target {
    GLuint fbo = 0, color_rb = 0, label_rb = 0, depth_rb = 0;
    int width = 0, height = 0;
    bool drawn = false;
    RenderOutputs outputs;
  };
  std::vector<Target> targets;
  bool AnyInFlight() const {
    return std::any_of(targets.begin(), targets.end(), [](const Target& t) { return t.drawn; });
  }

  TerrainMesh terrain;
  VegetationScene vegetation;
  UnitMeshes unit_meshes;
  SolidScene solids;
  std::vector<Eigen::AlignedBox3f> solid_boxes;  // per instance, SolidBox
  std::vector<uint32_t> patch_layer;     // texture layer per vegetation patch
  std::vector<uint32_t> patch_material;  // material id per vegetation patch
  std::vector<uint32_t> patch_class;     // TrueClass per vegetation patch
  Eigen::Vector2f grid_min = Eigen::Vector2f::Zero();
  float grid_res = 0.2f;
  Eigen::Vector2f true_min = Eigen::Vector2f::Zero();  // the true map's south-west corner
  float true_cell = 0.2f;
  std::vector<uint8_t> rgba, depth_scratch;
  std::vector<uint16_t> label_scratch;
  std::vector<float> depth_buffer;
  std::vector<std::pair<double, size_t>> draw_order;
  int core_boxes = 0;

  // Light, and the shadow map of the static scene for its sun.
  Lighting lighting;
  Eigen::AlignedBox3f scene_box;  // everything drawn, world frame
  Eigen::AlignedBox3f terrain_box;  // the terrain, world frame
  GLuint shadow_fbo = 0, shadow_map = 0;
  // The terrain's sun visibility from the shadow map, baked per sun over x, y
  // (square texels, as fine as the map's) and mipmapped, which the terrain
  // shader samples instead of the map.
  GLuint ground_vis_fbo = 0, ground_vis = 0;
  float ground_vis_texel_m = 1.0f;  // its level 0's texel side
  // The ground visibility's level whose texels match a terrain level of
  // detail's triangles (its vertex spacing), for the per-vertex read.
  float GroundVisLevel(int lod) const {
    return std::max(0.0f, std::log2(static_cast<float>(1 << lod) * grid_res / ground_vis_texel_m));
  }
  bool shadow_map_valid = false;
  Eigen::Vector3d shadow_sun_dir_W = Eigen::Vector3d::Zero();  // the sun the map was drawn for
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();
  Eigen::Vector2f shadow_step = Eigen::Vector2f::Zero();
  float shadow_bias = 0.0f;

  // The scene's textures on their units, for a view or the shadow map (which
  // is the target of its own pass: `with_shadow_map` false leaves its unit and
  // the ground visibility's empty).
  void BindSceneTextures(bool with_shadow_map) const {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_array);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, ground_ids);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, jitter_field);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, true_classes);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, with_shadow_map ? shadow_map : 0);
    glActiveTexture(GL_TEXTURE0 + kGroundVisUnit);
    glBindTexture(GL_TEXTURE_2D, with_shadow_map ? ground_vis : 0);
    glActiveTexture(GL_TEXTURE0);
  }

  // A solid instance's world box (its footprint's circumscribed circle).
  Eigen::AlignedBox3f SolidBox(const SolidInstance& i) const {
    const float r = 0.5f * std::hypot(i.size_layer[0], i.size_layer[1]);
    const Eigen::Vector3f base(i.center_yaw[0], i.center_yaw[1], i.center_yaw[2]);
    return {base - Eigen::Vector3f(r, r, 0.0f), base + Eigen::Vector3f(r, r, i.size_layer[2])};
  }

  // Every solid instance, in order, with the solid programs' view already
  // set: runs of instances near the caster with `near_caster`'s program, the
  // rest with `base`'s. Returns how many were drawn; counts the draw calls
  // with the caster test in `caster_draws`.
  int DrawSolidBatches(int& caster_draws) const {
    glBindVertexArray(solid_vao);
    int drawn = 0;
    GLuint in_use = 0;
    for (const SolidBatch& b : solids.batches) {
      const UnitMeshes::Range& r = unit_meshes.ranges[static_cast<int>(b.mesh)];
      for (uint32_t first = b.first, end = b.first + b.count; first < end;) {
        const bool near = NearCaster(solid_boxes[first]);
        uint32_t last = first + 1;
        while (last < end && NearCaster(solid_boxes[last]) == near) ++last;
        const GLuint p = ProgramsFor(near).solid;
        if (p != in_use) glUseProgram(in_use = p);
        glDrawElementsInstancedBaseVertexBaseInstance(GL_TRIANGLES, static_cast<GLsizei>(r.index_count),
                                                      GL_UNSIGNED_INT, Offset(r.first_index * sizeof(uint32_t)),
                                                      static_cast<GLsizei>(last - first), r.base_vertex, first);
        caster_draws += near;
        first = last;
      }
      drawn += static_cast<int>(b.count);
    }
    return drawn;
  }

  // Every terrain chunk at its finest level, with the current program.
  void DrawFinestTerrain() const {
    glBindVertexArray(terrain_vao);
    for (const TerrainMesh::Chunk& c : terrain.chunks) {
      glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(c.count[0]), GL_UNSIGNED_INT,
                               Offset(c.first[0] * sizeof(uint32_t)), c.base_vertex[0]);
    }
    glBindVertexArray(0);
  }

  // The shadow map's uniforms (render_shaders.cc LAGR_SHADOW) of program `p`,
  // which must be in use: the map as last drawn.
  void SetShadowUniforms(GLuint p, bool shadows) const {
    glUniform1i(glGetUniformLocation(p, "u_shadows"), shadows ? 1 : 0);
    glUniformMatrix4fv(glGetUniformLocation(p, "u_light_view_proj"), 1, GL_FALSE, light_view_proj.data());
    glUniform2fv(glGetUniformLocation(p, "u_shadow_step"), 1, shadow_step.data());
    glUniform1f(glGetUniformLocation(p, "u_shadow_bias"), shadow_bias);
  }

  // Sets every program's light uniforms, redrawing the shadow map first when
  // it is needed for a sun it was not drawn for.
  void ApplyLighting(const Lighting& l, const RendererOptions& options) {
    lighting = l;
    UseLitPrograms(l.shadows);
    const Eigen::Vector3d sun_W = l.sun_dir_W();
    if (l.shadows && (!shadow_map_valid || sun_W != shadow_sun_dir_W)) DrawShadowMap(sun_W, options);
    const bool plain = !l.shadows && l.sky_brightness == 1.0 && l.overcast == 0.0 && l.sky_color_rgb == Eigen::Vector3d::Ones();
    const double a = options.ambient;
    const Eigen::Vector3f sky = (l.sky_color_rgb * l.sky_brightness * (a + l.overcast * (1.0 - a) * kOvercastSkyShare)).cast<float>();
    const Eigen::Vector3f sun = Eigen::Vector3f::Constant(static_cast<float>((1.0 - l.overcast) * (1.0 - a)));
    const Eigen::Vector3f sun_dir = sun_W.cast<float>();
    for (const LitPrograms& set : lit) {
      for (GLuint p : set.All()) {
        glUseProgram(p);
        glUniform3fv(glGetUniformLocation(p, "u_sun_dir"), 1, sun_dir.data());
        glUniform1i(glGetUniformLocation(p, "u_plain_light"), plain ? 1 : 0);
        glUniform3fv(glGetUniformLocation(p, "u_sky_light"), 1, sky.data());
        glUniform3fv(glGetUniformLocation(p, "u_sun_light"), 1, sun.data());
        SetShadowUniforms(p, l.shadows);
      }
    }
    glUseProgram(sky_program);
    glUniform3fv(glGetUniformLocation(sky_program, "u_sun_dir"), 1, sun_dir.data());
    glUniform1f(glGetUniformLocation(sky_program, "u_sky_brightness"), static_cast<float>(l.sky_brightness));
    glUniform1f(glGetUniformLocation(sky_program, "u_overcast"), static_cast<float>(l.overcast));
    glUseProgram(0);
  }

  // The shadow caster's uniforms (render_shaders.cc LAGR_CASTER) and region
  // for the views drawn next, or none. Uniforms are taken at each draw call,
  // so views in flight keep theirs.
  void ApplyCaster(const std::optional<ShadowCaster>& caster, const RendererOptions& options) {
    caster_region.setEmpty();
    if (!caster || !lighting.shadows) {
      for (const auto& [p, u] : caster_uniforms) {
        glUseProgram(p);
        glUniform1i(u.enabled, 0);
      }
      return;
    }
    const Eigen::Vector3d s = lighting.sun_dir_W().normalized();
    const Eigen::Matrix3d R_WB = caster->X_WB.linear();
    const Eigen::Vector3d& h = caster->half_extents_m;
    // The outline's side normals; one is degenerate when the sun lies along
    // a box axis, and then repeats another (the outline is a rectangle).
    Eigen::Matrix3d normals;
    std::array<bool, 3> valid{};
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d n = s.cross(R_WB.col(j));
      valid[j] = n.norm() > 1e-6;
      normals.col(j) = valid[j] ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    }
    for (int j = 0; j < 3; ++j) {
      if (!valid[j]) normals.col(j) = normals.col((j + 1) % 3);
    }
    Eigen::Vector3d reach;
    for (int j = 0; j < 3; ++j) reach[j] = (normals.col(j).transpose() * R_WB).cwiseAbs().dot(h);
    const Eigen::Matrix3d R_BW = R_WB.transpose();
    const Eigen::Vector3d d_B = R_BW * s;
    Eigen::Vector3d face, inv_dir;
    for (int i = 0; i < 3; ++i) {
      face[i] = d_B[i] < 0 ? -h[i] : h[i];
      // A sun square to an axis never leaves that slab: a huge exit distance.
      inv_dir[i] = std::abs(d_B[i]) > 1e-9 ? 1.0 / d_B[i] : 1e9;
    }
    const Eigen::Vector3f center = caster->X_WB.translation().cast<float>(), reach_f = reach.cast<float>();
    const Eigen::Vector3f face_f = face.cast<float>(), inv_dir_f = inv_dir.cast<float>();
    const Eigen::Matrix3f normals_f = normals.cast<float>(), R_BW_f = R_BW.cast<float>();
    // Half the soft edge: the shadow map's width (smoothstep needs it positive).
    const float soft = static_cast<float>(std::max(0.5 * options.shadow_softness_m, 1e-4));
    caster_region = CasterRegion(*caster, s, soft);
    for (const auto& [p, u] : caster_uniforms) {
      glUseProgram(p);
      glUniform1i(u.enabled, 1);
      glUniform3fv(u.center, 1, center.data());
      glUniformMatrix3fv(u.normals, 1, GL_FALSE, normals_f.data());
      glUniform3fv(u.reach, 1, reach_f.data());
      glUniformMatrix3fv(u.R_BW, 1, GL_FALSE, R_BW_f.data());
      glUniform3fv(u.face, 1, face_f.data());
      glUniform3fv(u.inv_dir, 1, inv_dir_f.data());
      glUniform1f(u.soft, soft);
    }
  }

  // Where the caster test can give less than exactly 1: within `soft` of
  // the box's outline seen along the sun and at most `soft` ahead of the box
  // toward it. That lies inside the box grown by twice `soft` in its own
  // axes, swept away from the sun down to the scene's floor: growing a box
  // by e in its axes pushes each side of its outline out by at least e,
  // since the side's normal lies in the plane of two of them. A margin covers rounding and blades drawn wider than their
  // tile's box allows (distant tiles, thinned). A sun at or below the
  // horizon gets the whole scene.
  Eigen::AlignedBox3f CasterRegion(const ShadowCaster& caster, const Eigen::Vector3d& sun_W, float soft) const {
    if (sun_W.z() < 1e-3) return scene_box;
    const Eigen::Vector3d grown_half = caster.half_extents_m + Eigen::Vector3d::Constant(2.0 * soft + 0.3);
    Eigen::AlignedBox3d grown;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d c_B((corner & 1) ? grown_half.x() : -grown_half.x(),
                                (corner & 2) ? grown_half.y() : -grown_half.y(),
                                (corner & 4) ? grown_half.z() : -grown_half.z());
      grown.extend(caster.X_WB * c_B);
    }
    const double sweep_m = (grown.max().z() - static_cast<double>(scene_box.min().z())) / sun_W.z() + 0.3;
    Eigen::AlignedBox3d region = grown;
    region.extend(grown.min() - sweep_m * sun_W);
    region.extend(grown.max() - sweep_m * sun_W);
    return region.cast<float>();
  }

  // The static scene's depth seen from the sun: an orthographic view along
  // -sun_W fitted to the scene's box, every blade and the finest terrain.
  void DrawShadowMap(const Eigen::Vector3d& sun_W, const RendererOptions& options) {
    const int n = options.shadow_map_px;
    if (shadow_fbo == 0) {
      glGenFramebuffers(1, &shadow_fbo);
      glGenTextures(1, &shadow_map);
      glBindTexture(GL_TEXTURE_2D, shadow_map);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_map, 0);
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
      const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error(fmt::format("shadow framebuffer incomplete: 0x{:x}", status));
      }
    }
    // Light frame L: z toward the sun, x level.
    const Eigen::Vector3d z = sun_W.normalized();
    const Eigen::Vector3d up = std::abs(z.z()) > 0.999 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d x = up.cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d R_LW;
    R_LW.row(0) = x.transpose();
    R_LW.row(1) = y.transpose();
    R_LW.row(2) = z.transpose();
    const Eigen::AlignedBox3d box = scene_box.cast<double>();
    const Eigen::Vector3d center = box.center();
    Eigen::AlignedBox3d box_L;
    for (int k = 0; k < 8; ++k) box_L.extend(R_LW * (box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - center));
    const Eigen::Vector3d lo = box_L.min() - Eigen::Vector3d::Constant(0.5), hi = box_L.max() + Eigen::Vector3d::Constant(0.5);
    Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
    V.topLeftCorner<3, 3>() = R_LW;
    V.topRightCorner<3, 1>() = -R_LW * center;
    // Depth 0 nearest the sun (highest z in L), 1 farthest.
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    P(0, 0) = 2 / (hi.x() - lo.x());
    P(0, 3) = -(hi.x() + lo.x()) / (hi.x() - lo.x());
    P(1, 1) = 2 / (hi.y() - lo.y());
    P(1, 3) = -(hi.y() + lo.y()) / (hi.y() - lo.y());
    P(2, 2) = -2 / (hi.z() - lo.z());
    P(2, 3) = 2 * hi.z() / (hi.z() - lo.z()) - 1;
    const Eigen::Matrix4d M = P * V;
    light_view_proj = M.cast<float>();
    shadow_step = Eigen::Vector2f(static_cast<float>(options.shadow_softness_m / (hi.x() - lo.x())),
                                  static_cast<float>(options.shadow_softness_m / (hi.y() - lo.y())));
    shadow_bias = static_cast<float>(options.shadow_bias_m / (hi.z() - lo.z()));

    const Eigen::Matrix4f view_proj = light_view_proj;
    BindSceneTextures(false);  // the map is the target: no program samples it meanwhile
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glViewport(0, 0, n, n);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    const GLfloat clear_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &clear_depth);
    // Depth alone, with the programs without the caster.
    caster_region.setEmpty();
    for (GLuint p : {base.terrain_near_eye, base.blade, base.solid}) {
      glUseProgram(p);
      glUniform1i(glGetUniformLocation(p, "u_shadows"), 0);
      glUniform1i(glGetUniformLocation(p, "u_plain_light"), 1);
      glUniformMatrix4fv(glGetUniformLocation(p, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    }
    int caster_draws = 0;
    DrawSolidBatches(caster_draws);
    glUseProgram(base.blade);
    glUniform1f(glGetUniformLocation(base.blade, "u_width_scale"), 1.0f);
    glBindVertexArray(blade_vao);
    for (const VegetationTile& t : vegetation.tiles) {
      glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 5, static_cast<GLsizei>(t.count), t.first);
    }
    glUseProgram(base.terrain_near_eye);
    DrawFinestTerrain();
    glUseProgram(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    BakeGroundVisibility(n);
    BakeBladeVisibility();
    glFinish();
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} while drawing the shadow map", err));
    shadow_map_valid = true;
    shadow_sun_dir_W = sun_W;
  }

  // The terrain's sun visibility, as its fragments would look it up in the
  // shadow map, drawn from straight above at the finest terrain into an 8-bit
  // x, y texture of n texels along the terrain's longer side, then
  // mipmapped. Needs the shadow map drawn and its uniforms set.
  void BakeGroundVisibility(int n) {
    const Eigen::Vector2f lo = terrain_box.min().head<2>(), extent = terrain_box.sizes().head<2>();
    const float texel_m = extent.maxCoeff() / static_cast<float>(n);
    ground_vis_texel_m = texel_m;
    const int w = std::max(1, static_cast<int>(std::ceil(extent.x() / texel_m)));
    const int h = std::max(1, static_cast<int>(std::ceil(extent.y() / texel_m)));
    const Eigen::Vector2f scale(1.0f / (static_cast<float>(w) * texel_m), 1.0f / (static_cast<float>(h) * texel_m));
    if (ground_vis_fbo == 0) {
      glGenFramebuffers(1, &ground_vis_fbo);
      // Bilinear within the nearest level, as the material textures: half
      // trilinear's reads, and visibility is smooth enough not to show the
      // step between levels. The levels below 0 come with each bake.
      ground_vis = MakeTexture2D(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE, nullptr, GL_LINEAR_MIPMAP_NEAREST,
                                 GL_CLAMP_TO_EDGE);
      glBindFramebuffer(GL_FRAMEBUFFER, ground_vis_fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ground_vis, 0);
      const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error(fmt::format("ground visibility framebuffer incomplete: 0x{:x}", status));
      }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, shadow_map);
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, ground_vis_fbo);
    const GLenum buffer = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &buffer);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(ground_vis_program);
    SetShadowUniforms(ground_vis_program, true);
    const LitPrograms& map = lit[static_cast<int>(ShadowCode::kMap)];
    const LitPrograms& map_caster = lit[static_cast<int>(ShadowCode::kMapAndCaster)];
    for (GLuint p : {ground_vis_program, map.terrain, map.terrain_near_eye, map_caster.terrain,
                     map_caster.terrain_near_eye}) {
      glUseProgram(p);
      glUniform2fv(glGetUniformLocation(p, "u_ground_vis_min"), 1, lo.data());
      glUniform2fv(glGetUniformLocation(p, "u_ground_vis_scale"), 1, scale.data());
    }
    glUseProgram(ground_vis_program);
    const GLfloat lit[4] = {1, 1, 1, 1};
    glClearBufferfv(GL_COLOR, 0, lit);
    DrawFinestTerrain();
    glUseProgram(0);
    glEnable(GL_DEPTH_TEST);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, ground_vis);
    glGenerateMipmap(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // Each blade's sun visibility at its three levels, as the blade shader
  // would look it up in the shadow map: one point per blade instance through
  // transform feedback, nothing rasterized. Needs the shadow map drawn.
  void BakeBladeVisibility() {
    if (blade_count == 0) return;
    glUseProgram(blade_vis_program);
    SetShadowUniforms(blade_vis_program, true);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, shadow_map);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(blade_bake_vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, blade_visibility);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArraysInstanced(GL_POINTS, 0, 1, blade_count);
    glEndTransformFeedback();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glDisable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(0);
    glActiveTexture(GL_TEXTURE0 + kShadowUnit);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glUseProgram(0);
  }

  Target& EnsureTarget(int slot, int w, int h) {
    if (slot >= static_cast<int>(targets.size())) targets.resize(static_cast<std::size_t>(slot) + 1);
    Target& t = targets[static_cast<std::size_t>(slot)];
    if (w == t.width && h == t.height) return t;
    if (t.fbo == 0) {
      glGenFramebuffers(1, &t.fbo);
      glGenRenderbuffers(1, &t.color_rb);
      glGenRenderbuffers(1, &t.label_rb);
      glGenRenderbuffers(1, &t.depth_rb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, t.color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, t.label_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RG16UI, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, t.label_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_rb);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error(fmt::format("framebuffer incomplete: 0x{:x}", status));
    t.width = w;
    t.height = h;
    return t;
  }
};

Renderer::Renderer(const World& world, const Heightfield& hf, const RendererOptions& options)
    : options_(options), context_(std::make_unique<GlContext>()), gpu_(std::make_unique<Gpu>()) {
  options_.Validate();
  Gpu& g = *gpu_;
  const auto gl = LockGl();
  context_->MakeCurrent();

  for (int code = 0; code < kShadowCodeCount; ++code) {
    Gpu::LitPrograms& l = g.lit[code];
    l.terrain = CompileProgram(kTerrainShader, static_cast<ShadowCode>(code), GroundShadowRead::kPerVertex);
    l.terrain_near_eye = CompileProgram(kTerrainShader, static_cast<ShadowCode>(code), GroundShadowRead::kPerFragment);
    l.terrain_vis_level = glGetUniformLocation(l.terrain, "u_ground_vis_level");
    l.blade = CompileProgram(kBladeShader, static_cast<ShadowCode>(code));
    l.solid = CompileProgram(kSolidShader, static_cast<ShadowCode>(code));
  }
  const Gpu::LitPrograms& with_caster = g.lit[static_cast<int>(ShadowCode::kMapAndCaster)];
  g.caster_uniforms = {{{with_caster.terrain, CasterUniforms::Of(with_caster.terrain)},
                        {with_caster.terrain_near_eye, CasterUniforms::Of(with_caster.terrain_near_eye)},
                        {with_caster.blade, CasterUniforms::Of(with_caster.blade)},
                        {with_caster.solid, CasterUniforms::Of(with_caster.solid)}}};
  g.sky_program = CompileProgram(kSkyShader, ShadowCode::kNone);
  g.ground_vis_program = CompileProgram(kGroundVisibilityShader, ShadowCode::kMap);
  g.blade_vis_program =
      CompileProgram(kBladeVisibilityShader, ShadowCode::kMap, GroundShadowRead::kPerVertex, "v_sun_visibility");

  // Textures: one layer per material, then the canopy layer.
  const int n_materials = static_cast<int>(world.materials.size());
  // Canopies look and label as the world's "canopy" material when it has one.
  std::optional<uint16_t> canopy_material;
  for (const Material& m : world.materials) {
    if (m.name == "canopy") canopy_material = m.id;
  }
  const int canopy_layer = canopy_material ? *canopy_material : n_materials;
  const int layers = n_materials + 1;
  const int ts = options_.texture_size_px;
  glGenTextures(1, &g.texture_array);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.texture_array);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB8, ts, ts, layers, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  for (int m = 0; m < layers; ++m) {
    std::string kind = "canopy";
    Eigen::Vector3d color(0.22, 0.36, 0.14);
    if (m < n_materials) {
      kind = world.materials[m].texture.empty() ? "road" : world.materials[m].texture;
      color = world.materials[m].color_rgb;
    }
    const ImageRgb8 tex = GenerateTexture(kind, color, MixSeed(world.course.seed, 0x7E40 + m), ts);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, m, ts, ts, 1, GL_RGB, GL_UNSIGNED_BYTE, tex.data.data());
  }
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  // Bilinear within the nearest mip level: half the texel reads of trilinear.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);

  // Per heightfield vertex: (material id, 0, colour jitter x 1000, 0), one
  // integer fetch per terrain fragment.
  std::vector<uint16_t> ground(static_cast<size_t>(hf.nx()) * hf.ny() * 4, 0);
  for (size_t i = 0; i < hf.vertex_materials().size(); ++i) {
    const Material& m = world.materials.at(hf.vertex_materials()[i]);
    ground[i * 4 + 0] = m.id;
    ground[i * 4 + 2] = static_cast<uint16_t>(std::lround(std::clamp(m.color_jitter, 0.0, 1.0) * 1000));
  }
  // One truth: a ground pixel's class is the true map's class of the cell it
  // lies in (its material, slope, impassable vegetation, solid footprints), not
  // its material's alone, so per-pixel labels and the map never disagree about
  // the ground. The map with its code defaults, as the course runner builds it.
  {
    const TrueMap truth = TrueMap::Build(world, hf);
    std::vector<uint8_t> classes(truth.classes().size());
    for (int j = 0; j < truth.height(); ++j) {
      for (int i = 0; i < truth.width(); ++i) {
        classes[static_cast<size_t>(j) * truth.width() + i] =
            static_cast<uint8_t>(PackTrueLabel(truth.cell_class(i, j), truth.cell_cause(i, j)));
      }
    }
    g.true_classes = MakeTexture2D(GL_R8UI, truth.width(), truth.height(), GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                                   classes.data(), GL_NEAREST, GL_CLAMP_TO_EDGE);
    g.true_min = truth.min_m().cast<float>();
    g.true_cell = static_cast<float>(truth.cell_m());
  }
  const ImageRgb8 jitter = GenerateJitterField(MixSeed(world.course.seed, 0x717), 64);
  g.jitter_field = MakeTexture2D(GL_RGB8, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, jitter.data.data(), GL_LINEAR, GL_REPEAT);
  g.ground_ids = MakeTexture2D(GL_RGBA16UI, hf.nx(), hf.ny(), GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, ground.data(),
                               GL_NEAREST, GL_CLAMP_TO_EDGE);
  g.grid_min = hf.min_m().cast<float>();
  g.grid_res = static_cast<float>(hf.resolution_m());

  // Terrain.
  g.terrain = BuildTerrainMesh(hf, options_.terrain_chunk_cells, 0.3);
  glGenVertexArrays(1, &g.terrain_vao);
  glBindVertexArray(g.terrain_vao);
  glGenBuffers(1, &g.terrain_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.terrain_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.terrain.vertices.size() * sizeof(float)), g.terrain.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.terrain_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.terrain_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.terrain.indices.size() * sizeof(uint32_t)), g.terrain.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), Offset(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), Offset(3 * sizeof(float)));
  g.terrain.vertices = {};  // uploaded; keep only the chunk table
  g.terrain.indices = {};

  // Vegetation.
  if (options_.draw_vegetation) {
    g.vegetation = BuildVegetation(world, hf, options_.vegetation_tile_m, options_.max_blades, options_.vegetation_cores);
  }
  for (const VegetationPatch& p : world.vegetation) {
    g.patch_layer.push_back(p.material_id);
    g.patch_material.push_back(p.material_id);
    g.patch_class.push_back(p.passable ? PackTrueLabel(TrueClass::kGround, TrueCause::kGround)
                                       : PackTrueLabel(TrueClass::kObstacle, TrueCause::kVegetation));
  }
  glGenVertexArrays(1, &g.blade_vao);
  glBindVertexArray(g.blade_vao);
  glGenBuffers(1, &g.blade_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.blade_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.vegetation.blades.size() * sizeof(BladeInstance)),
               g.vegetation.blades.empty() ? nullptr : g.vegetation.blades.data(), GL_STATIC_DRAW);
  // The first `count` vec4 attributes of BladeInstance, one per instance, on
  // the VAO bound.
  auto blade_instance_attributes = [&](GLuint count) {
    glBindBuffer(GL_ARRAY_BUFFER, g.blade_vbo);
    for (GLuint a = 0; a < count; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, sizeof(BladeInstance), Offset(a * 4 * sizeof(float)));
      glVertexAttribDivisor(a, 1);
    }
  };
  blade_instance_attributes(3);
  g.blade_count = static_cast<GLsizei>(g.vegetation.blades.size());
  // Left unset: each bake writes it before any view with shadows reads it
  // (the shadow map's depth pass reads it and ignores what it gives).
  glGenBuffers(1, &g.blade_visibility);
  glBindBuffer(GL_ARRAY_BUFFER, g.blade_visibility);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.blade_count) * 3 * static_cast<GLsizeiptr>(sizeof(float)),
               nullptr, GL_STATIC_DRAW);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), Offset(0));
  glVertexAttribDivisor(3, 1);
  glGenVertexArrays(1, &g.blade_bake_vao);
  glBindVertexArray(g.blade_bake_vao);
  blade_instance_attributes(2);  // base and shape: all the bake reads
  g.vegetation.blades = {};

  // Solids.
  g.unit_meshes = BuildUnitMeshes(world.course.seed);
  g.solids = BuildSolids(world, hf, canopy_layer, canopy_material);
  AppendVegetationCores(world, g.vegetation, g.solids);
  g.core_boxes = static_cast<int>(g.vegetation.cores.size());
  g.vegetation.cores = {};
  glGenVertexArrays(1, &g.solid_vao);
  glBindVertexArray(g.solid_vao);
  glGenBuffers(1, &g.solid_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.solid_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.unit_meshes.vertices.size() * sizeof(float)), g.unit_meshes.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), Offset(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), Offset(3 * sizeof(float)));
  glGenBuffers(1, &g.solid_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.solid_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.unit_meshes.indices.size() * sizeof(uint32_t)), g.unit_meshes.indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.solid_instances);
  glBindBuffer(GL_ARRAY_BUFFER, g.solid_instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.solids.instances.size() * sizeof(SolidInstance)),
               g.solids.instances.empty() ? nullptr : g.solids.instances.data(), GL_STATIC_DRAW);
  for (GLuint a = 2; a < 5; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 4, GL_FLOAT, GL_FALSE, sizeof(SolidInstance), Offset((a - 2) * 4 * sizeof(float)));
    glVertexAttribDivisor(a, 1);
  }
  glEnableVertexAttribArray(5);
  glVertexAttribIPointer(5, 2, GL_UNSIGNED_INT, sizeof(SolidInstance), Offset(12 * sizeof(float)));
  glVertexAttribDivisor(5, 1);

  glGenVertexArrays(1, &g.sky_vao);  // a core profile needs a bound VAO even for gl_VertexID draws
  glBindVertexArray(0);

  // What the shadow map must cover: everything drawn.
  for (const TerrainMesh::Chunk& c : g.terrain.chunks) g.terrain_box.extend(c.box);
  g.scene_box = g.terrain_box;
  for (const VegetationTile& t : g.vegetation.tiles) g.scene_box.extend(t.box);
  for (const SolidInstance& i : g.solids.instances) g.solid_boxes.push_back(g.SolidBox(i));
  for (const Eigen::AlignedBox3f& b : g.solid_boxes) g.scene_box.extend(b);

  // Constant uniforms.
  auto common = [&](GLuint p) {
    glUseProgram(p);
    glUniform1f(glGetUniformLocation(p, "u_ambient"), static_cast<float>(options_.ambient));
    glUniform1i(glGetUniformLocation(p, "u_textures"), 0);
    glUniform1i(glGetUniformLocation(p, "u_shadow_map"), kShadowUnit);
  };
  for (const Gpu::LitPrograms& l : g.lit) {
    for (GLuint t : {l.terrain, l.terrain_near_eye}) {
      common(t);
      glUniform1i(glGetUniformLocation(t, "u_ground_ids"), 1);
      glUniform1i(glGetUniformLocation(t, "u_jitter_field"), 3);
      glUniform2fv(glGetUniformLocation(t, "u_grid_min"), 1, g.grid_min.data());
      glUniform1f(glGetUniformLocation(t, "u_grid_res"), g.grid_res);
      glUniform1i(glGetUniformLocation(t, "u_true_classes"), 4);
      glUniform1i(glGetUniformLocation(t, "u_ground_vis"), kGroundVisUnit);
      glUniform2fv(glGetUniformLocation(t, "u_true_min"), 1, g.true_min.data());
      glUniform1f(glGetUniformLocation(t, "u_true_cell"), g.true_cell);
      glUniform1f(glGetUniformLocation(t, "u_tex_scale"), static_cast<float>(1.0 / options_.ground_texture_m));
      glUniform1f(glGetUniformLocation(t, "u_jitter_scale"),
                  static_cast<float>(1.0 / (4.0 * options_.ground_jitter_wavelength_m)));
    }
    common(l.blade);
    common(l.solid);
    glUniform1f(glGetUniformLocation(l.solid, "u_tex_scale"), static_cast<float>(1.0 / options_.solid_texture_m));
  }
  for (GLuint p : {g.ground_vis_program, g.blade_vis_program}) {
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "u_shadow_map"), kShadowUnit);
  }
  glUseProgram(0);
  g.ApplyLighting(world.course.lighting, options_);

  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} while building the renderer", err));
}

void Renderer::HoldGlForDraw() {
  if (!gl_.owns_lock()) {
    gl_ = LockGl();
    gl_holder_ = std::this_thread::get_id();
  } else if (std::this_thread::get_id() != gl_holder_) {
    throw std::logic_error("Draw: a renderer's views are drawn and read back on one thread");
  }
}

Renderer::~Renderer() {
  if (!gpu_) return;
  const auto gl = gl_.owns_lock() ? std::move(gl_) : LockGl();  // views left in flight are dropped
  context_->MakeCurrent();
  Gpu& g = *gpu_;
  for (const Gpu::LitPrograms& l : g.lit) {
    for (GLuint p : l.All()) glDeleteProgram(p);
  }
  for (GLuint p : {g.sky_program, g.ground_vis_program, g.blade_vis_program}) glDeleteProgram(p);
  GLuint vaos[] = {g.terrain_vao, g.blade_vao, g.blade_bake_vao, g.solid_vao, g.sky_vao};
  glDeleteVertexArrays(static_cast<GLsizei>(std::size(vaos)), vaos);
  GLuint buffers[] = {g.terrain_vbo,      g.terrain_ibo, g.blade_vbo,      g.blade_visibility,
                      g.solid_vbo,        g.solid_ibo,   g.solid_instances};
  glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
  GLuint textures[] = {g.texture_array, g.ground_ids, g.jitter_field, g.true_classes, g.shadow_map, g.ground_vis};
  glDeleteTextures(static_cast<GLsizei>(std::size(textures)), textures);
  for (GLuint fbo : {g.shadow_fbo, g.ground_vis_fbo}) {
    if (fbo != 0) glDeleteFramebuffers(1, &fbo);
  }
  for (const Gpu::Target& t : g.targets) {
    if (t.fbo == 0) continue;
    GLuint rbs[] = {t.color_rb, t.label_rb, t.depth_rb};
    glDeleteRenderbuffers(3, rbs);
    glDeleteFramebuffers(1, &t.fbo);
  }
}

void Renderer::SetLighting(const Lighting& lighting) {
  if (gpu_->AnyInFlight()) throw std::logic_error("SetLighting: views are in flight");
  if (lighting == gpu_->lighting) return;
  const auto gl = LockGl();
  context_->MakeCurrent();
  gpu_->ApplyLighting(lighting, options_);
}

const Lighting& Renderer::lighting() const { return gpu_->lighting; }

int64_t Renderer::blade_count() const {
  int64_t n = 0;
  for (const VegetationTile& t : gpu_->vegetation.tiles) n += t.count;
  return n;
}

double Renderer::vegetation_thinning() const { return gpu_->vegetation.thinning; }

int64_t Renderer::blades_dropped_for_cores() const { return gpu_->vegetation.blades_dropped; }

int Renderer::vegetation_core_boxes() const { return gpu_->core_boxes; }

RenderedView Renderer::Render(const Eigen::Isometry3d& X_WC, const PinholeIntrinsics& K,
                              const std::optional<Eigen::Vector3d>& lod_origin_W, const RenderOutputs& outputs,
                              const std::optional<ShadowCaster>& caster) {
  Draw(0, X_WC, K, lod_origin_W, outputs, caster);
  return ReadBack(0);
}

void Renderer::Draw(int slot, const Eigen::Isometry3d& X_WC, const PinholeIntrinsics& K,
                    const std::optional<Eigen::Vector3d>& lod_origin_W, const RenderOutputs& outputs,
                    const std::optional<ShadowCaster>& caster) {
  if (K.width <= 0 || K.height <= 0 || K.fx_px <= 0 || K.fy_px <= 0) {
    throw std::invalid_argument(fmt::format("Render: bad intrinsics {}x{} fx {} fy {}", K.width, K.height, K.fx_px, K.fy_px));
  }
  if (slot < 0 || slot >= kMaxDrawSlots) {
    throw std::invalid_argument(fmt::format("Draw: slot {} (0 to {})", slot, kMaxDrawSlots - 1));
  }
  HoldGlForDraw();
  // A draw that fails leaves no view in flight, and gives the lock back if no
  // other view is.
  struct ReleaseIfIdle {
    Renderer& r;
    ~ReleaseIfIdle() {
      if (!r.gpu_->AnyInFlight()) r.gl_.unlock();
    }
  } release_if_idle{*this};
  context_->MakeCurrent();
  Gpu& g = *gpu_;
  if (slot < static_cast<int>(g.targets.size()) && g.targets[static_cast<std::size_t>(slot)].drawn) {
    throw std::logic_error(fmt::format("Draw: slot {} was drawn and not read back", slot));
  }
  Gpu::Target& target = g.EnsureTarget(slot, K.width, K.height);
  stats_ = {};

  const Eigen::Matrix4d view = X_WC.inverse().matrix();
  const Eigen::Matrix4d view_proj_d = PinholeProjection(K, options_.near_m, options_.far_m) * view;
  const Eigen::Matrix4f view_proj = view_proj_d.cast<float>();
  const auto planes = FrustumPlanes(view_proj_d);
  const Eigen::Vector3d eye = lod_origin_W.value_or(X_WC.translation());

  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
  glViewport(0, 0, K.width, K.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  const GLfloat clear_color[4] = {0, 0, 0, 1};
  const GLuint clear_label[4] = {kSkyMaterialId, static_cast<GLuint>(TrueClass::kNone), 0, 0};
  const GLfloat clear_depth = 1.0f;
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, outputs.labels ? GLenum{GL_COLOR_ATTACHMENT1} : GLenum{GL_NONE}};
  glDrawBuffers(2, buffers);
  glClearBufferfv(GL_COLOR, 0, clear_color);
  if (outputs.labels) glClearBufferuiv(GL_COLOR, 1, clear_label);
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);

  g.BindSceneTextures(g.lighting.shadows);
  g.ApplyCaster(caster, options_);

  // Each kind of geometry is drawn with `base`'s program and, where the
  // caster's shadow may fall, `near_caster`'s: both get the view.
  auto set_view = [&](std::initializer_list<GLuint> programs) {
    for (GLuint p : programs) {
      glUseProgram(p);
      glUniformMatrix4fv(glGetUniformLocation(p, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    }
  };

  // Solids first: they occlude the most, and early depth rejects what is behind.
  if (!g.solids.batches.empty()) {
    set_view({g.base.solid, g.near_caster.solid});
    stats_.solid_instances += g.DrawSolidBatches(stats_.caster_draws);
  }

  // Vegetation tiles: culled, thinned with distance.
  if (!g.vegetation.tiles.empty()) {
    set_view({g.base.blade, g.near_caster.blade});
    glBindVertexArray(g.blade_vao);
    // Near to far (ties by index, so the order is deterministic).
    g.draw_order.clear();
    for (size_t k = 0; k < g.vegetation.tiles.size(); ++k) {
      const VegetationTile& t = g.vegetation.tiles[k];
      if (BoxVisible(planes, t.box)) g.draw_order.emplace_back(HorizontalDistance(t.box, eye), k);
    }
    std::sort(g.draw_order.begin(), g.draw_order.end());
    GLuint in_use = 0;
    GLint loc_width = -1, loc_layer = -1, loc_label = -1;
    for (const auto& [d, k] : g.draw_order) {
      const VegetationTile& t = g.vegetation.tiles[k];
      const bool near = g.NearCaster(t.box);
      const GLuint p = g.ProgramsFor(near).blade;
      if (p != in_use) {
        glUseProgram(in_use = p);
        loc_width = glGetUniformLocation(p, "u_width_scale");
        loc_layer = glGetUniformLocation(p, "u_layer");
        loc_label = glGetUniformLocation(p, "u_label");
      }
      stats_.caster_draws += near;
      const double full_m = t.cored ? options_.cored_full_detail_m : options_.grass_full_detail_m;
      const double ratio = full_m / std::max(d, 1e-3);
      const double fraction = std::clamp(ratio * ratio, options_.grass_min_fraction, 1.0);
      const GLsizei count = static_cast<GLsizei>(std::ceil(fraction * t.count));
      glUniform1f(loc_width, static_cast<float>(std::pow(fraction, -0.75)));
      glUniform1f(loc_layer, static_cast<float>(g.patch_layer[t.patch]));
      glUniform2ui(loc_label, g.patch_material[t.patch], g.patch_class[t.patch]);
      glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 5, count, t.first);
      ++stats_.vegetation_tiles_drawn;
      stats_.blades_drawn += count;
    }
  }

  // Terrain chunks: culled, level of detail from the distance.
  set_view({g.base.terrain, g.base.terrain_near_eye, g.near_caster.terrain, g.near_caster.terrain_near_eye});
  glBindVertexArray(g.terrain_vao);
  // Near to far, so early depth rejection spares shading what is hidden.
  g.draw_order.clear();
  for (size_t k = 0; k < g.terrain.chunks.size(); ++k) {
    const TerrainMesh::Chunk& c = g.terrain.chunks[k];
    if (BoxVisible(planes, c.box)) g.draw_order.emplace_back(HorizontalDistance(c.box, eye), k);
  }
  std::sort(g.draw_order.begin(), g.draw_order.end());
  GLuint in_use = 0;
  for (const auto& [d, k] : g.draw_order) {
    const TerrainMesh::Chunk& c = g.terrain.chunks[k];
    const double edge_m = d * options_.terrain_lod_pixel_edge / K.fx_px;
    int lod = 0;
    while (lod + 1 < g.terrain.lod_count && (1 << (lod + 1)) * g.grid_res <= edge_m) ++lod;
    const bool near = g.NearCaster(c.box);
    const Gpu::LitPrograms& programs = g.ProgramsFor(near);
    const bool near_eye = d < options_.ground_shadow_fragment_m;
    const GLuint p = near_eye ? programs.terrain_near_eye : programs.terrain;
    if (p != in_use) glUseProgram(in_use = p);
    // Compiled out (location -1) without shadows.
    if (!near_eye && programs.terrain_vis_level >= 0) glUniform1f(programs.terrain_vis_level, g.GroundVisLevel(lod));
    stats_.caster_draws += near;
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(c.count[lod]), GL_UNSIGNED_INT,
                             Offset(c.first[lod] * sizeof(uint32_t)), c.base_vertex[lod]);
    ++stats_.terrain_chunks_drawn;
  }

  // Sky where nothing was drawn.
  glUseProgram(g.sky_program);
  const Eigen::Matrix3f R_WC = X_WC.rotation().cast<float>();
  glUniformMatrix3fv(glGetUniformLocation(g.sky_program, "u_R_WC"), 1, GL_FALSE, R_WC.data());
  glUniform4f(glGetUniformLocation(g.sky_program, "u_intrinsics"), static_cast<float>(K.fx_px), static_cast<float>(K.fy_px),
              static_cast<float>(K.cx_px), static_cast<float>(K.cy_px));
  glUniform1f(glGetUniformLocation(g.sky_program, "u_height_px"), static_cast<float>(K.height));
  glBindVertexArray(g.sky_vao);
  glDepthMask(GL_FALSE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  glFlush();  // hands the frame to llvmpipe's rasterizer threads; this thread goes on
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} while drawing", err));
  target.drawn = true;  // in flight only once drawn without error
  target.outputs = outputs;
}

RenderedView Renderer::ReadBack(int slot) {
  Gpu& g = *gpu_;
  if (slot < 0 || slot >= static_cast<int>(g.targets.size()) || !g.targets[static_cast<std::size_t>(slot)].drawn) {
    throw std::logic_error(fmt::format("ReadBack: nothing drawn in slot {}", slot));
  }
  if (std::this_thread::get_id() != gl_holder_) {
    throw std::logic_error("ReadBack: a renderer's views are drawn and read back on one thread");
  }
  Gpu::Target& target = g.targets[static_cast<std::size_t>(slot)];
  target.drawn = false;
  const RenderOutputs outputs = target.outputs;
  context_->MakeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
  // Read back and flip rows (GL's are bottom-up).
  const int w = target.width, h = target.height;
  const size_t n = static_cast<size_t>(w) * h;
  g.rgba.resize(n * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, g.rgba.data());
  if (outputs.labels) {
    g.label_scratch.resize(n * 2);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RG_INTEGER, GL_UNSIGNED_SHORT, g.label_scratch.data());
  }
  if (outputs.depth) {
    g.depth_buffer.resize(n);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, g.depth_buffer.data());
  }
  const GLenum err = glGetError();
  // The GL lock goes with the last view in flight, before the CPU-only conversion.
  if (!g.AnyInFlight()) gl_.unlock();
  if (err != GL_NO_ERROR) throw std::runtime_error(fmt::format("GL error 0x{:x} while rendering", err));

  RenderedView out;
  out.rgb.width = w;
  out.rgb.height = h;
  out.rgb.data.resize(n * 3);
  for (int v = 0; v < h; ++v) {
    const uint8_t* src = g.rgba.data() + static_cast<size_t>(h - 1 - v) * w * 4;
    uint8_t* dst = out.rgb.data.data() + static_cast<size_t>(v) * w * 3;
    for (int u = 0; u < w; ++u, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  if (outputs.labels) {
    out.labels.width = w;
    out.labels.height = h;
    out.labels.material_id.resize(n);
    out.labels.true_class.resize(n);
    out.labels.true_cause.resize(n);
    for (int v = 0; v < h; ++v) {
      const size_t src_row = static_cast<size_t>(h - 1 - v) * w, dst_row = static_cast<size_t>(v) * w;
      for (int u = 0; u < w; ++u) {
        out.labels.material_id[dst_row + u] = g.label_scratch[(src_row + u) * 2 + 0];
        const uint16_t packed = g.label_scratch[(src_row + u) * 2 + 1];
        out.labels.true_class[dst_row + u] = TrueClassOfLabel(packed);
        out.labels.true_cause[dst_row + u] = TrueCauseOfLabel(packed);
      }
    }
  }
  if (outputs.depth) {
    out.depth_m.width = w;
    out.depth_m.height = h;
    out.depth_m.data.resize(n);
    const double f = options_.far_m, ne = options_.near_m;
    const float inf = std::numeric_limits<float>::infinity();
    for (int v = 0; v < h; ++v) {
      const size_t src_row = static_cast<size_t>(h - 1 - v) * w, dst_row = static_cast<size_t>(v) * w;
      for (int u = 0; u < w; ++u) {
        const double depth = g.depth_buffer[src_row + u];
        if (depth >= 1.0) {
          out.depth_m.data[dst_row + u] = inf;
        } else {
          const double z_ndc = 2.0 * depth - 1.0;
          out.depth_m.data[dst_row + u] = static_cast<float>(2.0 * f * ne / ((f + ne) - z_ndc * (f - ne)));
        }
      }
    }
  }
  return out;
}

}  // namespace lagr::sim
