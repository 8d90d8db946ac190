// `lagr bench NAME --out FILE.json`: runs a registered benchmark (bench_*.cc)
// and writes its figures, with the machine's facts, as JSON.
#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <sys/utsname.h>

#include "tools/bench/bench_registry.h"
#include "tools/common/exit_status.h"
#include "tools/lagr/command_registry.h"
#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

std::vector<BenchSpec>& Benches() {
  static std::vector<BenchSpec> benches;
  return benches;
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      auto pos = line.find(':');
      if (pos != std::string::npos) return line.substr(pos + 2);
    }
  }
  return "unknown";
}

nlohmann::json MachineFacts() {
  utsname u{};
  uname(&u);
  return {{"cpu", CpuModel()},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"kernel", std::string(u.release)}};
}

CommandRun SetUpBench(CLI::App& app) {
  struct Args {
    std::string name;
    std::string out;
    BenchOptions options;
  };
  auto args = std::make_shared<Args>();
  std::vector<std::string> names;
  for (const auto& b : RegisteredBenches()) names.push_back(b.name);
  app.add_option("name", args->name, "Benchmark to run")->required()->check(CLI::IsMember(names));
  app.add_option("--out", args->out, "Write the figures to this JSON file")->required();
  app.add_option("--repetitions", args->options.repetitions, "Repetitions (0 = the benchmark's default)");
  app.add_flag("--quick", args->options.quick, "A short smoke run");
  app.footer(fmt::format("Benchmarks: {}", fmt::join(names, ", ")));
  return [args]() {
    for (const auto& b : RegisteredBenches()) {
      if (b.name != args->name) continue;
      nlohmann::json result = b.run(args->options);
      result["bench"] = b.name;
      result["machine"] = MachineFacts();
      WriteFileAtomically(args->out, std::string_view(result.dump(2) + "\n"));
      fmt::print("{}\n", result.dump(2));
      return kExitOk;
    }
    return kExitBadInput;
  };
}

const bool kRegistered = RegisterCommand(
    {"bench", "Measure speed: physics, render, learner, planner or world (writes FILE.json)", &SetUpBench});

}  // namespace

bool RegisterBench(BenchSpec spec) {
  Benches().push_back(std::move(spec));
  std::sort(Benches().begin(), Benches().end(),
            [](const BenchSpec& a, const BenchSpec& b) { return a.name < b.name; });
  return true;
}

const std::vector<BenchSpec>& RegisteredBenches() { return Benches(); }

double Median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("Median of an empty sample");
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  double m = *mid;
  if (values.size() % 2 == 0) m = 0.5 * (m + *std::max_element(values.begin(), mid));
  return m;
}

}  // namespace lagr::tools
