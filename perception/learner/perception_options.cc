#include "perception/learner/perception_options.h"

#include "perception/stereo/stereo_options.h"

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::perception {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError(what);
}

}  // namespace

void PerceptionOptions::Validate() const {
  Require(max_step_m > 0, fmt::format("max_step_m ({}) must be positive", max_step_m));
  Require(max_ground_slope > 0, fmt::format("max_ground_slope ({}) must be positive", max_ground_slope));
  Require(grid_cells >= 3 && grid_cells % 2 == 1,
          fmt::format("grid_cells ({}) must be odd and at least 3", grid_cells));
  Require(cell_size_m > 0, fmt::format("cell_size_m ({}) must be positive", cell_size_m));
  Require(min_cell_points >= 1, fmt::format("min_cell_points ({}) must be at least 1", min_cell_points));
  Require(min_label_fraction > 0.5 && min_label_fraction <= 1.0,
          fmt::format("min_label_fraction ({}) must be in (0.5, 1]", min_label_fraction));
  Require(merge_threshold > 0, fmt::format("merge_threshold ({}) must be positive", merge_threshold));
  Require(model_limit >= 2, fmt::format("model_limit ({}) must be at least 2", model_limit));
  Require(model_freeze_points >= min_cell_points,
          fmt::format("model_freeze_points ({}) must be at least min_cell_points ({})",
                      model_freeze_points, min_cell_points));
  Require(sweep_period_s > 0, fmt::format("sweep_period_s ({}) must be positive", sweep_period_s));
  for (const auto& [name, w] : {std::pair{"weights.rg", weights.rg}, std::pair{"weights.gb", weights.gb},
                                std::pair{"weights.intensity", weights.intensity},
                                std::pair{"weights.lbp", weights.lbp},
                                std::pair{"weights.contrast", weights.contrast}}) {
    Require(w >= 0, fmt::format("{} ({}) must not be negative", name, w));
  }
  Require(weights.rg + weights.gb + weights.intensity + weights.lbp + weights.contrast > 0,
          "weights: at least one feature weight must be positive");
  Require(traversable_below > 0 && traversable_below < 1,
          fmt::format("traversable_below ({}) must be in (0, 1)", traversable_below));
  Require(footprint_length_m > 0, fmt::format("footprint_length_m ({}) must be positive", footprint_length_m));
  Require(footprint_width_m > 0, fmt::format("footprint_width_m ({}) must be positive", footprint_width_m));
  Require(bumper_ahead_m >= 0, fmt::format("bumper_ahead_m ({}) must not be negative", bumper_ahead_m));
  Require(drive_over_model_points >= 0,
          fmt::format("drive_over_model_points ({}) must not be negative", drive_over_model_points));
  Require(bumper_model_points >= 0,
          fmt::format("bumper_model_points ({}) must not be negative", bumper_model_points));
  Require(driven_obstacle_probability >= 0 && driven_obstacle_probability <= 1,
          fmt::format("driven_obstacle_probability ({}) must be in [0, 1]", driven_obstacle_probability));
  Require(bumper_obstacle_probability >= 0 && bumper_obstacle_probability <= 1,
          fmt::format("bumper_obstacle_probability ({}) must be in [0, 1]", bumper_obstacle_probability));
  Require(slip_threshold >= 0 && slip_threshold < 1,
          fmt::format("slip_threshold ({}) must be in [0, 1)", slip_threshold));
  Require(motor_current_threshold_a >= 0,
          fmt::format("motor_current_threshold_a ({}) must not be negative", motor_current_threshold_a));
  Require(motor_current_full_a > motor_current_threshold_a,
          fmt::format("motor_current_full_a ({}) must exceed motor_current_threshold_a ({})",
                      motor_current_full_a, motor_current_threshold_a));
  Require(strain_max_obstacle_probability >= 0 && strain_max_obstacle_probability <= 1,
          fmt::format("strain_max_obstacle_probability ({}) must be in [0, 1]",
                      strain_max_obstacle_probability));
  Require(change_epsilon >= 0, fmt::format("change_epsilon ({}) must not be negative", change_epsilon));
  Require(window_px >= 3, fmt::format("window_px ({}) must be at least 3", window_px));
  Require(accept_threshold > 0, fmt::format("accept_threshold ({}) must be positive", accept_threshold));
  Require(beyond_stereo_near_fraction >= 0 && beyond_stereo_near_fraction <= 1,
          fmt::format("beyond_stereo_near_fraction ({}) must be in [0, 1]", beyond_stereo_near_fraction));
  Require(max_projection_range_m > 0,
          fmt::format("max_projection_range_m ({}) must be positive", max_projection_range_m));
}

