// `lagr render WORLD (--pose X,Y,YAW_DEG | --at-start) --out DIR`: renders the
// robot's cameras (its stereo pairs, vehicle/lagr.yaml `cameras`) from a
// vehicle standing on the terrain, runs stereo on each pair, and writes per
// camera rgb, depth (colour-mapped), labels (colour-coded true classes) and per
// pair disparity PNGs, plus operator_view.png like Fig. 7 of the paper: each
// pair's left image side by side (the last pair, which looks left, on the
// left) with its labels beneath. With `cameras.exposure: auto` each pair is
// shown as a camera that has stood still long enough: at the gain its
// auto exposure settles to for the view.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/stereo/stereo_range.h"
#include "sim/render/auto_exposure.h"
#include "sim/render/gl_context.h"
#include "sim/world/heightfield.h"
#include "sim/render/procedural_texture.h"
#include "sim/render/render_scene.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "sim/world/world_loader.h"
#include "tools/lagr/command_registry.h"
#include "vehicle/model/camera_rig_config.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/vehicle_file.h"
#include "tools/common/data_dir.h"

namespace lagr::tools {
namespace {

struct RenderArgs {
  std::string world;
  std::string pose;
  bool at_start = false;
  std::string out;
  std::string vehicle_yaml;
  bool ideal = false;
};

cv::Mat ToBgr(const ImageRgb8& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Depth on a log scale from 0.5 m (red) to 60 m (blue); sky black.
cv::Mat DepthColour(const ImageF32& depth) {
  cv::Mat grey(depth.height, depth.width, CV_8UC1);
  cv::Mat none(depth.height, depth.width, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.data[static_cast<size_t>(v) * depth.width + u];
      const double t = std::isfinite(z) ? std::clamp(std::log(z / 0.5) / std::log(60.0 / 0.5), 0.0, 1.0) : 1.0;
      grey.at<uint8_t>(v, u) = static_cast<uint8_t>(std::lround(255 * (1 - t)));
      none.at<uint8_t>(v, u) = std::isfinite(z) ? 0 : 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), none);
  return colour;
}

// GROUND green, OBSTACLE red, sky (none) blue; shaded by the image's intensity.
cv::Mat LabelColour(const sim::LabelImage& labels, const ImageRgb8& rgb) {
  cv::Mat out(labels.height, labels.width, CV_8UC3);
  for (int v = 0; v < labels.height; ++v) {
    for (int u = 0; u < labels.width; ++u) {
      const size_t i = labels.index(u, v);
      const double shade = 0.55 + 0.45 * (rgb.data[i * 3] + rgb.data[i * 3 + 1] + rgb.data[i * 3 + 2]) / (3.0 * 255.0);
      cv::Vec3b c(200, 120, 40);  // BGR
      if (labels.true_class[i] == sim::TrueClass::kGround) c = cv::Vec3b(40, 190, 40);
      if (labels.true_class[i] == sim::TrueClass::kObstacle) c = cv::Vec3b(40, 40, 220);
      for (int k = 0; k < 3; ++k) c[k] = static_cast<uint8_t>(c[k] * shade);
      out.at<cv::Vec3b>(v, u) = c;
    }
  }
  return out;
}

cv::Mat DisparityColour(const ImageF32& disparity, int max_disparity) {
  cv::Mat grey(disparity.height, disparity.width, CV_8UC1);
  cv::Mat none(disparity.height, disparity.width, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < disparity.height; ++v) {
    for (int u = 0; u < disparity.width; ++u) {
      const float d = disparity.data[static_cast<size_t>(v) * disparity.width + u];
      grey.at<uint8_t>(v, u) = std::isfinite(d) ? static_cast<uint8_t>(std::clamp(255.0 * d / max_disparity, 0.0, 255.0)) : 0;
      none.at<uint8_t>(v, u) = std::isfinite(d) ? 0 : 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), none);
  return colour;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("cannot encode " + path);
  WriteFileAtomically(path, std::span<const uint8_t>(bytes));
}

Eigen::Vector3d ParsePose(const std::string& text) {
  std::stringstream ss(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(ss, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) v.clear();
    } catch (const std::exception&) {
      v.clear();
      break;
    }
  }
  if (v.size() != 3) throw ConfigError(fmt::format("--pose: '{}' is not X,Y,YAW_DEG (three numbers)", text));
  return {v[0], v[1], v[2]};
}

int RunRender(const RenderArgs& args) {
  const std::string world_path = sim::ResolveWorldPath(args.world);
  const sim::World world = sim::LoadWorld(world_path);
  const std::string vehicle_yaml = args.vehicle_yaml.empty() ? DataPath("vehicle/lagr.yaml") : args.vehicle_yaml;
  YamlMap root = VehicleFile().Load(vehicle_yaml);
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::FromYaml(root);
  const RobotDescription robot = RobotDescription::FromYaml(root);
  Eigen::Vector3d pose(world.course.start_m.x(), world.course.start_m.y(), world.course.start_yaw_rad * 180 / std::numbers::pi);
  if (!args.at_start) {
    if (args.pose.empty()) throw ConfigError("lagr render: give --pose X,Y,YAW_DEG or --at-start");
    pose = ParsePose(args.pose);
  }
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  sim::Renderer renderer(world, heightfield);
  const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, pose.x(), pose.y(), pose.z() * std::numbers::pi / 180);
  // The vehicle is not drawn, but with shadows on it casts its shadow, standing there.
  const sim::ShadowCaster caster = sim::ChassisShadowCaster(robot.body, X_WV);
  perception::StereoOptions stereo_options;
  stereo_options.mode = args.ideal ? perception::StereoMode::kIdeal : perception::StereoMode::kSgbm;
  perception::StereoRange stereo(stereo_options);
  const sim::CameraNoise noise{rig.noise_sigma, rig.exposure_gain};

