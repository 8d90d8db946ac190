#include "sim/render/parallel_stereo_renderer.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace lagr::sim {

// A thread that owns one Renderer (its GL context is current on that thread
// only) and runs jobs on it in order.
class ParallelStereoRenderer::Worker {
 public:
  Worker(const World& world, const Heightfield& heightfield, const RendererOptions& options) {
    std::promise<void> built;
    std::future<void> ready = built.get_future();
    thread_ = std::thread([&, built = std::move(built)]() mutable {
      try {
        renderer_ = std::make_unique<Renderer>(world, heightfield, options);
        built.set_value();
      } catch (...) {
        built.set_exception(std::current_exception());
        return;
      }
      Loop();
    });
    try {
      ready.get();  // the world is only read while this waits
    } catch (...) {
      thread_.join();
      throw;
    }
  }

  ~Worker() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  // Draws the eyes one after another into slots 0, 1, ... (each eye's binning
  // overlapping the previous eye's rasterization), then reads each back and
  // exposes it.
  // noise[i] is eye i's.
  std::future<std::vector<EyeResult>> Submit(std::vector<EyeRequest> requests, std::vector<CameraNoise> noise,
                                             bool keep_clean_rgb) {
    if (requests.size() > static_cast<std::size_t>(Renderer::kMaxDrawSlots)) {
      throw std::invalid_argument(fmt::format("{} eyes for one renderer (at most {})", requests.size(),
                                              Renderer::kMaxDrawSlots));
    }
    std::packaged_task<std::vector<EyeResult>()> task([this, requests = std::move(requests), noise = std::move(noise),
                                                       keep_clean_rgb] {
      std::size_t drawn = 0;
      try {
        for (; drawn < requests.size(); ++drawn) {
          const EyeRequest& r = requests[drawn];
          renderer_->Draw(static_cast<int>(drawn), r.X_WC, r.K, r.lod_origin_W, r.outputs, r.caster);
        }
      } catch (...) {
        for (std::size_t i = 0; i < drawn; ++i) renderer_->ReadBack(static_cast<int>(i));  // gives the GL lock back
        throw;
      }
      std::vector<EyeResult> eyes;
      for (std::size_t i = 0; i < requests.size(); ++i) {
        eyes.push_back(ExposeEye(renderer_->ReadBack(static_cast<int>(i)), requests[i], noise[i], keep_clean_rgb));
      }
      return eyes;
    });
    return Enqueue(std::move(task));
  }

  // Runs fn on the renderer's thread, in order with the views submitted.
  std::future<std::vector<EyeResult>> Run(std::function<void(Renderer&)> fn) {
    return Enqueue(std::packaged_task<std::vector<EyeResult>()>([this, fn = std::move(fn)] {
      fn(*renderer_);
      return std::vector<EyeResult>{};
    }));
  }

 private:
  std::future<std::vector<EyeResult>> Enqueue(std::packaged_task<std::vector<EyeResult>()> task) {
    std::future<std::vector<EyeResult>> result = task.get_future();
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(task));
    }
    wake_.notify_one();
    return result;
  }

  void Loop() {
    for (;;) {
      std::packaged_task<std::vector<EyeResult>()> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) break;  // stopping, with nothing left to do
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
    renderer_.reset();  // the GL context is destroyed on the thread it is current on
  }

  std::unique_ptr<Renderer> renderer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<std::vector<EyeResult>()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

ParallelStereoRenderer::ParallelStereoRenderer(const World& world, const Heightfield& heightfield, int threads,
                                               const RendererOptions& options) {
  if (threads < 1) throw std::invalid_argument(fmt::format("render threads ({}) must be at least 1", threads));
  for (int k = 0; k < threads; ++k) workers_.push_back(std::make_unique<Worker>(world, heightfield, options));
}

ParallelStereoRenderer::~ParallelStereoRenderer() = default;

void ParallelStereoRenderer::SetLighting(const Lighting& lighting) {
  std::vector<std::future<std::vector<EyeResult>>> done;
  for (auto& w : workers_) done.push_back(w->Run([lighting](Renderer& r) { r.SetLighting(lighting); }));
  for (auto& d : done) d.get();
}

std::vector<StereoRenderResult> ParallelStereoRenderer::Render(const Eigen::Isometry3d& X_WV,
                                                               std::span<const StereoPairModel> models, double t_s,
                                                               std::span<const CameraNoise> noise,
                                                               std::span<const uint64_t> noise_seeds, bool with_truth,
                                                               bool with_ideal_depth,
                                                               const std::optional<ShadowCaster>& caster) {
  if (noise_seeds.size() != models.size()) {
    throw std::invalid_argument(fmt::format("{} noise seeds for {} stereo pairs", noise_seeds.size(), models.size()));
  }
  if (noise.size() != models.size()) {
    throw std::invalid_argument(fmt::format("{} camera noises for {} stereo pairs", noise.size(), models.size()));
  }
  // The eyes in order, in contiguous runs, one run per worker.
  std::vector<EyeRequest> requests;
  std::vector<CameraNoise> eye_noise;
  for (std::size_t k = 0; k < models.size(); ++k) {
    for (const EyeRequest& eye :
         StereoEyeRequests(X_WV, models[k], noise_seeds[k], with_truth, with_ideal_depth, caster)) {
      requests.push_back(eye);
      eye_noise.push_back(noise[k]);  // both eyes of a pair alike
    }
  }
  std::vector<std::future<std::vector<EyeResult>>> runs;
  const std::size_t n_workers = workers_.size();
  for (std::size_t w = 0, begin = 0; w < n_workers; ++w) {
    const std::size_t end = (w + 1) * requests.size() / n_workers;
    if (end == begin) continue;
    runs.push_back(workers_[w]->Submit({requests.begin() + begin, requests.begin() + end},
                                       {eye_noise.begin() + begin, eye_noise.begin() + end}, with_truth));
    begin = end;
  }
  std::vector<EyeResult> eyes;
  for (auto& run : runs) {
    for (EyeResult& eye : run.get()) eyes.push_back(std::move(eye));
  }
  std::vector<StereoRenderResult> frames;
  for (std::size_t k = 0; k < models.size(); ++k) {
    frames.push_back(AssembleStereoFrame(models[k], static_cast<int>(k), t_s, std::move(eyes[2 * k]),
                                         std::move(eyes[2 * k + 1]), with_ideal_depth));
  }
  return frames;
}

}  // namespace lagr::sim
