// `--light-variants` (tools/course/light_variant.h): entries and their terms,
// what each changes in a run's lighting, and bad entries: a ConfigError
// naming the entry, and exit status 2 from `lagr eval` before any driving.
#include "tools/course/light_variant.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/program_run.h"
#include "tests/tools/config_error_helpers.h"
#include "tools/common/config_error.h"
#include "tools/common/exit_status.h"

namespace lagr::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(LightVariantTest, EntriesAreNamedAndChangeOnlyTheirTerms) {
  const std::vector<LightVariant> v =
      ParseLightVariants("world,shadows,overcast,overcast=0.5+no-shadows,200/25+shadows");
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].name, "world");
  EXPECT_EQ(v[4].name, "200/25+shadows");
  sim::Lighting base;
  base.sun_azimuth_rad = 1.0;
  base.sun_elevation_rad = 0.7;
  base.overcast = 0.2;
  base.shadows = true;
  base.sky_brightness = 0.8;
  EXPECT_EQ(v[0].Apply(base), base) << "world: the run's own lighting";
  sim::Lighting shadows = base;
  shadows.shadows = true;
  EXPECT_EQ(v[1].Apply(base), shadows);
  sim::Lighting off = base;
  off.shadows = false;
  EXPECT_TRUE(v[1].Apply(off).shadows);
  const sim::Lighting overcast = v[2].Apply(base);
  EXPECT_EQ(overcast.overcast, 1.0);
  EXPECT_EQ(overcast.shadows, base.shadows) << "overcast keeps the run's shadows setting";
  EXPECT_EQ(overcast.sun_azimuth_rad, base.sun_azimuth_rad);
  const sim::Lighting half = v[3].Apply(base);
  EXPECT_EQ(half.overcast, 0.5);
  EXPECT_FALSE(half.shadows);
  const sim::Lighting sun = v[4].Apply(off);
  EXPECT_NEAR(sun.sun_azimuth_rad, 200 * kDeg, 1e-12);
  EXPECT_NEAR(sun.sun_elevation_rad, 25 * kDeg, 1e-12);
  EXPECT_TRUE(sun.shadows);
  EXPECT_EQ(sun.overcast, off.overcast);
  EXPECT_EQ(sun.sky_brightness, off.sky_brightness);
}

TEST(LightVariantTest, BadEntriesAreConfigErrorsNamingThem) {
  struct Case {
    std::string list, entry;
  };
  const std::vector<Case> cases = {
      {"world,sunny", "'sunny'"},
      {"shadows+shadows", "'shadows+shadows'"},
      {"shadows+no-shadows", "'shadows+no-shadows'"},
      {"overcast=2", "'overcast=2'"},
      {"overcast=x", "'overcast=x'"},
      {"overcast=0.5x", "'overcast=0.5x'"},
      {"overcast+overcast=0.3", "'overcast+overcast=0.3'"},
      {"shadows,shadows", "'shadows'"},
      {"world+shadows", "'world+shadows'"},
      {"10/95", "'10/95'"},
      {"400/30", "'400/30'"},
      {"10/20+30/40", "'10/20+30/40'"},
      {"shadows+", "'shadows+'"},
      {"world,,shadows", "''"},
      {"", "''"},
      {"world,", "'world,'"},
  };
  for (const Case& c : cases) {
    const std::string message = ConfigErrorOf([&] { ParseLightVariants(c.list); });
    EXPECT_NE(message.find("--light-variants"), std::string::npos) << c.list << ": " << message;
    EXPECT_NE(message.find(c.entry), std::string::npos) << c.list << ": " << message;
  }
}

TEST(LightVariantTest, LagrEvalRefusesABadEntryWithExitStatusTwo) {
  const std::string dir = test_support::FreshDir("light_variants_bad");
  const test_support::ProgramRun r = test_support::RunLagr(
      "eval quick --out " + dir + "/out --fixed-drive --features ablation --light-variants world,dusk --quiet", dir);
  EXPECT_EQ(r.exit_status, kExitBadInput) << r.out << r.err;
  EXPECT_NE(r.err.find("--light-variants: 'dusk'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("drive"), std::string::npos) << "refused before driving: " << r.out;
}

}  // namespace
}  // namespace lagr::tools
