// Sweep files: every scene with every controller and seed, each run named
// after them; bad sweeps are errors naming the file, the line and the key.

#include "palpate/experiment/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

const fs::path kSweep = fs::path(PALPATE_DATA_DIR) / "sweeps" / "test.yaml";

std::string error_of(const std::string& yaml) {
  try {
    static_cast<void>(sweep_runs(parse_sweep(yaml, kSweep)));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, RunsEveryControllerAndSeedOfEveryScene) {
  const Sweep sweep = parse_sweep(
      "scenes: [../scenes/exp2-cup1.yaml, ../scenes/exp2-cup4.yaml]\n"
      "controllers: [active, high-compliance]\nseeds: [1, 7]\nduration_s: 2.5\n",
      kSweep);
  const std::vector<SweepRun> runs = sweep_runs(sweep);
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].name, "exp2-cup1-active-seed1");
  EXPECT_EQ(runs[1].name, "exp2-cup1-active-seed7");
  EXPECT_EQ(runs[2].name, "exp2-cup1-high-compliance-seed1");
  EXPECT_EQ(runs[7].name, "exp2-cup4-high-compliance-seed7");
  EXPECT_EQ(runs[7].scene, fs::path(PALPATE_DATA_DIR) / "sweeps" / "../scenes/exp2-cup4.yaml");
  EXPECT_EQ(runs[7].seed, 7u);
  ASSERT_TRUE(runs[7].duration_s);
  EXPECT_EQ(*runs[7].duration_s, 2.5);
}

TEST(Sweep, WithoutControllersOrSeedsEachSceneUsesItsOwn) {
  const std::vector<SweepRun> runs =
      sweep_runs(parse_sweep("scenes: [../scenes/exp1-table.yaml, ../scenes/exp3-mailbox-hand2.yaml]\n", kSweep));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "exp1-table-active-seed1");
  EXPECT_EQ(runs[0].controller, "active");
  EXPECT_FALSE(runs[0].duration_s);
}

TEST(Sweep, ShippedSweepsListTheirScenes) {
  const std::vector<SweepRun> runs = sweep_runs(load_sweep(fs::path(PALPATE_DATA_DIR) / "sweeps" / "exp2.yaml"));
  EXPECT_EQ(runs.size(), 12u);  // 4 cups × 3 controllers
}

TEST(Sweep, BadSweepsNameTheFileLineAndKey) {
  const std::string file = kSweep.string();
  EXPECT_THAT(error_of("scenes: [../scenes/exp2-cup1.yaml]\ncontroler: [active]\n"),
              ::testing::HasSubstr(file + ":2: unknown key 'controler'"));
  EXPECT_THAT(error_of("controllers: [active]\n"), ::testing::HasSubstr("missing key 'scenes'"));
  EXPECT_THAT(error_of("scenes: []\n"), ::testing::HasSubstr("expected a non-empty list of scene files"));
  EXPECT_THAT(error_of("scenes: [../scenes/exp2-cup1.yaml]\ncontrollers: [active, gentle]\n"),
              ::testing::HasSubstr(file + ":2: unknown controller 'gentle'"));
  EXPECT_THAT(error_of("scenes: [../scenes/exp2-cup1.yaml]\nseeds: [1, -2]\n"),
              ::testing::HasSubstr("expected a non-negative integer, got '-2'"));
  EXPECT_THAT(error_of("scenes: [../scenes/exp2-cup1.yaml]\nduration_s: 0\n"), ::testing::HasSubstr("must be in (0, 1800], got 0"));
  EXPECT_THAT(error_of("scenes: [../scenes/exp2-cup1.yaml, ../scenes/exp2-cup1.yaml]\n"),
              ::testing::HasSubstr("two runs would be called 'exp2-cup1-active-seed1'"));
  EXPECT_THAT(error_of("scenes: [../scenes/no-such-scene.yaml]\n"), ::testing::HasSubstr("no-such-scene.yaml"));
  EXPECT_THAT(error_of("scenes: [unclosed\n"), ::testing::HasSubstr(file + ":"));
  EXPECT_THAT(error_of(""), ::testing::HasSubstr("empty sweep"));
}

}  // namespace
}  // namespace palpate::experiment
