// CourseTaskFromWorld: what the robot is told about a course (vehicle/onboard/onboard_stack.h
// CourseTask), taken from the world file: goal, tolerance, time limit and the
// course area. The live course runner and the log replay both build it here,
// so a replay gives the onboard stack exactly the task the live run had.
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "sim/world/world.h"
#include "vehicle/interface/course_task.h"

namespace lagr::tools {

CourseTask CourseTaskFromWorld(const sim::World& world, const Eigen::Isometry3d& X_WV_start, uint64_t seed);

}  // namespace lagr::tools
