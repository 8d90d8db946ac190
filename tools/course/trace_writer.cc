#include "tools/course/trace_writer.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"
#include "tools/common/euler_angles.h"

namespace lagr::tools {
namespace {

// A plan's cost to two decimals, or empty when there is none.
std::string CostField(double cost) { return std::isfinite(cost) ? fmt::format("{:.2f}", cost) : std::string(); }

}  // namespace

TraceWriter::TraceWriter(std::string path)
    : path_(std::move(path)),
      csv_("run,t_s,x_m,y_m,yaw_deg,est_x_m,est_y_m,est_yaw_deg,roll_deg,pitch_deg,est_roll_deg,est_pitch_deg,left_mps,right_mps,status,reflex,replanned,reason,sensed_passable_p,remainder_cost,plan_cost,ir_m,speed_limit_mps\n") {}

void TraceWriter::OnControlTick(const ControlTickView& v) {
  static constexpr const char* kReflex[] = {"", "bumper", "stall", "stuck"};
  const planner::NavigatorOutput& out = *v.output;
  const PoseEstimate estimate = v.stack->pose_estimate();
  const Eigen::Vector3d p = v.X_WV_true.translation();
  const Eigen::Vector3d e = estimate.X_WV.translation();
  constexpr double kDeg = 180.0 / M_PI;
  const EulerAnglesZyx attitude = EulerAnglesZyxOf(v.X_WV_true.linear());
  const double yaw_deg = attitude.yaw_rad * 180.0 / M_PI;
  const EulerAnglesZyx est_attitude = EulerAnglesZyxOf(estimate.X_WV.linear());
  std::string reason = out.replan.planned ? out.replan.reason : "";
  std::replace(reason.begin(), reason.end(), ',', ';');
  csv_ += fmt::format("{},{:.3f},{:.3f},{:.3f},{:.1f},{:.3f},{:.3f},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{:.3f},{:.3f},{},{},{},{},{:.4f},{},{},{},{:.3f}\n", v.run, v.t_run_s,
                      p.x(), p.y(), yaw_deg, e.x(), e.y(), estimate.yaw_rad * 180.0 / M_PI, attitude.roll_rad * kDeg,
                      attitude.pitch_rad * kDeg, est_attitude.roll_rad * kDeg, est_attitude.pitch_rad * kDeg,
                      out.command.left_mps,
                      out.command.right_mps, planner::ToString(out.status),
                      kReflex[static_cast<int>(out.reflex_event)], out.replan.path_changed ? 1 : 0, reason,
                      v.stack->navigator() ? v.stack->navigator()->sensed_passable_p() : 0.5,
                      CostField(out.replan.remainder_cost), CostField(out.replan.plan_cost),
                      out.ir_range_m ? fmt::format("{:.3f}", *out.ir_range_m) : std::string(), out.speed_limit_mps);
}

void TraceWriter::OnRunEnd(const RunResult& /*result*/, const onboard::OnboardStack& /*stack*/) {
  WriteFileAtomically(path_, std::string_view(csv_));
}

}  // namespace lagr::tools
