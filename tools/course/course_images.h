// Pictures for course reports: paths over the true map, and operator views
// (the stereo pairs' left images with the learner's classification, as in the
// paper's Fig. 7). Returned as encoded PNG bytes.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "perception/learner/window_classifier.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/world.h"
#include "vehicle/interface/robot_stream.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::tools {

// The true map (north up) with each run's driven path in its own colour, the
// start (white) and the goal (gold) on top. `scale` pixels per map cell.
std::vector<uint8_t> DrawPathsOnTrueMap(const sim::TrueMap& map, const sim::World& world,
                                        const std::vector<std::vector<Eigen::Vector2d>>& paths_W_m, int scale);

// One column per stereo pair: the raw left image above, the same image with
// the learner's window classes tinted (green ground, red obstacle; lighter
// beyond stereo range) below. `classes` may be empty (no learner output).
std::vector<uint8_t> OperatorViewPng(const std::vector<ImageRgb8>& left_images,
                                     const std::vector<perception::WindowClassification>& classes);

// The left image of every pair of a camera tick, in pair order.
std::vector<ImageRgb8> LeftImages(const CameraTick& tick);

// The colour a report uses for run k (1-based), as BGR.
Eigen::Vector3i RunColorBgr(int run);

}  // namespace lagr::tools
