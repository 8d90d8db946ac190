#include "tools/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "tools/common/markup_escape.h"
#include "tools/stats/performance_profile.h"
#include "tools/sweep/eval_metrics.h"

namespace lagr::tools {
namespace {

const char* const kModeColors[] = {"#2b7bba", "#999999", "#2ca25f", "#e6550d", "#756bb1", "#d6616b", "#8c6d31",
                                   "#17becf"};

std::string Num(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "&ndash;"; }

std::string WithInterval(double point, double lower, double upper, int digits) {
  if (!std::isfinite(point)) return "&ndash;";
  return fmt::format("<b>{}</b> <small>[{}, {}]</small>", Num(point, digits), Num(lower, digits), Num(upper, digits));
}
std::string WithInterval(const Estimate& e, int digits) { return WithInterval(e.iqm, e.ci_lower, e.ci_upper, digits); }
std::string WithInterval(const Rate& r, int digits) { return WithInterval(r.value, r.ci_lower, r.ci_upper, digits); }

struct Plot {  // the frame shared by the two charts of a world
  double width = 640, height = 290, left = 56, right = 16, top = 16, bottom = 56;
  double x0() const { return left; }
  double x1() const { return width - right; }
  double y0() const { return height - bottom; }  // the axis line
  double y1() const { return top; }
};

std::string SvgOpen(const Plot& p, const std::string& label) {
  return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
                     "aria-label=\"{}\" style=\"font-family:sans-serif\">\n",
                     p.width, p.height, EscapeMarkup(label));
}

// Horizontal grid lines and labels for 0..max (y axis), with the axis title.
std::string ValueGrid(const Plot& p, double max, const std::string& title, int digits) {
  std::string svg;
  for (int tick = 0; tick <= 4; ++tick) {
    const double y = p.y0() - (p.y0() - p.y1()) * tick / 4.0;
    svg += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"end\">{:.{}f}</text>\n",
                       p.x0(), p.x1(), y, y, p.x0() - 4, y + 4, max * tick / 4.0, digits);
  }
  const double mid = (p.y0() + p.y1()) / 2;
  return svg + fmt::format("<text x=\"12\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"middle\" "
                           "transform=\"rotate(-90 12 {:.1f})\">{}</text>\n",
                           mid, mid, EscapeMarkup(title));
}

std::string Legend(const Plot& p, const std::vector<std::string>& modes) {
  std::string svg;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const double x = p.x0() + 120.0 * m;
    svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"12\" fill=\"{}\"/>"
                       "<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"12\">{}</text>\n",
                       x, p.height - 14, kModeColors[m % 8], x + 16, p.height - 4, EscapeMarkup(modes[m]));
  }
  return svg;
}

// Every seed's time per run index (one column per mode within a run), the
// IQM as a bar and its interval as a line; hollow dots did not reach the goal.
std::string StripPlot(const SweepSummary& s, const std::string& world, const std::vector<std::string>& modes) {
  Plot p;
  double max_t = 1.0;
  for (const CellResult& r : s.cells_results) {
    if (r.cell.world == world) {
      for (double t : r.times_s) max_t = std::max(max_t, t);
    }
  }
  max_t = std::ceil(max_t / 10.0) * 10.0;
  const auto y_of = [&](double t) { return p.y0() - (p.y0() - p.y1()) * t / max_t; };
  std::string svg = SvgOpen(p, "run times of " + world) + ValueGrid(p, max_t, "time (s)", 0);
  const double group_w = (p.x1() - p.x0()) / s.runs;
  const double slot_w = group_w * 0.8 / std::max<std::size_t>(1, modes.size());
  for (int k = 1; k <= s.runs; ++k) {
    const double gx = p.x0() + group_w * (k - 1);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"middle\">run {}</text>\n",
                       gx + group_w / 2, p.y0() + 16, k);
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const double cx = gx + group_w * 0.1 + slot_w * (m + 0.5);
      const char* color = kModeColors[m % 8];
      int i = 0;
      for (const CellResult& r : s.cells_results) {
        if (r.cell.world != world || r.cell.mode != modes[m] || static_cast<int>(r.times_s.size()) < k) continue;
        const double jitter = ((i++ % 5) - 2) * slot_w * 0.06;
        const bool reached = r.reached[k - 1];
        svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"{}\" stroke=\"{}\" "
                           "fill-opacity=\"0.7\"><title>{} seed {} run {}: {:.1f} s{}</title></circle>\n",
                           cx - slot_w * 0.2 + jitter, y_of(r.times_s[k - 1]), reached ? color : "none", color,
                           EscapeMarkup(modes[m]), r.cell.seed, k, r.times_s[k - 1], reached ? "" : " (not reached)");
      }
      for (const GroupSummary& g : s.groups) {
        if (g.world != world || g.mode != modes[m]) continue;
        const Estimate& e = g.runs[k - 1].time_s;
        if (e.n == 0) continue;
        svg += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#222\"/>"
                           "<line x1=\"{3:.1f}\" x2=\"{4:.1f}\" y1=\"{5:.1f}\" y2=\"{5:.1f}\" stroke=\"#222\" "
                           "stroke-width=\"2.5\"><title>IQM {6:.1f} s [{7:.1f}, {8:.1f}]</title></line>\n",
                           cx + slot_w * 0.2, y_of(e.ci_lower), y_of(e.ci_upper), cx, cx + slot_w * 0.4,
                           y_of(e.iqm), e.iqm, e.ci_lower, e.ci_upper);
      }
    }
  }
  return svg + Legend(p, modes) + "</svg>\n";
}

