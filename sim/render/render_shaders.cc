#include "sim/render/render_shaders.h"

#include <stdexcept>
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>

namespace lagr::sim {

// The sun's visibility past the shadow caster box (sim/render/shadow_caster.h,
// set per view by Renderer::Draw), in any stage. The box's shadow outline,
// seen along the sun, is a hexagon whose sides are square to the three
// n_j = sun x box axis j (u_caster_normals' columns, unit), reaching
// u_caster_reach[j] from the centre: the largest |n_j . x| - reach_j is the
// point's signed distance from the outline (exact off the corners), and a
// smoothstep over it softens the edge. The ray toward the sun must also
// leave the box ahead of the point (the slab exit distance, u_caster_face =
// sign(d) * half extents over u_caster_inv_dir, d the sun in the box frame),
// or the box lies behind it.
#define LAGR_CASTER                                                     \
  "uniform bool u_caster;\n"                                            \
  "uniform vec3 u_caster_center;\n"                                     \
  "uniform mat3 u_caster_normals;\n"                                    \
  "uniform vec3 u_caster_reach;\n"                                      \
  "uniform mat3 u_caster_R_BW;\n"                                       \
  "uniform vec3 u_caster_face;\n"                                       \
  "uniform vec3 u_caster_inv_dir;\n"                                    \
  "uniform float u_caster_soft;\n"                                      \
  "float CasterVisibility(vec3 p_W) {\n"                                \
  "#if !LAGR_CASTER_TEST\n"                                             \
  "  return 1.0;\n"                                                     \
  "#else\n"                                                             \
  "  if (!u_caster) return 1.0;\n"                                      \
  "  vec3 x = p_W - u_caster_center;\n"                                 \
  "  vec3 out_by = abs(x * u_caster_normals) - u_caster_reach;\n"       \
  "  float outside = max(out_by.x, max(out_by.y, out_by.z));\n"         \
  "  vec3 exits = (u_caster_face - u_caster_R_BW * x) * u_caster_inv_dir;\n" \
  "  float exit_t = min(exits.x, min(exits.y, exits.z));\n"             \
  "  return 1.0 - (1.0 - smoothstep(-u_caster_soft, u_caster_soft, outside)) *\n" \
  "               smoothstep(-u_caster_soft, u_caster_soft, exit_t);\n" \
  "#endif\n"                                                            \
  "}\n"

// The sun's visibility from the shadow map (Renderer::SetLighting), in any
// stage: ShadowCoord maps a world point into the map (an orthographic view,
// so it interpolates linearly: vertex shaders compute it), SunVisibilityAt
// gives the share of the sun seen there, from two bilinear depth comparisons
// a soft edge apart. Every program is compiled three times (CompileProgram,
// ShadowCode): with LAGR_SHADOWS 0 the look-ups and the caster test are
// compiled out, returning what u_shadows and u_caster false give, so a light
// without shadows pays nothing for them; with LAGR_CASTER_TEST 0 the caster
// test alone, for draws its shadow cannot reach (Renderer::Draw). The
// terrain's are compiled twice over, for its two ways of reading the ground's
// baked visibility (GroundShadowRead).
#define LAGR_SHADOW                                                     \
  "uniform bool u_shadows;\n"                                           \
  "uniform sampler2DShadow u_shadow_map;\n"                             \
  "uniform mat4 u_light_view_proj;\n"                                   \
  "uniform vec2 u_shadow_step;\n"                                       \
  "uniform float u_shadow_bias;\n"                                      \
  "vec3 ShadowCoord(vec3 p_W) {\n"                                      \
  "#if !LAGR_SHADOWS\n"                                                 \
  "  return vec3(0.0);\n"                                               \
  "#else\n"                                                             \
  "  return (u_light_view_proj * vec4(p_W, 1.0)).xyz * 0.5 + 0.5;\n"    \
  "#endif\n"                                                            \
  "}\n"                                                                 \
  "float SunVisibilityAt(vec3 s) {\n"                                   \
  "#if !LAGR_SHADOWS\n"                                                 \
  "  return 1.0;\n"                                                     \
  "#else\n"                                                             \
  "  if (!u_shadows) return 1.0;\n"                                     \
  "  if (s.x <= 0.0 || s.x >= 1.0 || s.y <= 0.0 || s.y >= 1.0) return 1.0;\n" \
  "  float z = s.z - u_shadow_bias;\n"                                  \
  "  vec2 d = u_shadow_step;\n"                                         \
  "  return 0.5 * (texture(u_shadow_map, vec3(s.xy + d * vec2(-0.5, -0.25), z)) +\n" \
  "                texture(u_shadow_map, vec3(s.xy + d * vec2(0.5, 0.25), z)));\n"    \
  "#endif\n"                                                            \
  "}\n"                                                                 \
  LAGR_CASTER                                                           \
  "float SunVisibility(vec3 p_W, vec3 s) {\n"                           \
  "  return SunVisibilityAt(s) * CasterVisibility(p_W);\n"             \
  "}\n"

// Shared lighting, in every fragment shader: the sky's diffuse light plus the
// sun's direct light as far as the sun is seen. u_plain_light keeps the
// expression of the white sun and sky without shadows that worlds without sky
// or shadow keys have, so their images stay byte for byte what they were.
#define LAGR_LIGHTING                                                   \
  LAGR_SHADOW                                                           \
  "uniform vec3 u_sun_dir;\n"                                           \
  "uniform float u_ambient;\n"                                          \
  "uniform bool u_plain_light;\n"                                       \
  "uniform vec3 u_sky_light;\n"                                         \
  "uniform vec3 u_sun_light;\n"                                         \
  "vec3 ShadeVisible(vec3 albedo, float diffuse, float visibility) {\n" \
  "  if (u_plain_light) return albedo * (u_ambient + (1.0 - u_ambient) * diffuse);\n" \
  "  return albedo * (u_sky_light + u_sun_light * (diffuse * visibility));\n" \
  "}\n"                                                                 \
  "vec3 ShadeAt(vec3 albedo, float diffuse, vec3 p_W, vec3 shadow_coord) {\n" \
  "  if (u_plain_light || diffuse <= 0.0) return ShadeVisible(albedo, diffuse, 0.0);\n" \
  "  return ShadeVisible(albedo, diffuse, SunVisibility(p_W, shadow_coord));\n" \
  "}\n"                                                                 \
  "vec3 Shade(vec3 albedo, vec3 n, vec3 p_W, vec3 shadow_coord) {\n"    \
  "  return ShadeAt(albedo, max(dot(normalize(n), u_sun_dir), 0.0), p_W, shadow_coord);\n" \
  "}\n"                                                                 \
  "layout(location = 0) out vec4 o_color;\n"                            \
  "layout(location = 1) out uvec2 o_label;\n"

const ShaderSource kTerrainShader = {
    "terrain",
    "#version 330 core\n" LAGR_SHADOW R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
uniform sampler2D u_jitter_field;
uniform float u_jitter_scale;
// The ground's static sun visibility, baked once per sun from the shadow map
// (Renderer::SetLighting) over the world's x, y and mipmapped. Read per
// vertex, at the level whose texels are the chunk's triangle size (set per
// draw with the chunk's level of detail), so a vertex reads the average over
// the ground its triangles span and the fragments interpolate it; chunks near
// the eye (LAGR_GROUND_VIS_PER_FRAGMENT) read it per fragment instead, sharp
// to the map's texel. Per fragment everywhere, it was about half of a
// shadowed frame's extra cost.
uniform sampler2D u_ground_vis;
uniform vec2 u_ground_vis_min;
uniform vec2 u_ground_vis_scale;
uniform float u_ground_vis_level;
out vec3 v_pos;
out vec3 v_normal;
out vec3 v_jitter;
out float v_ground_vis;
void main() {
  v_pos = a_pos;
  v_normal = a_normal;
  // The colour variation is metres-long: sampled per vertex, not per pixel.
  v_jitter = textureLod(u_jitter_field, a_pos.xy * u_jitter_scale, 0.0).rgb * 2.0 - 1.0;
  v_ground_vis = 1.0;
#if LAGR_SHADOWS && !LAGR_GROUND_VIS_PER_FRAGMENT
  if (u_shadows) {
    v_ground_vis = textureLod(u_ground_vis, (a_pos.xy - u_ground_vis_min) * u_ground_vis_scale, u_ground_vis_level).r;
  }
#endif
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)",
    "#version 330 core\n" LAGR_LIGHTING R"(
in vec3 v_pos;
in vec3 v_normal;
in vec3 v_jitter;
in float v_ground_vis;
uniform sampler2D u_ground_vis;
uniform vec2 u_ground_vis_min;
uniform vec2 u_ground_vis_scale;
uniform usampler2D u_ground_ids;   // per heightfield vertex: material id, 0, jitter x 1000
uniform vec2 u_grid_min;
uniform float u_grid_res;
uniform usampler2D u_true_classes; // per true-map cell: PackTrueLabel(class, cause)
uniform vec2 u_true_min;
uniform float u_true_cell;
uniform sampler2DArray u_textures;
uniform float u_tex_scale;
void main() {
#if LAGR_SHADOWS && LAGR_GROUND_VIS_PER_FRAGMENT
  // Looked up in uniform control flow (u_shadows is a uniform), where the
  // mip level's derivatives are defined.
  float ground_vis = 1.0;
  if (u_shadows) ground_vis = texture(u_ground_vis, (v_pos.xy - u_ground_vis_min) * u_ground_vis_scale).r;
#elif LAGR_SHADOWS
  float ground_vis = v_ground_vis;
#else
  float ground_vis = 1.0;
#endif
  ivec2 size = textureSize(u_ground_ids, 0);
  // Nearest vertex, exactly as Heightfield::MaterialAt.
  ivec2 ij = clamp(ivec2(floor((v_pos.xy - u_grid_min) / u_grid_res + 0.5)), ivec2(0), size - 1);
  uvec4 ground = texelFetch(u_ground_ids, ij, 0);
  uint id = ground.r;
  float jitter = float(ground.b) * 0.001;
  vec3 albedo = texture(u_textures, vec3(v_pos.xy * u_tex_scale, float(id))).rgb;
  vec3 j = v_jitter;
  albedo *= max(vec3(0.1), 1.0 + jitter * (1.5 * j.r + 0.6 * (j - j.r)));
  // As Shade, with the baked visibility in place of the shadow map's.
  float diffuse = max(dot(normalize(v_normal), u_sun_dir), 0.0);
  float visibility = 0.0;
  if (!u_plain_light && diffuse > 0.0) {
    visibility = ground_vis * CasterVisibility(v_pos);
  }
  o_color = vec4(ShadeVisible(albedo, diffuse, visibility), 1.0);
  // The class the true map gives this place (one truth), the material seen.
  ivec2 cell = clamp(ivec2(floor((v_pos.xy - u_true_min) / u_true_cell)), ivec2(0),
                     textureSize(u_true_classes, 0) - 1);
  o_label = uvec2(ground.r, texelFetch(u_true_classes, cell, 0).r);
}
)"};

// Where a blade's centre line is at height fraction t (0 at its base, 1 at
// its tip), from its base: it leans and bends along its yaw. Shared by the
// blade and its baked visibility.
#define LAGR_BLADE_POINT                                                \
  "vec3 BladeRise(vec4 base, vec4 shape, float t) {\n"                  \
  "  vec2 dir = vec2(cos(shape.x), sin(shape.x));\n"                    \
  "  float h = base.w, lean = shape.y;\n"                               \
  "  return vec3(dir * (lean * h * t * t), h * t * (1.0 - 0.3 * lean * lean * t));\n" \
  "}\n"

const ShaderSource kBladeShader = {
    "blade",
    "#version 330 core\n" LAGR_SHADOW LAGR_BLADE_POINT R"(
layout(location = 0) in vec4 i_base;   // x, y, ground z, height
layout(location = 1) in vec4 i_shape;  // yaw, lean, width, first t drawn
layout(location = 2) in vec4 i_color;
// The static sun visibility at the blade's three levels, baked per sun
// (kBladeVisibilityShader); read only with shadows.
layout(location = 3) in vec3 i_sun_visibility;
uniform mat4 u_view_proj;
uniform float u_width_scale;
out vec3 v_color;
out vec2 v_uv;
out float v_t;
out vec3 v_normal;
out float v_visibility;
void main() {
  // A tapered, bent strip of 5 vertices (3 triangles) made from gl_VertexID:
  // two levels and a tip. Triangle setup dominates llvmpipe's cost for thin
  // blades, so they are kept few.
  int id = gl_VertexID;
  float t = id >= 4 ? 1.0 : float(id / 2) * 0.5;
  t = mix(i_shape.w, 1.0, t);  // interior blades over a core: only their top
  float side = id >= 4 ? 0.0 : ((id % 2) == 0 ? -1.0 : 1.0);
  float h = i_base.w;
  vec2 dir = vec2(cos(i_shape.x), sin(i_shape.x));
  vec3 across = vec3(-dir.y, dir.x, 0.0);
  float half_width = 0.5 * i_shape.z * u_width_scale * (1.0 - 0.85 * t);
  vec3 p = i_base.xyz + across * side * half_width + BladeRise(i_base, i_shape, t);
  v_color = i_color.rgb;
  v_uv = vec2(0.5 + 0.5 * side + 7.0 * fract(i_shape.x), t * h);
  v_t = t;
  v_normal = vec3(dir * 0.5, 1.0);
  // Blades are thin: the sun's visibility per vertex is fine enough. The
  // static part is baked per sun at the centre line of the vertex's level,
  // which spares every blade vertex of every frame two shadow-map look-ups;
  // the vehicle's shadow is tested here.
#if LAGR_SHADOWS
  float sun = id >= 4 ? i_sun_visibility.z : (id >= 2 ? i_sun_visibility.y : i_sun_visibility.x);
  v_visibility = (u_shadows ? sun : 1.0) * CasterVisibility(p);
#else
  v_visibility = 1.0;
#endif
  gl_Position = u_view_proj * vec4(p, 1.0);
}
)",
    "#version 330 core\n" LAGR_LIGHTING R"(
in vec3 v_color;
in vec2 v_uv;
in float v_t;
in vec3 v_normal;
in float v_visibility;
uniform sampler2DArray u_textures;
uniform float u_layer;
uniform uvec2 u_label;
void main() {
  vec3 albedo = texture(u_textures, vec3(v_uv * vec2(0.1, 1.0), u_layer)).rgb * v_color;
  albedo *= 0.55 + 0.45 * v_t;  // self-shadowing toward the base of the stand
  o_color = vec4(ShadeVisible(albedo, max(dot(normalize(v_normal), u_sun_dir), 0.0), v_visibility), 1.0);
  o_label = u_label;
}
)"};

