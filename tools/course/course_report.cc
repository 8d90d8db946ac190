#include "tools/course/course_report.h"

#include "tools/course/course_images.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/common/markup_escape.h"

namespace lagr::tools {
namespace {

std::string Escape(const std::string& s) { return EscapeMarkup(s); }

std::string Figure(const ReportImage& img, int max_width_px) {
  return fmt::format(
      "<figure><img alt=\"{0}\" style=\"max-width:{3}px;width:100%\" src=\"data:image/png;base64,{2}\">"
      "<figcaption><b>{0}</b> {1}</figcaption></figure>\n",
      Escape(img.title), Escape(img.caption), Base64(img.png), max_width_px);
}

// Grouped bar chart of run times: one group per run, one bar per mode.
std::string TimesChart(const CourseReportInputs& in) {
  std::vector<std::pair<std::string, std::vector<double>>> series;
  std::vector<double> main_times;
  for (const auto& r : in.results.runs) main_times.push_back(r.time_s);
  series.emplace_back(in.results.mode, main_times);
  for (const auto& [mode, times] : in.baseline_times_s) {
    if (mode != in.results.mode) series.emplace_back(mode, times);
  }
  std::size_t groups = 0;
  double max_t = 1.0;
  for (const auto& [_, t] : series) {
    groups = std::max(groups, t.size());
    for (double v : t) max_t = std::max(max_t, v);
  }
  static const char* kColors[] = {"#2b7bba", "#999999", "#2ca25f", "#e6550d"};
  const int width = 640, height = 260, left = 50, bottom = 30, top = 20;
  const double group_w = (width - left - 10) / std::max<double>(1, groups);
  const double bar_w = group_w * 0.8 / std::max<double>(1, series.size());
  std::string svg = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
                                "role=\"img\" aria-label=\"run times\">\n",
                                width, height + 30);
  const double plot_h = height - bottom - top;
  for (int tick = 0; tick <= 4; ++tick) {
    const double v = max_t * tick / 4.0;
    const double y = top + plot_h - plot_h * tick / 4.0;
    svg += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"end\">{:.0f}</text>\n",
                       left, width - 10, y, y, left - 4, y + 4, v);
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    const auto& [mode, times] = series[s];
    for (std::size_t g = 0; g < times.size(); ++g) {
      const double h = plot_h * times[g] / max_t;
      const double x = left + g * group_w + group_w * 0.1 + s * bar_w;
      svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\">"
                         "<title>{} run {}: {:.1f} s</title></rect>"
                         "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" text-anchor=\"middle\">{:.0f}</text>\n",
                         x, top + plot_h - h, bar_w - 2, h, kColors[s % 4], Escape(mode), g + 1, times[g],
                         x + bar_w / 2 - 1, top + plot_h - h - 3, times[g]);
    }
  }
  for (std::size_t g = 0; g < groups; ++g) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">run {}</text>\n",
                       left + g * group_w + group_w / 2, height - bottom + 16, g + 1);
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\"/>"
                       "<text x=\"{}\" y=\"{}\" font-size=\"12\">{}</text>\n",
                       left + 110 * s, height + 8, kColors[s % 4], left + 110 * s + 16, height + 18,
                       Escape(series[s].first));
  }
  svg += fmt::format("<text x=\"12\" y=\"{}\" font-size=\"12\" transform=\"rotate(-90 12 {})\">time (s)</text>\n",
                     top + plot_h / 2, top + plot_h / 2);
  return svg + "</svg>\n";
}

std::string HistogramGlyph(const std::vector<float>& h, const char* color) {
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"48\" height=\"20\">";
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double v = std::clamp<double>(h[i], 0.0, 1.0) * 20.0;
    svg += fmt::format("<rect x=\"{}\" y=\"{:.1f}\" width=\"5\" height=\"{:.1f}\" fill=\"{}\"/>", i * 6, 20 - v, v,
                       color);
  }
  return svg + "</svg>";
}

}  // namespace

