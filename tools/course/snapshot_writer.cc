#include "tools/course/snapshot_writer.h"

#include <optional>

#include <fmt/format.h>

#include "planner/planning/cost_map.h"
#include "planner/planning/cost_map_image.h"
#include "tools/common/atomic_file.h"
#include "tools/course/course_images.h"
#include "tools/course/course_simulation.h"

namespace lagr::tools {

SnapshotWriter::SnapshotWriter(std::string out_dir, double period_s, double camera_period_s,
                               planner::CostMapOptions cost_options)
    : dir_(std::move(out_dir) + "/snapshots"),
      every_ticks_(StepsPer(period_s, camera_period_s)),
      cost_options_(cost_options) {}

void SnapshotWriter::OnCameraTick(const CameraTickView& v) {
  if (++run_ticks_ % every_ticks_ != 0) return;
  CreateOutputDirectory(dir_);
  const std::string stem = fmt::format("{}/run{}_t{:06.1f}", dir_, v.run, v.t_run_s);
  const onboard::OnboardStack& stack = *v.stack;
  // The cost map the planner planned on (its probe prices scaled by the
  // learner's odds); before the navigator's first step, one from the options.
  std::optional<planner::CostMap> own;
  const planner::CostMap* cost_map = stack.navigator() ? stack.navigator()->cost_map() : nullptr;
  if (cost_map == nullptr) cost_map = &own.emplace(planner::CostMap::FromWorldModel(stack.world_model(), cost_options_));
  const planner::Path driven{v.so_far->driven_path_W_m};
  const planner::Path* planned = stack.navigator() ? &stack.navigator()->planned_path() : nullptr;
  planner::WriteCostMapPng(stem + "_map.png", *cost_map, planned, &driven);
  const std::vector<uint8_t> view = OperatorViewPng(LeftImages(*v.tick), stack.learner().last_classifications());
  WriteFileAtomically(stem + "_view.png", std::span<const uint8_t>(view));
}

}  // namespace lagr::tools