const ShaderSource kSolidShader = {
    "solid",
    "#version 330 core\n" LAGR_SHADOW R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_center_yaw;
layout(location = 3) in vec4 i_size_layer;
layout(location = 4) in vec4 i_color;
layout(location = 5) in uvec2 i_label;
uniform mat4 u_view_proj;
uniform float u_tex_scale;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_color;
out float v_t;
flat out float v_layer;
flat out float v_core;
flat out uvec2 v_label;
out vec3 v_pos;
out vec3 v_shadow;
void main() {
  vec3 local = a_pos * i_size_layer.xyz;
  float c = cos(i_center_yaw.w), s = sin(i_center_yaw.w);
  vec3 world = vec3(c * local.x - s * local.y, s * local.x + c * local.y, local.z) + i_center_yaw.xyz;
  vec3 n = a_normal / i_size_layer.xyz;
  v_normal = vec3(c * n.x - s * n.y, s * n.x + c * n.y, n.z);
  // Planar mapping in metres on the face's dominant plane.
  vec3 an = abs(a_normal);
  vec2 uv = an.z > max(an.x, an.y) ? local.xy : (an.x > an.y ? local.yz : local.xz);
  v_uv = uv * u_tex_scale;
  v_color = i_color.rgb;
  v_layer = i_size_layer.w;
  v_label = i_label;
  v_core = i_color.w;
  if (i_color.w > 0.0) {
    // A vegetation core (sim/render/render_scene.h): mapped like the blades, whose
    // texture runs 2 units a metre across and 1 a metre up (world metres, so
    // neighbouring core boxes join seamlessly), darkened toward the ground.
    vec2 across = an.z > max(an.x, an.y) ? world.xy : vec2(an.x > an.y ? world.y : world.x, local.z);
    v_uv = vec2(2.0 * across.x, across.y);
    v_t = i_color.w * a_pos.z;
  } else {
    v_t = 1.0;
  }
  v_pos = world;
  v_shadow = ShadowCoord(world);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)",
    "#version 330 core\n" LAGR_LIGHTING R"(
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_color;
in float v_t;
flat in float v_layer;
flat in float v_core;
flat in uvec2 v_label;
in vec3 v_pos;
in vec3 v_shadow;
uniform sampler2DArray u_textures;
void main() {
  if (v_core > 0.0) {
    // Lit like the blades: their normals (0.5 dir, 1) average to the sun's
    // elevation term over random yaw; darkened toward the base like them.
    vec3 albedo = texture(u_textures, vec3(v_uv, v_layer)).rgb * v_color * (0.55 + 0.45 * v_t);
    float diffuse = max(u_sun_dir.z, 0.0) / 1.118034;
    o_color = vec4(ShadeAt(albedo, diffuse, v_pos, v_shadow), 1.0);
  } else {
    vec3 albedo = texture(u_textures, vec3(v_uv, v_layer)).rgb * v_color;
    o_color = vec4(Shade(albedo, v_normal, v_pos, v_shadow), 1.0);
  }
  o_label = v_label;
}
)"};

