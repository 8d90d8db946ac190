// Verifying a generated world's claims (tools/generate/feature_check.h) on
// the true map of the world as the real loader built it: shortest true paths
// for a disc of the start/goal clearance (sim/truth/ground_truth.h), classes
// and materials of cells, samples along straight lines.
#pragma once

#include <string>

#include "sim/truth/ground_truth.h"
#include "sim/world/world.h"
#include "tools/generate/feature_check.h"

namespace lagr::generate {

// What the verifier measured, for messages.
struct ClaimResult {
  bool holds = false;
  std::string detail;  // "easy 61.2 m, slow 142.0 m (ratio 2.32 >= 1.30)"
};

ClaimResult VerifyClaim(const FeatureCheck& check, const sim::World& world, const sim::TrueMap& truth);

sim::Polygon ToSim(const Polygon& polygon);

}  // namespace lagr::generate
