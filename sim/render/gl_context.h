// GlContext: an off-screen OpenGL 3.3 core context on OSMesa (Mesa's llvmpipe),
// so the renderer runs on the CPU with no display and no GPU.
//
// OSMesa needs a colour buffer to make a context current; ours is a tiny one,
// since every frame is drawn into the renderer's own framebuffer object.
// Before the first context is created, glibc's malloc thresholds are raised:
// with the defaults llvmpipe maps and unmaps its large per-frame buffers every
// frame, which about halves the frame rate (../shared/dependency-notes.md).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lagr::sim {

class GlContext {
 public:
  // Creates a 3.3 core context and makes it current on this thread. Logs the
  // GL renderer and version once per process. Throws std::runtime_error if
  // OSMesa cannot create the context.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (cheap when it already is).
  void MakeCurrent();

  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so osmesa.h stays private
  std::vector<unsigned char> buffer_;
  std::string renderer_;
  std::string version_;
};

// The process-wide lock that every piece of GL work holds (context creation
// and destruction here; a renderer's building and teardown, and its frames
// from the first draw until the last view in flight is read back), so that
// however many contexts a process has, one works at a time: llvmpipe (Mesa
// 22.3.6) crashed, within minutes under load, with two contexts drawing at
// once on different threads (a use-after-free inside libOSMesa).
[[nodiscard]] std::unique_lock<std::mutex> LockGl();

// Raises glibc's malloc mmap/trim thresholds (idempotent). GlContext calls it;
// exposed so a program can apply it before anything else allocates.
void ApplyLlvmpipeMallocFix();

}  // namespace lagr::sim
