#include "tools/course/course_images.h"

#include <cmath>

#include <algorithm>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace lagr::tools {
namespace {

std::vector<uint8_t> Encode(const cv::Mat& bgr) {
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", bgr, png)) throw std::runtime_error("PNG encoding failed");
  return png;
}

cv::Mat ToBgr(const ImageRgb8& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

std::vector<ImageRgb8> LeftImages(const CameraTick& tick) {
  std::vector<ImageRgb8> left;
  for (const StereoFrame& f : tick.frames) left.push_back(f.left);
  return left;
}

Eigen::Vector3i RunColorBgr(int run) {
  // Runs 1 to 5 in five well-separated colours; later runs walk the hue circle
  // by the golden angle, so any number of runs stay distinguishable.
  static const Eigen::Vector3i kColors[] = {{255, 64, 0}, {255, 0, 255}, {0, 255, 255}, {255, 255, 0}, {0, 128, 255}};
  if (run >= 1 && run <= 5) return kColors[run - 1];
  const double hue_deg = std::fmod(137.508 * std::max(run, 1), 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue_deg / 2.0, 220, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {c[0], c[1], c[2]};
}

std::vector<uint8_t> DrawPathsOnTrueMap(const sim::TrueMap& map, const sim::World& world,
                                        const std::vector<std::vector<Eigen::Vector2d>>& paths_W_m, int scale) {
  const std::vector<uint8_t> base = sim::EncodeTrueMapPng(map, world);
  cv::Mat img = cv::imdecode(base, cv::IMREAD_COLOR);
  if (img.empty()) throw std::runtime_error("true map PNG did not decode");
  cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  auto to_px = [&](const Eigen::Vector2d& p) {
    const double u = (p.x() - map.min_m().x()) / map.cell_m() * scale;
    const double v = (map.height() - (p.y() - map.min_m().y()) / map.cell_m()) * scale;
    return cv::Point(static_cast<int>(u), static_cast<int>(v));
  };
  for (std::size_t k = 0; k < paths_W_m.size(); ++k) {
    const Eigen::Vector3i c = RunColorBgr(static_cast<int>(k) + 1);
    const auto& path = paths_W_m[k];
    for (std::size_t i = 1; i < path.size(); ++i) {
      cv::line(img, to_px(path[i - 1]), to_px(path[i]), cv::Scalar(c.x(), c.y(), c.z()), 2, cv::LINE_AA);
    }
  }
  cv::circle(img, to_px(world.course.start_m), 3 * scale, cv::Scalar(255, 255, 255), -1);
  cv::circle(img, to_px(world.course.goal_m), static_cast<int>(world.course.goal_tolerance_m / map.cell_m() * scale),
             cv::Scalar(0, 215, 255), 2);
  return Encode(img);
}

std::vector<uint8_t> OperatorViewPng(const std::vector<ImageRgb8>& left_images,
                                     const std::vector<perception::WindowClassification>& classes) {
  if (left_images.empty()) throw std::invalid_argument("OperatorViewPng: no images");
  std::vector<cv::Mat> columns;
  for (std::size_t k = 0; k < left_images.size(); ++k) {
    cv::Mat raw = ToBgr(left_images[k]);
    cv::Mat tinted = raw.clone();
    if (k < classes.size()) {
      const auto& wc = classes[k];
      for (const auto& w : wc.windows) {
        if (w.cls == perception::WindowClass::kUnknown) continue;
        const cv::Rect r(w.u0, w.v0, std::min(wc.window_px, raw.cols - w.u0), std::min(wc.window_px, raw.rows - w.v0));
        const cv::Scalar color = w.cls == perception::WindowClass::kGround ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 230);
        cv::Mat roi = tinted(r);
        cv::Mat fill(roi.size(), roi.type(), color);
        cv::addWeighted(roi, w.beyond_stereo ? 0.7 : 0.45, fill, w.beyond_stereo ? 0.3 : 0.55, 0.0, roi);
      }
    }
    cv::Mat column;
    cv::vconcat(raw, tinted, column);
    columns.push_back(column);
  }
  cv::Mat out;
  cv::hconcat(columns, out);
  return Encode(out);
}

}  // namespace lagr::tools
