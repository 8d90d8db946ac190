#include "planner/planning/cost_map_image.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tools/common/atomic_file.h"

namespace lagr::planner {

void WriteCostMapPng(const std::string& file, const CostMap& map, const Path* planned, const Path* driven,
                     const CostMapImageOptions& options) {
  const GridGeometry& g = map.geometry();
  const int k = std::max(1, options.pixels_per_cell);
  cv::Mat img(g.height * k, g.width * k, CV_8UC3);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      cv::Vec3b bgr;
      if (map.IsLethal(ix, iy)) {
        bgr = {0, 0, 0};
      } else if (map.IsUnknown(ix, iy)) {
        bgr = {150, 150, 150};
      } else {
        const double f = std::clamp(map.Cost(ix, iy) / options.max_cost, 0.0, 1.0);
        // green -> yellow -> red
        const int r = static_cast<int>(255 * std::min(1.0, 2.0 * f));
        const int gr = static_cast<int>(200 * std::min(1.0, 2.0 * (1.0 - f)));
        bgr = {0, static_cast<uint8_t>(gr), static_cast<uint8_t>(r)};
      }
      const int row = (g.height - 1 - iy) * k;  // north up
      img(cv::Rect(ix * k, row, k, k)).setTo(cv::Scalar(bgr[0], bgr[1], bgr[2]));
    }
  }
  auto to_px = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d r = (p - g.origin_W_m) / g.resolution_m * k;
    return cv::Point(static_cast<int>(r.x()), g.height * k - 1 - static_cast<int>(r.y()));
  };
  auto draw = [&](const Path* path, const cv::Scalar& colour) {
    if (path == nullptr) return;
    for (size_t i = 1; i < path->points_W_m.size(); ++i)
      cv::line(img, to_px(path->points_W_m[i - 1]), to_px(path->points_W_m[i]), colour, std::max(1, k / 2),
               cv::LINE_8);
  };
  draw(driven, cv::Scalar(255, 255, 0));
  draw(planned, cv::Scalar(255, 0, 255));
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("cannot encode PNG for " + file);
  WriteFileAtomically(file, std::span<const uint8_t>(png.data(), png.size()));
}

}  // namespace lagr::planner