std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = bytes[i] << 16;
    if (i + 1 < bytes.size()) v |= bytes[i + 1] << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += (i + 1 < bytes.size()) ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string RenderCourseReportHtml(const CourseReportInputs& in) {
  const CourseResults& r = in.results;
  std::string html = fmt::format(R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lagr course: {0} ({1})</title>
<style>
body{{font-family:sans-serif;margin:2em;max-width:1100px;color:#222}}
table{{border-collapse:collapse;margin:1em 0}} td,th{{border:1px solid #ccc;padding:4px 8px;text-align:right}}
th{{background:#f3f3f3}} figure{{display:inline-block;margin:0.5em;vertical-align:top;max-width:520px}}
figcaption{{font-size:0.9em}} .bad{{color:#b00}} .good{{color:#070}}
</style></head><body>
<h1>Course <code>{0}</code>, mode <code>{1}</code>, seed {2}</h1>
<p>World file: <code>{3}</code>. Straight-line distance start to goal: {4:.1f} m.
Times are simulation seconds.</p>
)",
                                 Escape(r.world), Escape(r.mode), r.seed, Escape(r.world_path), r.straight_line_m);
  html += "<h2>Runs</h2>\n<table><tr><th>run</th><th>reached goal</th><th>time (s)</th><th>path (m)</th>"
          "<th>bumper hits</th><th>stalls</th><th>in untraversable (s)</th><th>plans</th><th>models</th>"
          "<th>wall (s)</th><th>real-time factor</th></tr>\n";
  for (const RunResult& run : r.runs) {
    html += fmt::format(
        "<tr><td>{}</td><td class=\"{}\">{}</td><td>{:.1f}</td><td>{:.1f}</td><td>{}</td><td>{}</td><td>{:.1f}</td>"
        "<td>{}</td><td>{}</td><td>{:.1f}</td><td>{:.1f}</td></tr>\n",
        run.run, run.reached_goal ? "good" : "bad", run.reached_goal ? "yes" : "no", run.time_s, run.path_length_m,
        run.bumper_hits, run.stalls, run.time_in_untraversable_s, run.plans, run.models, run.wall_s,
        run.realtime_factor);
  }
  html += "</table>\n";
  auto ratio = [&](int k) {
    auto v = r.RatioToRun1(k);
    return v ? fmt::format("{:.2f}", *v) : std::string("n/a");
  };
  std::string ratios;
  for (int k = 2; k <= static_cast<int>(r.runs.size()); ++k) {
    ratios += fmt::format("{}run {} / run 1: <b>{}</b>", ratios.empty() ? "" : "; ", k, ratio(k));
  }
  if (!ratios.empty()) html += "<p>" + ratios + ".</p>\n";
  html += "<h2>Run times</h2>\n" + TimesChart(in);
  if (!in.maps.empty()) {
    html += "<h2>Paths</h2>\n<p>";
    for (const RunResult& run : r.runs) {
      const Eigen::Vector3i bgr = RunColorBgr(run.run);
      html += fmt::format("<span style=\"display:inline-block;width:1.5em;height:0.6em;background:#{:02x}{:02x}{:02x}\">"
                          "</span> run {}&nbsp;&nbsp; ",
                          bgr.z(), bgr.y(), bgr.x(), run.run);
    }
    html += "</p>\n";
    for (const auto& img : in.maps) html += Figure(img, 520);
  }
  if (!in.models.empty()) {
    html += "<h2>Learned models</h2>\n<table><tr><th>model</th><th>built from</th><th>P(obstacle)</th><th>points</th>"
            "<th>R/G</th><th>G/B</th><th>intensity</th><th>LBP</th><th>contrast</th></tr>\n";
    for (const ReportModel& m : in.models) {
      html += fmt::format(
          "<tr><td>{}{}</td><td>{}</td><td>{:.2f}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{:.3f}</td></tr>\n",
          m.id, m.shadow ? " (shadow)" : "", Escape(m.label_type), m.obstacle_probability, m.points,
          HistogramGlyph(m.rg_hist, "#c33"), HistogramGlyph(m.gb_hist, "#3a3"),
          HistogramGlyph(m.intensity_hist, "#555"), HistogramGlyph(m.lbp_hist, "#36c"), m.contrast);
    }
    html += "</table>\n";
  }
  if (!in.operator_views.empty()) {
    html += "<h2>Operator views</h2>\n<p>Left images of the two stereo pairs with the learner's classification "
            "(as in the paper's Fig. 7).</p>\n";
    for (const auto& img : in.operator_views) html += Figure(img, 1040);
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace lagr::tools
