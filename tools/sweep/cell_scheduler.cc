#include "tools/sweep/cell_scheduler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/sweep/cell_folder.h"
#include "tools/sweep/cell_process.h"

namespace lagr::tools {
namespace {

using Clock = std::chrono::steady_clock;  // wall time: timeouts and the estimate only

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct RunningCell {
  const SweepCell* cell = nullptr;
  std::string temporary;
  Clock::time_point started;
  std::unique_ptr<CellProcess> process;
  bool timed_out = false;
};

std::string Duration(double s) {
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

CellFailure DescribeFailure(const RunningCell& r, const ProcessExit& e) {
  CellFailure f;
  f.wall_s = SecondsSince(r.started);
  f.exit_status = e.signal == 0 ? e.exit_status : -1;
  f.signal = e.signal;
  f.timed_out = r.timed_out;
  if (r.timed_out) {
    f.reason = fmt::format("timed out after {:.0f} s (--timeout-s)", f.wall_s);
  } else if (e.signal != 0) {
    f.reason = fmt::format("killed by signal {} ({})", e.signal, strsignal(e.signal));
  } else if (e.exit_status != 0) {
    f.reason = fmt::format("exit status {}", e.exit_status);
  } else {
    f.reason = fmt::format("exit status 0 but no {}", CellResultFile(*r.cell));
  }
  f.stderr_tail = TailOfFile(r.temporary + "/course.stderr.txt", 40);
  f.stdout_tail = TailOfFile(r.temporary + "/course.stdout.txt", 20);
  return f;
}

}  // namespace

bool ModelsSourceComplete(const std::string& sweep_dir, const std::string& source_dir) {
  const std::filesystem::path dir = std::filesystem::path(sweep_dir) / source_dir;
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "results.json", ec) &&
         std::filesystem::is_regular_file(dir / kCellMemoryFile, ec);
}

int DefaultSweepJobs() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::max(1, static_cast<int>(cores / 2));
}

void RefuseStaleCells(const std::string& sweep_dir, const std::vector<SweepCell>& cells) {
  for (const SweepCell& c : cells) {
    if (ReadCellState(sweep_dir, c) == CellState::kStale) {
      throw ConfigError(fmt::format("{}/{}: holds results made with other arguments than this experiment's "
                                    "(see its cell.json); use another --out, or remove that folder to rerun it",
                                    sweep_dir, c.dir));
    }
  }
}

CellRunReport RunCells(const std::string& sweep_dir, const std::vector<SweepCell>& cells,
                       const CellRunOptions& options) {
  RefuseStaleCells(sweep_dir, cells);
  CellRunReport report;
  std::deque<const SweepCell*> queue;
  for (const SweepCell& c : cells) {
    if (ReadCellState(sweep_dir, c) == CellState::kComplete) {
      ++report.skipped;
    } else {
      queue.push_back(&c);
    }
  }
  const int total = static_cast<int>(cells.size());
  const Clock::time_point start = Clock::now();
  Clock::time_point last_line = start;
  std::vector<RunningCell> running;
  const auto print_progress = [&]() {
    if (!options.progress) return;
    const int finished_now = report.done + report.failed;
    const int left = total - report.skipped - finished_now;
    std::string eta = "estimating the time left";
    if (finished_now > 0 && left > 0) {
      eta = fmt::format("about {} left", Duration(SecondsSince(start) / finished_now * left));
    } else if (left == 0) {
      eta = fmt::format("{} of wall time", Duration(SecondsSince(start)));
    }
    std::fprintf(stderr, "sweep: %d/%d cells done (%d skipped), %d failed, %d left (%zu running); %s\n",
                 report.skipped + report.done, total, report.skipped, report.failed, left, running.size(),
                 eta.c_str());
    last_line = Clock::now();
  };
  const int jobs = std::max(1, options.jobs);
  bool changed = true;  // print a first line once the first cells started
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < jobs) {
      // The first queued cell whose models source (if any) is complete; a cell
      // whose source is neither complete nor still to run here cannot run.
      const auto pending = [&](const std::string& dir) {
        return std::any_of(queue.begin(), queue.end(), [&](const SweepCell* c) { return c->dir == dir; }) ||
               std::any_of(running.begin(), running.end(), [&](const RunningCell& r) { return r.cell->dir == dir; });
      };
      const SweepCell* next = nullptr;
      for (auto it = queue.begin(); it != queue.end();) {
        const SweepCell& c = **it;
        if (c.models_source_dir.empty() || ModelsSourceComplete(sweep_dir, c.models_source_dir)) {
          next = &c;
          queue.erase(it);
          break;
        }
        if (pending(c.models_source_dir)) {
          ++it;
          continue;
        }
        CellFailure f;
        f.reason = fmt::format("its models' source cell {} is not complete (it needs results.json and {})",
                               c.models_source_dir, kCellMemoryFile);
        RemoveAbandonedTemporaries(sweep_dir, c);
        RecordCellFailure(sweep_dir, c, f, "");
        ++report.failed;
        if (options.progress) std::fprintf(stderr, "sweep: FAILED %s: %s\n", c.dir.c_str(), f.reason.c_str());
        it = queue.erase(it);
        changed = true;
      }
      if (!next) break;  // the rest wait for their sources
      const SweepCell& cell = *next;
      RemoveAbandonedTemporaries(sweep_dir, cell);
      RunningCell r;
      r.cell = &cell;
      r.temporary = MakeTemporaryCellFolder(sweep_dir, cell);
      r.started = Clock::now();
      const std::vector<std::string> args = LaunchArguments(cell, sweep_dir, r.temporary);
      r.process = std::make_unique<CellProcess>(options.lagr_program, args, r.temporary + "/course.stdout.txt",
                                                r.temporary + "/course.stderr.txt");
      running.push_back(std::move(r));
    }
    if (changed || SecondsSince(last_line) >= options.progress_period_s) print_progress();
    changed = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (auto it = running.begin(); it != running.end();) {
      if (!it->timed_out && SecondsSince(it->started) > options.timeout_s) {
        it->timed_out = true;
        it->process->Kill();
      }
      const std::optional<ProcessExit> e = it->process->Poll();
      if (!e) {
        ++it;
        continue;
      }
      const SweepCell& cell = *it->cell;
      if (e->ok() && !it->timed_out &&
          std::filesystem::is_regular_file(it->temporary + "/" + CellResultFile(cell))) {
        PublishCellFolder(sweep_dir, cell, it->temporary);
        ++report.done;
      } else {
        const CellFailure f = DescribeFailure(*it, *e);
        RecordCellFailure(sweep_dir, cell, f, it->temporary);
        ++report.failed;
        if (options.progress) {
          std::fprintf(stderr, "sweep: FAILED %s: %s: %s\n", cell.dir.c_str(), f.reason.c_str(),
                       LastLinesOf(f.stderr_tail, 2).c_str());
        }
      }
      it = running.erase(it);
      changed = true;
    }
  }
  print_progress();  // the last line: all done, and the wall time it took
  return report;
}

}  // namespace lagr::tools