const ShaderSource kGroundVisibilityShader = {
    "ground_visibility",
    "#version 330 core\n" LAGR_SHADOW R"(
layout(location = 0) in vec3 a_pos;
uniform vec2 u_ground_vis_min;
uniform vec2 u_ground_vis_scale;
out vec3 v_shadow;
void main() {
  // Seen from straight above: the heightfield covers each x, y once.
  v_shadow = ShadowCoord(a_pos);
  gl_Position = vec4((a_pos.xy - u_ground_vis_min) * u_ground_vis_scale * 2.0 - 1.0, 0.0, 1.0);
}
)",
    "#version 330 core\n" LAGR_SHADOW R"(
in vec3 v_shadow;
layout(location = 0) out vec4 o_visibility;
void main() {
  o_visibility = vec4(SunVisibilityAt(v_shadow));
}
)"};

const ShaderSource kBladeVisibilityShader = {
    "blade_visibility",
    "#version 330 core\n" LAGR_SHADOW LAGR_BLADE_POINT R"(
layout(location = 0) in vec4 i_base;
layout(location = 1) in vec4 i_shape;
out vec3 v_sun_visibility;  // captured by transform feedback, one per blade
void main() {
  // The blade's levels as kBladeShader draws them: its first t drawn, halfway
  // to the tip, the tip.
  float t0 = i_shape.w;
  v_sun_visibility = vec3(SunVisibilityAt(ShadowCoord(i_base.xyz + BladeRise(i_base, i_shape, t0))),
                          SunVisibilityAt(ShadowCoord(i_base.xyz + BladeRise(i_base, i_shape, mix(t0, 1.0, 0.5)))),
                          SunVisibilityAt(ShadowCoord(i_base.xyz + BladeRise(i_base, i_shape, 1.0))));
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)",
    "#version 330 core\n" R"(
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(1.0); }
)"};

