#include "perception/learner/perception_options.h"

#include "perception/stereo/stereo_options.h"
#include "vehicle/interface/vehicle_file.h"

namespace lagr::perception {

const char* TextureName(TextureFeature texture) {
  return texture == TextureFeature::kLbp ? "lbp" : "lbp_riu2_multiscale";
}

const Settings<FeatureWeights>& FeatureWeights::Declaration() {
  static const Settings<FeatureWeights> s = [] {
    Settings<FeatureWeights> s("perception.weights", "w_i of Dist(c, m) (§3.1 step 3)");
    s.Field("rg", &FeatureWeights::rg, Range::NonNegative(), "", "R/G histogram");
    s.Field("gb", &FeatureWeights::gb, Range::NonNegative(), "", "G/B histogram");
    s.Field("intensity", &FeatureWeights::intensity, Range::NonNegative(), "", "intensity histogram");
    s.Field("lbp", &FeatureWeights::lbp, Range::NonNegative(), "", "LBP texture histogram (`texture: lbp`)");
    s.Field("contrast", &FeatureWeights::contrast, Range::NonNegative(), "", "|contrast_m − contrast_c|");
    s.Field("lbp_riu2", &FeatureWeights::lbp_riu2, Range::NonNegative(), "",
            "riu2 texture histograms, the mean of the two radii's (`texture: lbp_riu2_multiscale`)");
    s.Rules([](const FeatureWeights& w, const SettingsRules& r) {
      r.Require(w.rg + w.gb + w.intensity + w.lbp + w.lbp_riu2 + w.contrast > 0,
                "at least one feature weight must be positive");
    });
    return s;
  }();
  return s;
}

const Settings<PerceptionOptions>& PerceptionOptions::Declaration() {
  using O = PerceptionOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive(), nonneg = Range::NonNegative(), unit = Range::Closed(0.0, 1.0);
    Settings<O> s("perception", "the learner of Shneier et al.");
    s.Field("max_step_m", &O::max_step_m, pos, "m", "d: the largest step the vehicle can negotiate");
    s.Field("max_ground_slope", &O::max_ground_slope, pos, "rise/run", "steeper than this is \"abrupt\"");
    s.Field("max_climb_slope_deg", &O::max_climb_slope_deg, Range::LeftOpen(0.0, 90.0), "deg",
            "ground fitted steeper than this is OBSTACLE, a smooth face too (90: off)");
    s.Field("slope_patch_m", &O::slope_patch_m, pos, "m", "side of the square of cells whose median heights a cell's plane is fitted to");
    s.Field("slope_fit_max_rms_m", &O::slope_fit_max_rms_m, pos, "m",
            "a steep fit counts only if the cells' heights lie closer to the plane (RMS): a face, not grass or clutter");
    s.Field("slope_fit_min_points", &O::slope_fit_min_points, Range::Closed(3, 1e9), "points", "GROUND points a slope fit's patch needs");
    s.Field("steep_edge_baseline_m", &O::steep_edge_baseline_m, Range::Closed(0.0, 2.0), "m",
            "0: off. Otherwise a cell is also steep when the cell this far away (rounded to whole cells, along a row, "
            "column or diagonal) has a median GROUND height lower than its own by more than tan(max_climb_slope_deg) "
            "times their distance, its own being at most d above the vehicle's, both holding 10 GROUND points within "
            "4 m of the vehicle: both cells and those between become OBSTACLE. It finds the convex edge of a bank falling away, which the "
            "plane over slope_patch_m bends at too much to count as a face and an image column crossing the bank "
            "obliquely follows down as gentle ground");
    s.Field("detect_drops", &O::detect_drops,
            "mark the lips of drops, ground ending in a jump down by more than d (off by default: see the text)");
    s.Field("drop_lip_margin_m", &O::drop_lip_margin_m, nonneg, "m",
            "before a drop's lip (ground ending in a jump down by more than d), this much is OBSTACLE");
    s.Field("grid_cells", &O::grid_cells, Range::Closed(3, 100001), "cells", "cells per side of the occupancy grid",
            IntRule::Odd());
    s.Field("cell_size_m", &O::cell_size_m, pos, "m", "cell side");
    s.Field("min_cell_points", &O::min_cell_points, Range::Closed(1, 1e9), "points", "points a candidate cell needs");
    s.Field("min_label_fraction", &O::min_label_fraction, Range::LeftOpen(0.5, 1.0), "",
            "share of one label a candidate needs");
    s.Field("merge_threshold", &O::merge_threshold, pos, "Dist", "a cell merges into a model under this");
    s.Field("model_limit", &O::model_limit, Range::Closed(2, 100000), "models", "prime models before a forced merge");
    s.Field("model_freeze_points", &O::model_freeze_points, Range::Closed(1, 2e9), "points",
            "a model absorbs no more points after this; at least `min_cell_points`");
    s.Field("sweep_period_s", &O::sweep_period_s, pos, "s", "period of the all-pairs sweep (simulation time)");
    s.Choice("texture", &O::texture,
             {{TextureName(TextureFeature::kLbp), TextureFeature::kLbp},
              {TextureName(TextureFeature::kLbpRiu2Multiscale), TextureFeature::kLbpRiu2Multiscale}},
             "texture histogram: the paper's 3x3 LBP, or riu2 LBP at radii 1 and 2 px");
    s.Section(&O::weights);
    s.Field("traversable_below", &O::traversable_below, Range{0.0, 1.0, true, true}, "probability",
            "traversable type threshold");
    s.Field("bumper_ahead_m", &O::bumper_ahead_m, nonneg, "m",
            "the bumper cell lies this far ahead of the bumper face (the footprint's front)");
    s.Field("drive_over_model_points", &O::drive_over_model_points, nonneg, "points",
            "GROUND evidence per driven cell per frame, to its model");
    s.Field("bumper_model_points", &O::bumper_model_points, nonneg, "points",
            "OBSTACLE evidence per bumper press, to the bumper cell's model");
    s.Field("driven_obstacle_probability", &O::driven_obstacle_probability, unit, "probability",
            "a driven cell's value without strain");
    s.Field("bumper_obstacle_probability", &O::bumper_obstacle_probability, unit, "probability",
            "the bumper cell's value");
    s.Field("slip_threshold", &O::slip_threshold, Range{0.0, 1.0, false, true}, "slip 0..1",
            "slip under which driving counts as effortless");
    s.Field("motor_current_threshold_a", &O::motor_current_threshold_a, nonneg, "A",
            "mean current under which driving counts as effortless");
    s.Field("motor_current_full_a", &O::motor_current_full_a, pos, "A",
            "mean current of the full strain penalty; above `motor_current_threshold_a`");
    s.Field("strain_max_obstacle_probability", &O::strain_max_obstacle_probability, unit, "probability",
            "a driven cell's value at full strain");
    s.Field("change_epsilon", &O::change_epsilon, nonneg, "probability", "a cell is re-sent when its value moves more");
    s.Field("window_px", &O::window_px, Range::Closed(3, 4096), "px", "classification window side");
    s.Field("accept_threshold", &O::accept_threshold, pos, "Dist", "a window's best match is accepted under this");
    s.Field("beyond_stereo_near_fraction", &O::beyond_stereo_near_fraction, unit, "",
            "windows with fewer near-range pixels are beyond stereo");
    s.Field("max_projection_range_m", &O::max_projection_range_m, pos, "m",
            "flat-ground points farther than this are dropped");
    s.Alongside(StereoOptions::Declaration());
    s.Retired("front_wheel_contact_x_m", "the front wheels touch the ground at half of drive.wheelbase_m");
    s.Retired("footprint_length_m", "the footprint is the robot's body: body.length_m");
    s.Retired("footprint_width_m", "the footprint is the robot's body: body.width_m");
    s.Rules([](const O& o, const SettingsRules& r) {
      r.Require(o.model_freeze_points >= o.min_cell_points,
                fmt::format("model_freeze_points ({}) must be at least min_cell_points ({})", o.model_freeze_points,
                            o.min_cell_points));
      const FeatureWeights m = MatchWeights(o);
      r.Require(m.rg + m.gb + m.intensity + m.lbp + m.lbp_riu2 + m.contrast > 0,
                "at least one feature weight used by this texture must be positive");
      r.Require(o.motor_current_full_a > o.motor_current_threshold_a,
                fmt::format("motor_current_full_a ({}) must exceed motor_current_threshold_a ({})",
                            o.motor_current_full_a, o.motor_current_threshold_a));
    });
    return s;
  }();
  return s;
}

FeatureWeights MatchWeights(const PerceptionOptions& o) {
  FeatureWeights w = o.weights;
  (o.texture == TextureFeature::kLbp ? w.lbp_riu2 : w.lbp) = 0.0;
  return w;
}

void PerceptionOptions::Validate() const { Declaration().Validate(*this); }

PerceptionOptions DecodePerceptionOptions(YamlMap& m) { return PerceptionOptions::Declaration().FromSection(m); }

PerceptionOptions LoadPerceptionOptions(const std::string& vehicle_yaml_path) {
  YamlMap root = VehicleFile().Load(vehicle_yaml_path);
  root.RequireMap("perception");  // a vehicle file for the learner says how it learns
  return PerceptionOptions::Declaration().FromParent(root);
}

}  // namespace lagr::perception
