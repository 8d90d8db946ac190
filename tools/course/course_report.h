// CourseReport: DIR/report.html, one self-contained page (images embedded as
// data: URIs, charts as inline SVG, no scripts, no external files) that reads
// offline: the runs' paths over the true map and the learned world model, a
// bar chart of run times beside the geometry and oracle baselines, the learned
// models with their traversability, and operator-view frames (paper Fig. 7).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tools/course/course_results.h"

namespace lagr::tools {

struct ReportImage {
  std::string title;
  std::string caption;
  std::vector<uint8_t> png;  // encoded PNG bytes
};

// One learned model as the report shows it.
struct ReportModel {
  int id = 0;
  std::string label_type;          // GROUND or OBSTACLE (the type it was built from)
  double obstacle_probability = 0; // 0 traversable .. 1 obstacle
  int64_t points = 0;
  bool shadow = false;
  std::vector<float> rg_hist, gb_hist, intensity_hist, lbp_hist;  // 8 bins each, normalized
  double contrast = 0;
};

struct CourseReportInputs {
  CourseResults results;
  // Per-run times (s) of baselines run on the same world and seed, by mode name.
  std::map<std::string, std::vector<double>> baseline_times_s;
  std::vector<ReportImage> maps;            // paths over the true map, over the world model, ...
  std::vector<ReportImage> operator_views;  // stereo images with the learner's classification
  std::vector<ReportModel> models;
};

std::string RenderCourseReportHtml(const CourseReportInputs& inputs);

// Base64 of bytes (RFC 4648, with padding).
std::string Base64(const std::vector<uint8_t>& bytes);

}  // namespace lagr::tools