// The share of seeds whose last run reached the goal within tau seconds.
std::string ProfilePlot(const SweepSummary& s, const std::string& world, const std::vector<std::string>& modes) {
  Plot p;
  std::map<std::string, std::vector<stats::ProfileRun>> runs;
  double max_t = 1.0;
  for (const CellResult& r : s.cells_results) {
    if (r.cell.world != world || r.times_s.empty()) continue;
    runs[r.cell.mode].push_back({r.times_s.back(), r.reached.back()});
    max_t = std::max(max_t, r.times_s.back());
  }
  max_t = std::ceil(max_t / 10.0) * 10.0;
  const auto x_of = [&](double t) { return p.x0() + (p.x1() - p.x0()) * t / max_t; };
  const auto y_of = [&](double f) { return p.y0() - (p.y0() - p.y1()) * f; };
  std::string svg = SvgOpen(p, "performance profile of " + world) + ValueGrid(p, 1.0, "share of seeds", 2);
  for (int tick = 0; tick <= 5; ++tick) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"middle\">{:.0f}</text>\n",
                       x_of(max_t * tick / 5.0), p.y0() + 14, max_t * tick / 5.0);
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"middle\">last run reached the "
                     "goal within &#964; s</text>\n",
                     (p.x0() + p.x1()) / 2, p.y0() + 28);
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const std::vector<stats::ProfileRun>& r = runs[modes[m]];
    std::vector<double> taus;
    for (const stats::ProfileRun& run : r) taus.push_back(run.time_s);
    std::sort(taus.begin(), taus.end());
    taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
    const std::vector<double> share = stats::PerformanceProfile(r, taus);
    std::string points = fmt::format("{:.1f},{:.1f}", x_of(0), y_of(0));
    double level = 0.0;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      points += fmt::format(" {0:.1f},{1:.1f} {0:.1f},{2:.1f}", x_of(taus[i]), y_of(level), y_of(share[i]));
      level = share[i];
    }
    points += fmt::format(" {:.1f},{:.1f}", x_of(max_t), y_of(level));
    svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", points,
                       kModeColors[m % 8]);
  }
  return svg + Legend(p, modes) + "</svg>\n";
}

std::string WorldSection(const SweepSummary& s, const std::string& world, const std::vector<std::string>& modes) {
  std::string html = fmt::format("<h2>World <code>{}</code></h2>\n<table><tr><th>mode</th><th>cells complete</th>"
                                 "<th>reached goal</th>",
                                 EscapeMarkup(world));
  for (int k = 1; k <= s.runs; ++k) html += fmt::format("<th>run {} time (s): IQM [95 % CI], median</th>", k);
  if (s.runs > 1) html += fmt::format("<th>run {} / run 1</th>", s.runs);
  html += "</tr>\n";
  for (const GroupSummary& g : s.groups) {
    if (g.world != world) continue;
    html += fmt::format("<tr><td>{}</td><td class=\"{}\">{} / {}</td><td>{}</td>", EscapeMarkup(g.mode),
                        g.complete == g.cells ? "good" : "bad", g.complete, g.cells,
                        WithInterval(g.reached_goal_rate, 2));
    for (const RunSummary& r : g.runs) {
      html += fmt::format("<td>{}, {}</td>", WithInterval(r.time_s, 1), Num(r.time_s.median, 1));
    }
    if (s.runs > 1) html += fmt::format("<td>{}</td>", WithInterval(g.last_over_first, 2));
    html += "</tr>\n";
  }
  html += "</table>\n<p>Run times, every seed (hollow: did not reach the goal, counted at the time it was stopped); "
          "bar: IQM, line: its 95 % interval.</p>\n" +
          StripPlot(s, world, modes);
  html += "<p>Performance profile of the last run.</p>\n" + ProfilePlot(s, world, modes);
  return html;
}

