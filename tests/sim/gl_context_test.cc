#include "sim/render/gl_context.h"

#include <cstdlib>

#include <GL/gl.h>
#include <gtest/gtest.h>

namespace lagr::sim {
namespace {

TEST(GlContextTest, CreatesCoreContextWithoutDisplay) {
  unsetenv("DISPLAY");
  GlContext ctx;
  EXPECT_FALSE(ctx.renderer().empty());
  // We asked for 3.3 core; Mesa may give a newer core version.
  int major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33) << "GL_VERSION " << ctx.version();
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << mask;
}

TEST(GlContextTest, TwoContextsSwitchCurrent) {
  GlContext a;
  GlContext b;  // b is current now
  a.MakeCurrent();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  b.MakeCurrent();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace lagr::sim
