// The syntax of a lighting schedule on a command line (`--lighting`,
// course_options.lighting): entries split at commas, each a solar time or sun
// angles; anything else a ConfigError naming the entry.
#include "tools/common/lighting_spec.h"

#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/config_error.h"

namespace lagr {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string ErrorOf(const std::string& spec) {
  try {
    ParseLightingSpec(spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LightingSpecTest, SolarTimesAndAnglesInOrder) {
  const std::vector<LightingSpecEntry> e = ParseLightingSpec("09:00,15:30,250/30");
  ASSERT_EQ(e.size(), 3u);
  ASSERT_TRUE(e[0].solar_time_h.has_value());
  EXPECT_DOUBLE_EQ(*e[0].solar_time_h, 9.0);
  EXPECT_DOUBLE_EQ(*e[1].solar_time_h, 15.5);
  EXPECT_EQ(e[1].text, "15:30");
  EXPECT_FALSE(e[2].solar_time_h.has_value());
  EXPECT_NEAR(e[2].sun_azimuth_rad / kDeg, 250.0, 1e-12);
  EXPECT_NEAR(e[2].sun_elevation_rad / kDeg, 30.0, 1e-12);
}
TEST(LightingSpecTest, MidnightAndTheDaysLastMinute) {
  EXPECT_DOUBLE_EQ(*ParseTimeOfDayH("00:00"), 0.0);
  EXPECT_NEAR(*ParseTimeOfDayH("23:59"), 23.0 + 59.0 / 60.0, 1e-12);
}
TEST(LightingSpecTest, NotATimeOfDay) {
  EXPECT_FALSE(ParseTimeOfDayH("24:00"));
  EXPECT_FALSE(ParseTimeOfDayH("12:60"));
  EXPECT_FALSE(ParseTimeOfDayH("12:00x"));
}
TEST(LightingSpecTest, AnEntryThatIsNeither) {
  EXPECT_EQ(ErrorOf("09:00,noon"),
            "'noon': neither HH:MM nor AZIMUTH/ELEVATION (give HH:MM or AZIMUTH/ELEVATION in degrees per run, "
            "separated by commas)");
}
TEST(LightingSpecTest, AnHourPastTheDay) { EXPECT_THAT(ErrorOf("25:00"), HasSubstr("'25:00': not a time of day")); }
TEST(LightingSpecTest, AnglesOutOfRange) {
  EXPECT_THAT(ErrorOf("400/30"), HasSubstr("'400/30': azimuth outside [-360, 360] deg"));
  EXPECT_THAT(ErrorOf("90/0"), HasSubstr("'90/0': elevation outside (0, 90] deg"));
}
TEST(LightingSpecTest, NoEntries) { EXPECT_THAT(ErrorOf(""), HasSubstr("no entries")); }

}  // namespace
}  // namespace lagr