  fmt::print("render {} at east {:.2f} m, north {:.2f} m, yaw {:.1f} deg (ground z {:.2f} m); {}\n", world_path, pose.x(),
             pose.y(), pose.z(), X_WV.translation().z(), renderer.context().renderer());
  const int pairs = static_cast<int>(rig.pairs.size());
  std::vector<cv::Mat> composite_top(pairs), composite_bottom(pairs);
  for (int p = 0; p < pairs; ++p) {
    const StereoPairModel model = rig.PairModel(p);
    const auto render = [&](const sim::CameraNoise& n) {
      return sim::RenderStereoFrame(renderer, X_WV, model, p, 0.0, n, MixSeed(world.course.seed, p), args.ideal,
                                    caster);
    };
    sim::StereoRenderResult r = render(noise);
    if (rig.exposure == sim::ExposureMode::kAuto) {
      // A still view's gain converges to the wanted gain of what it sees.
      const sim::AutoExposure exposure(rig.auto_exposure, rig.period_s(), rig.exposure_gain);
      sim::CameraNoise settled = noise;
      settled.exposure_gain = exposure.WantedGain(r.metered_grey);
      r = render(settled);
      fmt::print("  {} pair: auto exposure settled at gain {:.3f} (metered grey {:.1f} at unit gain)\n",
                 rig.pairs[p].name, settled.exposure_gain, r.metered_grey);
    }
    const perception::RangeImage range = stereo.ComputeRange(r.frame, X_WV);
    const std::string& name = rig.pairs[p].name;
    const sim::RenderedView* views[2] = {&r.left_truth, &r.right_truth};
    const ImageRgb8* images[2] = {&r.frame.left, &r.frame.right};
    for (int eye = 0; eye < 2; ++eye) {
      const std::string prefix = fmt::format("{}/{}_pair_{}", args.out, name, eye == 0 ? "left" : "right");
      WritePng(prefix + "_rgb.png", ToBgr(*images[eye]));
      WritePng(prefix + "_depth.png", DepthColour(views[eye]->depth_m));
      WritePng(prefix + "_labels.png", LabelColour(views[eye]->labels, views[eye]->rgb));
    }
    const int nd = stereo_options.NumDisparitiesFor(model.intrinsics.fx_px, model.baseline_m);
    WritePng(fmt::format("{}/{}_pair_disparity.png", args.out, name), DisparityColour(stereo.last_disparity_px(), nd));
    // Truth summary of the left eye.
    size_t counts[3] = {0, 0, 0}, near = 0, far = 0;
    for (sim::TrueClass c : r.left_truth.labels.true_class) ++counts[static_cast<int>(c)];
    for (perception::RangeState s : range.state) {
      near += s == perception::RangeState::kNear;
      far += s == perception::RangeState::kFar;
    }
    const double n = static_cast<double>(range.state.size());
    fmt::print("  {} pair: ground {:.0f} %, obstacle {:.0f} %, sky {:.0f} %; stereo near {:.0f} %, far {:.0f} %\n", name,
               100 * counts[1] / n, 100 * counts[2] / n, 100 * counts[0] / n, 100 * near / n, 100 * far / n);
    composite_top[p] = ToBgr(r.frame.left);
    composite_bottom[p] = LabelColour(r.left_truth.labels, r.left_truth.rgb);
  }
  // The pairs look across each other (the robot's right pair looks left): the
  // last pair on the left, as the operator sees the world.
  std::reverse(composite_top.begin(), composite_top.end());
  std::reverse(composite_bottom.begin(), composite_bottom.end());
  cv::Mat top, bottom, composite;
  cv::hconcat(composite_top, top);
  cv::hconcat(composite_bottom, bottom);
  cv::vconcat(top, bottom, composite);
  WritePng(args.out + "/operator_view.png", composite);
  fmt::print("  wrote {} cameras x (rgb, depth, labels), {} disparity images and operator_view.png to {}\n", 2 * pairs,
             pairs, args.out);
  return 0;
}

CommandRun SetUpRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  app.add_option("world", args->world, "World file, or a name in worlds/ (e.g. field)")->required();
  app.add_option("--pose", args->pose, "Vehicle pose X,Y,YAW_DEG (east m, north m, heading deg from east)");
  app.add_flag("--at-start", args->at_start, "Stand at the course start");
  app.add_option("--out", args->out, "Output folder")->required();
  app.add_option("--vehicle", args->vehicle_yaml, "Vehicle file (default: vehicle/lagr.yaml)");
  app.add_flag("--ideal", args->ideal, "Disparity from rendered depth (stereo: ideal) instead of SGBM");
  return [args]() { return RunRender(*args); };
}

const bool kRegistered = RegisterCommand(
    {"render", "Render the cameras at a pose: rgb, depth, labels, disparity and an operator view", &SetUpRender});

}  // namespace
}  // namespace lagr::tools
