// GLSL 3.30 core sources of the renderer's programs, and a small compile/link
// helper. Every program drawing a view writes colour to target 0 and (material
// id, TrueClass) to integer target 1 in the same pass, so labels match colour
// per pixel.
#pragma once

#include <string>

namespace lagr::sim {

struct ShaderSource {
  const char* name;
  const char* vertex;
  const char* fragment;
};

extern const ShaderSource kTerrainShader;
extern const ShaderSource kBladeShader;
extern const ShaderSource kSolidShader;
extern const ShaderSource kSkyShader;
// Bakes the ground's sun visibility from the shadow map into an x, y texture.
extern const ShaderSource kGroundVisibilityShader;
// Bakes each blade's static sun visibility at its three levels (transform
// feedback, one vec3 per blade instance).
extern const ShaderSource kBladeVisibilityShader;

// How much of the shadow code a program is compiled with. llvmpipe runs the
// code under a uniform branch whether it is taken or not, so code a draw
// does not need is compiled out instead: none for a light without shadows,
// the shadow map alone where the caster's shadow cannot fall, both where it
// may.
enum class ShadowCode { kNone = 0, kMap = 1, kMapAndCaster = 2 };
inline constexpr int kShadowCodeCount = 3;

// Where the terrain reads the ground's baked sun visibility (with shadows):
// per vertex, averaged over the triangles (the default), or per fragment
// (chunks nearer the eye than RendererOptions::ground_shadow_fragment_m).
// Compiled in, for the same reason as ShadowCode.
enum class GroundShadowRead { kPerVertex = 0, kPerFragment = 1 };

// Compiles and links with LAGR_SHADOWS, LAGR_CASTER_TEST and
// LAGR_GROUND_VIS_PER_FRAGMENT defined 1 or 0 as `code` and `ground` say;
// throws std::runtime_error with the GL info log. Returns the program name.
// Needs a current context.
// `feedback_varying`, when given, is the vertex output a transform feedback
// pass captures.
unsigned int CompileProgram(const ShaderSource& source, ShadowCode code,
                            GroundShadowRead ground = GroundShadowRead::kPerVertex,
                            const char* feedback_varying = nullptr);

}  // namespace lagr::sim
