// ParallelStereoRenderer: renders the eyes of a camera tick's stereo pairs
// with one Renderer (and GL context) per worker thread, eye j on worker
// j mod threads.
//
// The GL work itself runs one frame at a time: Renderer::Render holds the
// process-wide GL lock (LockGl, sim/gl_context.h) for it, because llvmpipe (Mesa 22.3.6) crashed with two
// contexts drawing at once. What runs side by side is the CPU work around a
// frame (read-back conversion, camera noise) and one eye's GL with another's
// finishing; on `barrier` two workers give run 1 in 84.6 s of wall time
// against 101.4 s with one (docs/PERFORMANCE.md). Each eye's pixels are the
// same whichever worker draws it (the renderers are built identically from
// the same world), so the thread count never changes a result.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "sim/heightfield.h"
#include "sim/render_stereo.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::sim {

class ParallelStereoRenderer {
 public:
  // Builds `threads` renderers (>= 1), one after another, each on its own
  // worker thread. The world and heightfield are not referenced afterwards.
  ParallelStereoRenderer(const World& world, const Heightfield& heightfield, int threads,
                         const RendererOptions& options = {});
  ~ParallelStereoRenderer();
  ParallelStereoRenderer(const ParallelStereoRenderer&) = delete;
  ParallelStereoRenderer& operator=(const ParallelStereoRenderer&) = delete;

  // Renders pair k = models[k] of a vehicle at X_WV with noise seed
  // noise_seeds[k] (as RenderStereoFrame does, pair_index k), eye j of the
  // tick on worker j mod threads, and returns once all are done. Truth
  // (depth, labels, clean colour) is read back only `with_truth`. Rethrows a
  // worker's exception.
  std::vector<StereoRenderResult> Render(const Eigen::Isometry3d& X_WV, std::span<const StereoPairModel> models,
                                         double t_s, const CameraNoise& noise, std::span<const uint64_t> noise_seeds,
                                         bool with_truth, bool with_ideal_depth);

 private:
  class Worker;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace lagr::sim