const ShaderSource kSkyShader = {
    "sky",
    R"(#version 330 core
void main() {
  // One triangle covering the screen at the far plane (depth 1).
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p, 1.0, 1.0);
}
)",
    R"(#version 330 core
uniform mat3 u_R_WC;
uniform vec4 u_intrinsics;  // fx, fy, cx, cy
uniform float u_height_px;
uniform vec3 u_sun_dir;
uniform float u_sky_brightness;
uniform float u_overcast;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uvec2 o_label;
void main() {
  float u = gl_FragCoord.x - 0.5;
  float v = u_height_px - gl_FragCoord.y - 0.5;
  vec3 ray = normalize(u_R_WC * vec3((u - u_intrinsics.z) / u_intrinsics.x, (v - u_intrinsics.w) / u_intrinsics.y, 1.0));
  float e = clamp(ray.z, 0.0, 1.0);
  vec3 horizon = vec3(0.78, 0.84, 0.90);
  vec3 zenith = vec3(0.32, 0.50, 0.80);
  vec3 sky = mix(horizon, zenith, sqrt(e));
  // Clouds grey the sky and hide the sun's glow.
  sky = mix(sky, vec3(0.74, 0.76, 0.79), u_overcast) * u_sky_brightness;
  sky += vec3(0.25, 0.22, 0.15) * pow(max(dot(ray, u_sun_dir), 0.0), 48.0) * (1.0 - u_overcast);
  o_color = vec4(min(sky, vec3(1.0)), 1.0);
  o_label = uvec2(65535u, 0u);
}
)"};

