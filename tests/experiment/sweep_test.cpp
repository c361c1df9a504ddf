// Sweep files: every scene with every controller, strategy and seed, each run
// named after them; bad sweeps are errors naming the file, the line and the key.

#include "palpate/experiment/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/experiment/touch_strategy.hpp"
#include "support/scratch_dir.hpp"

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

TEST(Sweep, TheAutonomousSweepRunsEveryObjectWithEveryStrategy) {
  // It names next-best-touch and the scenes' exploration regions.
  if (!touch_strategy_problem("next-best-touch").empty()) GTEST_SKIP() << touch_strategy_problem("next-best-touch");
  const std::vector<SweepRun> runs = sweep_runs(load_sweep(fs::path(PALPATE_DATA_DIR) / "sweeps" / "autonomous.yaml"));
  EXPECT_EQ(runs.size(), 117u);  // 13 scenes × 3 strategies × 3 seeds
  EXPECT_EQ(runs.front().name, "exp1-table-active-fixed-seed1");
  EXPECT_EQ(runs.back().name, "exp2-cup-120-active-next-best-touch-seed3");
  EXPECT_EQ(runs.back().budget_s, std::optional<double>(120.0));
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

/// A table scene (Exp 1's arm, hand, table and references) whose last lines
/// are `ending`: its duration, or an exploration block.
std::string table_scene(const std::string& ending) {
  const std::string data = PALPATE_DATA_DIR;
  return "robot:\n  arm: " + data + "/robots/lwr.urdf\n  hand: " + data +
         "/robots/allegro.urdf\n  mount_link: lwr_link_7\n  base: {xyz: [-0.5, 0, 0.35]}\n"
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6, index_joint_1: 0.25, index_joint_2: 0.25,\n"
         "  middle_joint_1: 0.25, middle_joint_2: 0.25, ring_joint_1: 0.25, ring_joint_2: 0.25, thumb_joint_0: 0.3}\n"
         "object: {mesh: " + data + "/objects/table-bump.ply}\n"
         "controller: {name: active, parameters: {arm_held: 1, arm_speed_m_s: 0.05}}\n"
         "references:\n  - {xyz: [-0.12, -0.045, 0.20], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.12, -0.045, 0.155], rpy: [3.14159265, 0, 0]}\n" + ending;
}

/// Writes `text` as NAME.yaml into `dir`; returns its path.
fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

class SweepStrategies : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path dir = palpate::testing::fresh_test_dir();
    with_region_ = write_scene(dir, "with-region",
                               table_scene("exploration:\n  strategy: fixed\n  region: {center: [0, 0, 0.05], size: "
                                           "[0.24, 0.24, 0.06]}\n  budget_s: 35\nduration_s: 35\n"));
    without_region_ = write_scene(dir, "without-region", table_scene("duration_s: 35\n"));
  }
  fs::path with_region_, without_region_;
};

TEST_F(SweepStrategies, EveryStrategyRunsEverySeedAndNamesItsRuns) {
  const Sweep sweep = parse_sweep("scenes: [" + with_region_.string() +
                                      "]\ncontrollers: [active]\nstrategies: [fixed, random]\nseeds: [1, 2]\n"
                                      "duration_s: 20\nbudget_s: 30\n",
                                  kSweep);
  ASSERT_EQ(sweep.strategies.size(), 2u);
  EXPECT_EQ(sweep.strategies[1].name, "random");
  EXPECT_EQ(sweep.strategies[1].line, 3);
  const std::vector<SweepRun> runs = sweep_runs(sweep);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].name, "with-region-active-fixed-seed1");
  EXPECT_EQ(runs[1].name, "with-region-active-fixed-seed2");
  EXPECT_EQ(runs[2].name, "with-region-active-random-seed1");
  EXPECT_EQ(runs[3].name, "with-region-active-random-seed2");
  // A fixed run keeps its references for duration_s; a planned one gets the budget.
  EXPECT_EQ(runs[0].strategy, std::optional<std::string>("fixed"));
  EXPECT_EQ(runs[0].duration_s, std::optional<double>(20.0));
  EXPECT_FALSE(runs[0].budget_s);
  EXPECT_EQ(runs[3].strategy, std::optional<std::string>("random"));
  EXPECT_EQ(runs[3].budget_s, std::optional<double>(30.0));
  EXPECT_FALSE(runs[3].duration_s);
  EXPECT_EQ(runs[3].seed, 2u);
}

TEST_F(SweepStrategies, WithoutStrategiesEachSceneRunsItsOwnUnderTheOldNames) {
  const std::vector<SweepRun> runs = sweep_runs(
      parse_sweep("scenes: [" + without_region_.string() + "]\nseeds: [3]\nduration_s: 20\nbudget_s: 30\n", kSweep));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].name, "without-region-active-seed3");
  EXPECT_FALSE(runs[0].strategy);
  EXPECT_EQ(runs[0].duration_s, std::optional<double>(20.0));  // the scene's own strategy is fixed
  EXPECT_FALSE(runs[0].budget_s);
}

TEST_F(SweepStrategies, BadStrategiesAndBudgetsNameTheSweepFileAndLine) {
  const std::string file = kSweep.string();
  const std::string scenes = "scenes: [" + with_region_.string() + ", " + without_region_.string() + "]\n";
  EXPECT_THAT(error_of(scenes + "strategies:\n  - fixed\n  - spiral\n"),
              ::testing::HasSubstr(file + ":4: key 'strategies': unknown strategy 'spiral'"));
  EXPECT_THAT(error_of(scenes + "strategies: []\n"), ::testing::HasSubstr(file + ":2: key 'strategies': expected a non-empty list"));
  EXPECT_THAT(error_of(scenes + "strategies: [fixed]\nbudget_s: 0\n"),
              ::testing::HasSubstr(file + ":3: key 'budget_s': must be in (0, 1800]"));
  EXPECT_THAT(error_of(scenes + "budget_s: -5\n"), ::testing::HasSubstr(file + ":2: key 'budget_s'"));
  // The second scene has no region to plan touches in: named on the strategy's line.
  EXPECT_THAT(error_of(scenes + "strategies:\n  - fixed\n  - random\n"),
              ::testing::HasSubstr(file + ":4: strategy 'random' needs an exploration region, which " +
                                   without_region_.string() + " has not"));
  // fixed needs none.
  EXPECT_EQ(error_of(scenes + "strategies: [fixed]\n"), "");
}

}  // namespace
}  // namespace palpate::experiment
