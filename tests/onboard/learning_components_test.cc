// The preset table of vehicle/onboard/learning_components.h: every documented
// mode name has exactly the components docs/course.md gives it, and lists of
// components read back and are checked.
#include "vehicle/onboard/learning_components.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/onboard/onboard_test_helpers.h"

namespace lagr::onboard {
namespace {

using ::testing::HasSubstr;

struct Documented {
  const char* name;
  const char* components;  // as docs/course.md's table shows them
  bool oracle;
};

// docs/course.md, "Modes": one row a preset.
const Documented kDocumented[] = {
    {"geometry", "none", false},
    {"memory", "memory", false},
    {"learn", "memory,appearance,far,probing,experience", false},
    {"learn-no-memory", "appearance,far,probing,experience", false},
    {"learn-no-appearance", "memory,far,probing,experience", false},
    {"learn-no-far", "memory,appearance,probing,experience", false},
    {"learn-no-probing", "memory,appearance,far,experience", false},
    {"learn-no-experience", "memory,appearance,far,probing", false},
    {"oracle", "memory", true},
};

TEST(LearningComponentsTest, EveryPresetHasTheDocumentedComponents) {
  ASSERT_EQ(OnboardPresets().size(), std::size(kDocumented));
  for (std::size_t k = 0; k < std::size(kDocumented); ++k) {
    const Documented& d = kDocumented[k];
    const OnboardMode mode = ParseOnboardMode(d.name);
    EXPECT_EQ(OnboardPresets()[k].name, std::string(d.name)) << "table order";
    EXPECT_EQ(mode.name, d.name);
    EXPECT_EQ(mode.components.ToString(), d.components) << d.name;
    EXPECT_EQ(mode.oracle, d.oracle) << d.name;
  }
}

TEST(LearningComponentsTest, TheLearnerRunsExactlyWithAppearanceOrFar) {
  for (const OnboardPreset& p : OnboardPresets()) {
    const LearningComponents& c = p.components;
    EXPECT_EQ(c.learner_runs(), c.appearance || c.far) << p.name;
  }
  EXPECT_FALSE(ParseOnboardMode("geometry").components.learner_runs());
  EXPECT_FALSE(ParseOnboardMode("memory").components.learner_runs()) << "memory is geometry's perception";
  EXPECT_TRUE(ParseOnboardMode("learn-no-appearance").components.learner_runs()) << "far needs the models";
}

TEST(LearningComponentsTest, EachAblationDiffersFromLearnInItsOneComponent) {
  const LearningComponents learn = LearnMode().components;
  for (const std::string& name : ComponentNames()) {
    const LearningComponents ablated = ParseOnboardMode("learn-no-" + name).components;
    int differ = 0;
    for (std::size_t k = 0; k < ComponentNames().size(); ++k) {
      const bool is_it = ComponentNames()[k] == name;
      EXPECT_EQ(ablated.Switches()[k], !is_it) << "learn-no-" << name << ": " << ComponentNames()[k];
      differ += ablated.Switches()[k] != learn.Switches()[k];
    }
    EXPECT_EQ(differ, 1) << name;
  }
}

TEST(LearningComponentsTest, ListsRoundTripInAnyOrderAndNameTheirPreset) {
  EXPECT_EQ(LearningComponents::Parse("far,memory").ToString(), "memory,far");
  EXPECT_EQ(LearningComponents::Parse("none"), LearningComponents::None());
  EXPECT_EQ(LearningComponents::Parse("experience,probing,far,appearance,memory"), LearningComponents::All());
  std::set<std::string> names;
  for (const OnboardPreset& p : OnboardPresets()) {
    EXPECT_EQ(LearningComponents::Parse(p.components.ToString()), p.components) << p.name;
    if (!p.oracle) {
      EXPECT_EQ(OnboardMode::WithComponents(p.components).name, p.name);
    }
    names.insert(p.name);
  }
  EXPECT_EQ(names.size(), OnboardPresets().size()) << "names are unique";
  const OnboardMode custom = OnboardMode::WithComponents(LearningComponents::Parse("memory,far"));
  EXPECT_EQ(custom.name, "custom");
  EXPECT_FALSE(custom.oracle);
}

TEST(LearningComponentsTest, BadNamesAreConfigErrorsNamingThem) {
  const auto error = [](auto f) { return testing::ConfigErrorOf(f); };
  EXPECT_THAT(error([] { LearningComponents::Parse("memory,fast"); }), HasSubstr("'fast' is not one of memory"));
  EXPECT_THAT(error([] { LearningComponents::Parse("far,far"); }), HasSubstr("'far' is named twice"));
  EXPECT_THAT(error([] { LearningComponents::Parse(""); }), HasSubstr("'' is not one of"));
  EXPECT_THAT(error([] { LearningComponents::Parse("none,far"); }), HasSubstr("'none' is not one of"));
  EXPECT_THAT(error([] { ParseOnboardMode("learner"); }),
              HasSubstr("mode 'learner' is not one of geometry, memory, learn, learn-no-memory"));
}

}  // namespace
}  // namespace lagr::onboard