namespace {

GLuint CompileStage(GLenum stage, const char* text, const char* name, ShadowCode code, GroundShadowRead ground) {
  // The #defines go after the #version line, which must come first.
  const std::string source(text);
  const std::size_t eol = source.find('\n');
  if (source.rfind("#version", 0) != 0 || eol == std::string::npos)
    throw std::logic_error(std::string("shader '") + name + "' does not start with its #version line");
  const bool shadows = code != ShadowCode::kNone, caster = code == ShadowCode::kMapAndCaster;
  const std::string full = source.substr(0, eol + 1) + "#define LAGR_SHADOWS " + (shadows ? "1" : "0") + "\n" +
                           "#define LAGR_CASTER_TEST " + (caster ? "1" : "0") + "\n" +
                           "#define LAGR_GROUND_VIS_PER_FRAGMENT " +
                           (ground == GroundShadowRead::kPerFragment ? "1" : "0") + "\n" + source.substr(eol + 1);
  const char* full_text = full.c_str();
  GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &full_text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("shader '") + name + "' failed to compile: " + log);
  }
  return s;
}

}  // namespace

unsigned int CompileProgram(const ShaderSource& source, ShadowCode code, GroundShadowRead ground,
                            const char* feedback_varying) {
  GLuint vs = CompileStage(GL_VERTEX_SHADER, source.vertex, source.name, code, ground);
  GLuint fs = CompileStage(GL_FRAGMENT_SHADER, source.fragment, source.name, code, ground);
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  if (feedback_varying != nullptr) glTransformFeedbackVaryings(p, 1, &feedback_varying, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof(log), nullptr, log);
    glDeleteProgram(p);
    throw std::runtime_error(std::string("program '") + source.name + "' failed to link: " + log);
  }
  return p;
}

}  // namespace lagr::sim
