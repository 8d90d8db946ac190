#include "tools/course/course_task_from_world.h"

namespace lagr::tools {

CourseTask CourseTaskFromWorld(const sim::World& world, const Eigen::Isometry3d& X_WV_start, uint64_t seed) {
  CourseTask task;
  task.X_WV_start = X_WV_start;
  task.goal_W_m = world.course.goal_m;
  task.goal_tolerance_m = world.course.goal_tolerance_m;
  task.time_limit_s = world.course.time_limit_s;
  task.seed = seed;
  task.area_min_W_m = world.terrain.min_m;
  task.area_max_W_m = world.terrain.max_m;
  return task;
}

}  // namespace lagr::tools
