// ParallelStereoRenderer: renders the eyes of a camera tick's stereo pairs on
// worker threads, each owning one Renderer (and GL context); the tick's eyes,
// in order, are split into contiguous runs, one run per worker.
//
// A worker draws every eye of its run (Renderer::Draw, into a slot each)
// before it reads any back, so llvmpipe bins eye k + 1 on the worker thread
// while its rasterizer threads fill eye k; then it reads each eye back and
// applies the camera noise.
// One context draws at a time (the process-wide GL lock, sim/render/gl_context.h,
// held while a renderer has views in flight), because llvmpipe (Mesa 22.3.6)
// crashed with two contexts drawing at once; so one worker is the fastest on
// a 2-core machine (docs/PERFORMANCE.md), and more only overlap one's
// read-back, metering and noise with another's drawing. Each eye's pixels are the same
// whichever worker draws it (the renderers are built identically from the
// same world), so the thread count never changes a result.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "sim/world/heightfield.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "sim/world/world.h"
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

  // Renders pair k = models[k] of a vehicle at X_WV with camera noise
  // noise[k] (its gain: each pair has its own exposure) and noise seed
  // noise_seeds[k] (as RenderStereoFrame does, pair_index k), and returns
  // once all are done. Truth (depth, labels, clean colour) is read back only
  // `with_truth`. Every eye gets `caster` (the vehicle's box at X_WV, its
  // shadow: ChassisShadowCaster), a value copied into each eye's request, so
  // the workers share nothing. Rethrows a worker's exception.
  std::vector<StereoRenderResult> Render(const Eigen::Isometry3d& X_WV, std::span<const StereoPairModel> models,
                                         double t_s, std::span<const CameraNoise> noise,
                                         std::span<const uint64_t> noise_seeds, bool with_truth, bool with_ideal_depth,
                                         const std::optional<ShadowCaster>& caster = std::nullopt);

  // Every renderer's light from now on (Renderer::SetLighting); returns once set.
  void SetLighting(const Lighting& lighting);

 private:
  class Worker;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace lagr::sim