std::string ComparisonRows(const std::vector<ModeComparison>& comparisons) {
  std::string html;
  for (const ModeComparison& c : comparisons) {
    html += fmt::format("<tr><td>{}</td><td>{} / {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                        EscapeMarkup(c.world), EscapeMarkup(c.mode), EscapeMarkup(c.baseline), c.run, c.paired_seeds,
                        WithInterval(c.time_ratio, 2), Num(c.time_ratio.median, 2),
                        WithInterval(c.probability_of_improvement, 2));
  }
  return html;
}

std::string CellRows(const SweepSummary& s) {
  std::string html;
  for (const CellResult& r : s.cells_results) {
    std::string times;
    for (std::size_t k = 0; k < r.times_s.size(); ++k) {
      times += fmt::format("{}{}{}", k ? " / " : "", Num(r.times_s[k], 1), r.reached[k] ? "" : "&#10007;");
    }
    std::string link = "&ndash;";
    if (r.has_report) link = fmt::format("<a href=\"{}/report.html\">report</a>", EscapeMarkup(r.cell.dir));
    if (r.state == CellState::kFailed) {
      link = fmt::format("<a href=\"{}/failed.json\">failed.json</a>: {}", EscapeMarkup(r.cell.dir),
                         EscapeMarkup(r.failure));
    }
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td><code>{}</code></td>"
                        "<td>{}</td><td style=\"text-align:left\">{}</td></tr>\n",
                        EscapeMarkup(r.cell.world), EscapeMarkup(r.cell.mode), r.cell.seed,
                        r.state == CellState::kComplete ? "good" : "bad", ToString(r.state),
                        EscapeMarkup(r.output_digest), times, link);
  }
  return html;
}

