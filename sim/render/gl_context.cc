#include "sim/render/gl_context.h"

#include <malloc.h>

#include <mutex>
#include <stdexcept>

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <spdlog/spdlog.h>

namespace lagr::sim {
namespace {

constexpr int kBufferSide = 16;  // the default framebuffer is unused: we draw to an FBO

}  // namespace

std::unique_lock<std::mutex> LockGl() {
  static std::mutex m;
  return std::unique_lock(m);
}

void ApplyLlvmpipeMallocFix() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
  });
}

GlContext::GlContext() {
  ApplyLlvmpipeMallocFix();
  const auto gl = LockGl();
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs failed to create a 3.3 core context");
  context_ = ctx;
  buffer_.assign(static_cast<size_t>(kBufferSide) * kBufferSide * 4, 0);
  MakeCurrent();
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  static std::once_flag logged;
  std::call_once(logged, [this] { spdlog::info("OpenGL: {} ({})", renderer_, version_); });
}

GlContext::~GlContext() {
  const auto gl = LockGl();
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::MakeCurrent() {
  auto* ctx = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

}  // namespace lagr::sim
