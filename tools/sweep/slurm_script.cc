#include "tools/sweep/slurm_script.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace lagr::tools {
namespace {

// Single quotes for the shell: 'it'\''s'.
std::string ShellQuote(const std::string& s) {
  std::string out(1, '\'');
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  out += '\'';
  return out;
}

}  // namespace

std::string SlurmArraySpec(const std::vector<int>& cells, int concurrency) {
  if (cells.empty()) throw std::invalid_argument("a job array of no cells");
  std::string spec;
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t j = i;
    while (j + 1 < cells.size() && cells[j + 1] == cells[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += j == i ? std::to_string(cells[i]) : fmt::format("{}-{}", cells[i], cells[j]);
    i = j + 1;
  }
  return fmt::format("{}%{}", spec, std::max(1, concurrency));
}

std::string SlurmArrayScript(const SlurmScriptOptions& o) {
  // The task's limit: the cell's own timeout plus time to start and publish.
  const int minutes = static_cast<int>(std::ceil(o.timeout_s / 60.0)) + 5;
  std::string submit = fmt::format("sbatch {}/{}", o.sweep_dir, o.file_name);
  if (!o.after_file.empty()) {
    submit = fmt::format("sbatch --dependency=afterany:JOBID {}/{}   (JOBID: the job of {}: its cells' models come "
                         "from those cells)",
                         o.sweep_dir, o.file_name, o.after_file);
  } else {
    submit += "   (sbatch options such as --partition go before the file)";
  }
  return fmt::format(R"(#!/bin/bash
# lagr sweep as a Slurm job array: one task a cell of {dir}/cells.tsv.
# Submit:   {submit}
# Collect:  lagr sweep EXPERIMENT.yaml --out {dir} --collect
#SBATCH --job-name={name}
#SBATCH --array={array}
#SBATCH --cpus-per-task={cpus}
#SBATCH --time={minutes}
#SBATCH --output={dir}/slurm/%A_%a.out
set -euo pipefail
exec {lagr} sweep-cell {qdir} "$SLURM_ARRAY_TASK_ID" --timeout-s {timeout}
)",
                     fmt::arg("dir", o.sweep_dir), fmt::arg("submit", submit), fmt::arg("qdir", ShellQuote(o.sweep_dir)),
                     fmt::arg("name", o.job_name), fmt::arg("array", SlurmArraySpec(o.cells, o.concurrency)),
                     fmt::arg("cpus", o.cpus_per_task), fmt::arg("minutes", minutes),
                     fmt::arg("lagr", ShellQuote(o.lagr_program)), fmt::arg("timeout", o.timeout_s));
}

}  // namespace lagr::tools