// The page up to its title, the same for both tasks.
std::string PageHead(const SweepSummary& s) {
  return fmt::format(R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lagr sweep: {0}</title>
<style>
body{{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}}
table{{border-collapse:collapse;margin:1em 0}} td,th{{border:1px solid #ccc;padding:4px 8px;text-align:right}}
th{{background:#f3f3f3}} .bad{{color:#b00}} .good{{color:#070}} small{{color:#666}}
</style></head><body>
<h1>Sweep <code>{0}</code></h1>
)",
                     EscapeMarkup(s.experiment));
}

std::string ExpectationsSection(const SweepSummary& s) {
  if (s.expectations.empty()) return "";
  std::string html = "<h2>Expectations</h2>\n<table><tr><th>expectation</th><th>measured</th><th>IQM or value [95 % CI]</th>"
                     "<th>n</th><th>verdict</th></tr>\n";
  for (const ExpectationResult& r : s.expectations) {
    const std::string verdict = r.passed ? "passed" : (r.incomplete_cells > 0 ? "error: cells not complete" : "FAILED");
    html += fmt::format("<tr><td style=\"text-align:left\">{}</td><td>{}</td><td>{}</td><td>{}</td>"
                        "<td class=\"{}\">{}</td></tr>\n",
                        EscapeMarkup(r.expectation.Describe()), Num(r.measured, 3),
                        WithInterval(r.point, r.ci_lower, r.ci_upper, 3), r.n, r.passed ? "good" : "bad", verdict);
  }
  return html + "</table>\n";
}

// Task eval: one table of world groups over the metrics named, each IQM [95 % CI], median and n.
std::string EvalMetricTable(const SweepSummary& s, const std::string& title, const std::vector<std::string>& names) {
  std::vector<std::size_t> columns;
  std::string html = fmt::format("<h2>{}</h2>\n<table><tr><th>world group</th>", EscapeMarkup(title));
  for (const std::string& name : names) {
    columns.push_back(EvalMetricIndex(name));
    html += fmt::format("<th>{}: IQM [95 % CI], median (n)</th>", EscapeMarkup(EvalMetrics()[columns.back()].doc));
  }
  html += "</tr>\n";
  for (const EvalGroupSummary& g : s.eval_groups) {
    html += fmt::format("<tr><td><code>{}</code></td>", EscapeMarkup(g.group));
    for (std::size_t k : columns) {
      const Estimate& e = g.metrics[k];
      html += fmt::format("<td>{}, {} ({})</td>", WithInterval(e, 1), Num(e.median, 1), e.n);
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string EvalCellRows(const SweepSummary& s) {
  std::string html;
  const auto value = [](const CellResult& r, const char* name) {
    const std::optional<double>& v = r.eval.metrics.at(EvalMetricIndex(name));
    return v ? Num(*v, 1) : std::string("n/a");
  };
  for (const CellResult& r : s.cells_results) {
    std::string figures = "<td></td><td></td><td></td><td></td><td></td><td></td>";
    std::string link = "&ndash;";
    if (r.state == CellState::kComplete) {
      figures = fmt::format("<td>{}</td><td>{} ({} / {})</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
                            r.eval.reached_goal ? "yes" : "no", r.eval.points, r.eval.obstacle_points,
                            r.eval.ground_points, value(r, "percent_correct"), value(r, "beyond_stereo_percent_correct"),
                            value(r, "obstacle_recall"), value(r, "balanced_accuracy"));
    }
    if (r.has_report) link = fmt::format("<a href=\"{}/eval.md\">eval.md</a>", EscapeMarkup(r.cell.dir));
    if (r.state == CellState::kFailed) {
      link = fmt::format("<a href=\"{}/failed.json\">failed.json</a>: {}", EscapeMarkup(r.cell.dir),
                         EscapeMarkup(r.failure));
    }
    html += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"{}\">{}</td>{}<td style=\"text-align:left\">{}</td></tr>\n",
                        EscapeMarkup(r.cell.world), r.cell.seed, r.state == CellState::kComplete ? "good" : "bad",
                        ToString(r.state), figures, link);
  }
  return html;
}

std::string RenderEvalReportHtml(const SweepSummary& s) {
  std::string html = PageHead(s) + fmt::format(R"(<p>Experiment file <code>{0}</code>, task eval: each cell is one <code>lagr eval</code>, the learner
driven once from an empty start and scored against the true labels (docs/evaluation.md); {1} cells,
<span class="{2}">{3} complete, {4} failed, {5} missing</span>. Figures are percentages. A generated world's family
is one group (<code>FAMILY-*</code>); <code>all</code> pools every cell, each world file and each family a stratum.
Aggregates over cells are interquartile means (IQM) with {6:.0f} % stratified percentile bootstrap intervals
({7} resamples, seed {8}) and medians, after Agarwal et al. (2021); a cell where a metric is undefined (e.g. no
truly obstacle point for obstacle recall) is left out of it, and n counts the cells used.</p>
)",
                                               EscapeMarkup(s.file), s.cells, s.complete == s.cells ? "good" : "bad",
                                               s.complete, s.failed, s.missing, s.bootstrap.confidence * 100,
                                               s.bootstrap.resamples, s.bootstrap.seed);
  html += ExpectationsSection(s);
  html += "<h2>Points</h2>\n<table><tr><th>world group</th><th>worlds</th><th>cells complete</th><th>points</th>"
          "<th>truly obstacle</th><th>truly ground</th></tr>\n";
  for (const EvalGroupSummary& g : s.eval_groups) {
    html += fmt::format("<tr><td><code>{}</code></td><td>{}</td><td class=\"{}\">{} / {}</td><td>{}</td><td>{}</td>"
                        "<td>{}</td></tr>\n",
                        EscapeMarkup(g.group), g.worlds.size(), g.complete == g.cells ? "good" : "bad", g.complete,
                        g.cells, g.points, g.obstacle_points, g.ground_points);
  }
  html += "</table>\n";
  html += EvalMetricTable(s, "Percent correct, beside the trivial baselines",
                          {"percent_correct", "within_stereo_percent_correct", "beyond_stereo_percent_correct",
                           "always_ground_percent_correct", "majority_percent_correct"});
  html += EvalMetricTable(s, "Recall per class and balanced accuracy",
                          {"obstacle_recall", "ground_recall", "balanced_accuracy", "beyond_stereo_balanced_accuracy",
                           "beyond_stereo_obstacle_recall"});
  html += "<h2>Cells</h2>\n<table><tr><th>world</th><th>seed</th><th>state</th><th>reached goal</th>"
          "<th>points (obstacle / ground)</th><th>% correct</th><th>beyond stereo % correct</th>"
          "<th>obstacle recall</th><th>balanced accuracy</th><th>eval.md</th></tr>\n" +
          EvalCellRows(s) + "</table>\n</body></html>\n";
  return html;
}

}  // namespace

std::string RenderSweepReportHtml(const SweepSummary& s) {
  if (s.task == ExperimentTask::kEval) return RenderEvalReportHtml(s);
  std::vector<std::string> worlds, modes;
  for (const GroupSummary& g : s.groups) {
    if (std::find(worlds.begin(), worlds.end(), g.world) == worlds.end()) worlds.push_back(g.world);
    if (std::find(modes.begin(), modes.end(), g.mode) == modes.end()) modes.push_back(g.mode);
  }
  std::string html = PageHead(s) + fmt::format(R"(<p>Experiment file <code>{0}</code>: {1} cells, <span class="{2}">{3} complete, {4} failed, {5} missing</span>.
Times are simulation seconds; a run that did not reach the goal counts with the time it was stopped at.
Aggregates over seeds are interquartile means (IQM) with {6:.0f} % stratified percentile bootstrap intervals
({7} resamples, seed {8}) and medians, after Agarwal et al. (2021), "Deep reinforcement learning at the edge of
the statistical precipice". Ratios are taken per seed (paired) and then aggregated.</p>
)",
                                               EscapeMarkup(s.file), s.cells, s.complete == s.cells ? "good" : "bad",
                                               s.complete, s.failed, s.missing, s.bootstrap.confidence * 100,
                                               s.bootstrap.resamples, s.bootstrap.seed);
  html += ExpectationsSection(s);
  for (const std::string& w : worlds) html += WorldSection(s, w, modes);
  if (!s.all_worlds.empty()) {
    html += "<h2>All worlds</h2>\n<p>Per-seed values of every world pooled, each world a stratum of the "
            "bootstrap.</p>\n<table><tr><th>mode</th><th>reached goal</th>";
    for (int k = 2; k <= s.runs; ++k) html += fmt::format("<th>run {} / run 1</th>", k);
    html += "</tr>\n";
    for (const AllWorldsSummary& a : s.all_worlds) {
      html += fmt::format("<tr><td>{}</td><td>{}</td>", EscapeMarkup(a.mode), WithInterval(a.reached_goal_rate, 2));
      for (int k = 2; k <= s.runs; ++k) html += fmt::format("<td>{}</td>", WithInterval(a.ratio_to_run1[k - 1], 2));
      html += "</tr>\n";
    }
    html += "</table>\n";
  }
  const std::string comparison_head =
      "<table><tr><th>world</th><th>time ratio</th><th>run</th><th>paired seeds</th><th>IQM [95 % CI]</th>"
      "<th>median</th><th>probability of improvement [95 % CI]</th></tr>\n";
  if (!s.comparisons.empty()) {
    html += "<h2>Paired comparisons</h2>\n<p>Time ratio of each seed's run in one mode to the same seed's run in the "
            "other (below 1: faster); probability of improvement: the chance that a run of the first mode is faster "
            "than a run of the second (0.5: no difference).</p>\n" +
            comparison_head + ComparisonRows(s.comparisons) + "</table>\n";
  }
  if (!s.attribution.empty()) {
    std::vector<ModeComparison> rows;
    for (const Attribution& a : s.attribution) rows.push_back(a.comparison);
    html += "<h2>Attribution</h2>\n<p>Each run without one component (<code>learn-no-X</code>) against the same run "
            "of the full system (<code>learn</code>), paired by seed: a ratio above 1 is the time the component saves "
            "in that run, below 1 what it costs.</p>\n" +
            comparison_head + ComparisonRows(rows) + "</table>\n";
  }
  html += "<h2>Cells</h2>\n<table><tr><th>world</th><th>mode</th><th>seed</th><th>state</th><th>output digest</th>"
          "<th>run times (s)</th><th>report</th></tr>\n" +
          CellRows(s) + "</table>\n</body></html>\n";
  return html;
}

}  // namespace lagr::tools
