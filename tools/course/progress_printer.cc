#include "tools/course/progress_printer.h"

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>

#include "tools/course/course_simulation.h"

namespace lagr::tools {

ProgressPrinter::ProgressPrinter(int runs, double period_s, double step_s)
    : runs_(runs),
      every_steps_(StepsPer(period_s, step_s)),
      tty_(isatty(fileno(stderr)) != 0),
      run_wall_start_(std::chrono::steady_clock::now()) {}

void ProgressPrinter::OnStep(const StepView& v) {
  if (step_ == 0) run_wall_start_ = std::chrono::steady_clock::now();
  if (++step_ % every_steps_ != 0) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_wall_start_).count();
  fmt::print(stderr, "{}run {}/{}  t = {:6.1f} s  to goal {:5.1f} m  bumper hits {}  {:5.1f}x real time{}",
             tty_ ? "\r" : "", v.run, runs_, v.t_run_s, v.to_goal_m, v.so_far->bumper_hits,
             v.t_run_s / std::max(wall, 1e-9), tty_ ? "   " : "\n");
  std::fflush(stderr);
}

void ProgressPrinter::OnRunEnd(const RunResult& rr, const onboard::OnboardStack& /*stack*/) {
  fmt::print(stderr, "{}run {}/{}: {} in {:.1f} s, path {:.1f} m, bumper hits {}, {:.1f}x real time\n", tty_ ? "\r" : "",
             rr.run, runs_, rr.reached_goal ? "reached the goal" : "did NOT reach the goal", rr.time_s,
             rr.path_length_m, rr.bumper_hits, rr.realtime_factor);
  if (!rr.failure.empty()) fmt::print(stderr, "run {}/{} ended early: {}\n", rr.run, runs_, rr.failure);
  step_ = 0;
}

}  // namespace lagr::tools
