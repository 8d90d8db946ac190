// The robot's input stream: everything the onboard software receives during a
// course, as one ordered sequence of messages. The live course runner produces
// it from the simulator, a robot log stores it, and the onboard stack consumes
// it (OnboardStack::Receive); live and replayed runs take the same path.
//
// Order within one physics step of the simulator: the navigation readings that
// fell due (INS, encoders, GPS, IR, bumper, motors), then the camera tick if
// one fell due, then the control tick if one fell due. A run is bracketed by
// RunStart and RunEnd.
#pragma once

#include <variant>
#include <vector>

#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr {

// A run begins at t_s from the course start (the operator's restart).
struct RunStart {
  double t_s = 0.0;
  int run = 1;                  // 1-based
  bool stereo_enabled = true;   // false: the robot drives on its memory and models alone
};

// Every stereo pair's frame of one camera tick, in pair order.
struct CameraTick {
  double t_s = 0.0;
  std::vector<StereoFrame> frames;
};

// The navigator's turn: plan, follow, command the wheels.
struct ControlTick {
  double t_s = 0.0;
};

// A run is over (reached the goal, or the time limit).
struct RunEnd {
  double t_s = 0.0;
  int run = 1;
};

using RobotInput = std::variant<RunStart, GpsFix, ImuSample, WheelEncoders, IrRanges, BumperState, MotorState,
                                CameraTick, ControlTick, RunEnd>;

// What the onboard software sends back at a control tick, as a log records it.
using RobotOutput = std::variant<WheelCommand, PoseEstimate>;

inline double TimeOf(const RobotInput& m) {
  return std::visit([](const auto& x) { return x.t_s; }, m);
}
inline double TimeOf(const RobotOutput& m) {
  return std::visit([](const auto& x) { return x.t_s; }, m);
}

}  // namespace lagr