PerceptionOptions DecodePerceptionOptions(YamlMap& m) {
  PerceptionOptions o;
  const Range pos = Range::Positive();
  const Range nonneg = Range::NonNegative();
  const Range unit = Range::Closed(0.0, 1.0);
  o.max_step_m = m.Get("max_step_m", o.max_step_m, pos);
  o.max_ground_slope = m.Get("max_ground_slope", o.max_ground_slope, pos);
  o.front_wheel_contact_x_m = m.Get("front_wheel_contact_x_m", o.front_wheel_contact_x_m);
  o.grid_cells = m.GetInt("grid_cells", o.grid_cells, Range::Closed(3, 100001));
  o.cell_size_m = m.Get("cell_size_m", o.cell_size_m, pos);
  o.min_cell_points = m.GetInt("min_cell_points", o.min_cell_points, Range::Closed(1, 1e9));
  o.min_label_fraction = m.Get("min_label_fraction", o.min_label_fraction, Range::LeftOpen(0.5, 1.0));
  o.merge_threshold = m.Get("merge_threshold", o.merge_threshold, pos);
  o.model_limit = m.GetInt("model_limit", o.model_limit, Range::Closed(2, 100000));
  o.model_freeze_points = m.GetInt("model_freeze_points", o.model_freeze_points, Range::Closed(1, 2e9));
  o.sweep_period_s = m.Get("sweep_period_s", o.sweep_period_s, pos);
  if (auto w = m.GetMap("weights")) {
    o.weights.rg = w->Get("rg", o.weights.rg, nonneg);
    o.weights.gb = w->Get("gb", o.weights.gb, nonneg);
    o.weights.intensity = w->Get("intensity", o.weights.intensity, nonneg);
    o.weights.lbp = w->Get("lbp", o.weights.lbp, nonneg);
    o.weights.contrast = w->Get("contrast", o.weights.contrast, nonneg);
    w->Finish();
  }
  o.traversable_below = m.Get("traversable_below", o.traversable_below, Range{0.0, 1.0, true, true});
  o.footprint_length_m = m.Get("footprint_length_m", o.footprint_length_m, pos);
  o.footprint_width_m = m.Get("footprint_width_m", o.footprint_width_m, pos);
  o.bumper_ahead_m = m.Get("bumper_ahead_m", o.bumper_ahead_m, nonneg);
  o.drive_over_model_points = m.Get("drive_over_model_points", o.drive_over_model_points, nonneg);
  o.bumper_model_points = m.Get("bumper_model_points", o.bumper_model_points, nonneg);
  o.driven_obstacle_probability =
      m.Get("driven_obstacle_probability", o.driven_obstacle_probability, unit);
  o.bumper_obstacle_probability =
      m.Get("bumper_obstacle_probability", o.bumper_obstacle_probability, unit);
  o.slip_threshold = m.Get("slip_threshold", o.slip_threshold, Range{0.0, 1.0, false, true});
  o.motor_current_threshold_a = m.Get("motor_current_threshold_a", o.motor_current_threshold_a, nonneg);
  o.motor_current_full_a = m.Get("motor_current_full_a", o.motor_current_full_a, pos);
  o.strain_max_obstacle_probability =
      m.Get("strain_max_obstacle_probability", o.strain_max_obstacle_probability, unit);
  o.change_epsilon = m.Get("change_epsilon", o.change_epsilon, nonneg);
  o.window_px = m.GetInt("window_px", o.window_px, Range::Closed(3, 4096));
  o.accept_threshold = m.Get("accept_threshold", o.accept_threshold, pos);
  o.beyond_stereo_near_fraction =
      m.Get("beyond_stereo_near_fraction", o.beyond_stereo_near_fraction, unit);
  o.max_projection_range_m = m.Get("max_projection_range_m", o.max_projection_range_m, pos);
  // `stereo` and `stereo_options` share this section; they are decoded (and
  // checked) by perception/stereo/stereo_options.h.
  StereoOptions::FromYaml(m);
  m.Finish();
  try {
    o.Validate();
  } catch (const ConfigError& e) {
    // Cross-field rules: locate the error at the section, name the key.
    m.FailHere(e.what());
  }
  return o;
}

PerceptionOptions LoadPerceptionOptions(const std::string& vehicle_yaml_path) {
  YamlMap root = YamlMap::LoadFile(vehicle_yaml_path);
  YamlMap section = root.RequireMap("perception");
  return DecodePerceptionOptions(section);
}

}  // namespace lagr::perception
