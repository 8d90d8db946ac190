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

// Compiles and links with LAGR_SHADOWS defined 1 or 0 (`shadows`: whether
// the shadow map and the caster are looked up at all); throws
// std::runtime_error with the GL info log. Returns the program name. Needs a
// current context.
unsigned int CompileProgram(const ShaderSource& source, bool shadows);

}  // namespace lagr::sim
