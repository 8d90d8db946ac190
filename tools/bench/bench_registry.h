// BenchRegistry: `lagr bench NAME --out FILE.json` runs one registered
// benchmark. Each lives in its own bench_*.cc file and registers itself:
//
//   static const bool kRegistered = lagr::tools::RegisterBench(
//       {"physics", "Physics plus non-camera sensors on worlds/field.yaml", &RunPhysicsBench});
//
// A bench returns its figures as JSON (medians, ratios, and the machine facts
// are added by the caller); timing uses the wall clock, which is the one place
// lagr may read it. Results are written whole (temp file, then rename).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lagr::tools {

struct BenchOptions {
  int repetitions = 0;  // 0 = the bench's own default
  bool quick = false;   // a short smoke run (used by the test suite)
};

struct BenchSpec {
  std::string name;
  std::string help;
  std::function<nlohmann::json(const BenchOptions&)> run;
};

bool RegisterBench(BenchSpec spec);
const std::vector<BenchSpec>& RegisteredBenches();

// Median of a sample (copies and partially sorts). Throws on an empty sample.
double Median(std::vector<double> values);

}  // namespace lagr::tools
