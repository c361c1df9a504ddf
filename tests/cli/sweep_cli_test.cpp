// `palpate sweep` run as a user would: two short scenes, two controllers, two
// processes at once; a second call keeps what is there; a bad sweep file is
// one error line, exit code 2, and no output directory; each strategy of a
// sweep runs as it should.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/arm_hand_scene.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

/// A 0.2 s scene above cup1, the hand still in the air.
std::string short_scene(double x) {
  const std::string data = PALPATE_DATA_DIR;
  return palpate::testing::arm_hand_robot_yaml("[-0.6, 0, 0.5]") +
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6}\n"
         "object: {mesh: " + data + "/objects/cup1.ply}\n"
         "controller: {name: active, parameters: {arm_held: 1}}\n"
         "references:\n"
         "  - {xyz: [" + std::to_string(x) + ", 0, 0.30], rpy: [3.14159265, 0, 0]}\n"
         "duration_s: 0.2\n";
}

TEST(SweepCli, RunsEveryCombinationThenKeepsThem) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_cli_runs");
  std::ofstream(dir / "near.yaml") << short_scene(-0.012);
  std::ofstream(dir / "far.yaml") << short_scene(-0.05);
  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml, far.yaml]\ncontrollers: [active, low-compliance]\n"
                                       "duration_s: 0.1\n";
  const fs::path out = dir / "runs";
  const std::string command = "sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out) + " --jobs 2";
  auto result = palpate::testing::run_palpate(command, dir);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  for (const char* name : {"near-active-seed0", "near-low-compliance-seed0", "far-active-seed0",
                           "far-low-compliance-seed0"}) {
    EXPECT_TRUE(fs::exists(out / name / "run.json")) << name;
    EXPECT_NE(result.out.find(std::string("] ") + name + ": "), std::string::npos) << result.out;
    EXPECT_NE(palpate::testing::read_text(out / name / "run.json").find("\"sim_s\": 0.1"), std::string::npos);
  }
  EXPECT_NE(palpate::testing::read_text(out / "report.md").find("| | active | low-compliance |"), std::string::npos);
  EXPECT_NE(palpate::testing::read_text(out / "runs.csv").find(",far,low-compliance,0,completed,"),
            std::string::npos);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 8);  // four runs, the two tables, the HTML page and the plots: no logs or temporaries left
  EXPECT_TRUE(fs::exists(out / "plots" / "max_force.svg"));

  result = palpate::testing::run_palpate(command + " --score", dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("far-active-seed0: kept (already run)"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("[1/"), std::string::npos) << result.out;
  // The hand stayed in the air: nothing to score, and nothing written for it.
  EXPECT_NE(result.out.find("far-active-seed0: not scored (no contact was sensed)"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(out / "far-active-seed0" / "metrics.json"));
}

TEST(SweepCli, RejectsABadSweepAndMakesNoOutput) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_cli_bad");
  std::ofstream(dir / "near.yaml") << short_scene(-0.012);
  const fs::path out = dir / "runs";
  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml]\ncontrollers: [active, gentle]\n";
  auto result = palpate::testing::run_palpate("sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, (dir / "sweep.yaml").string() + ":2: unknown controller 'gentle'", out);

  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml, missing.yaml]\n";
  result = palpate::testing::run_palpate("sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, "missing.yaml", out);

  // Found only by building the run: the arm cannot reach the first reference.
  std::string far = short_scene(-0.012);
  far.replace(far.find("[-0.012000, 0, 0.30]"), 20, "[-0.012000, 0, 1.50]");
  std::ofstream(dir / "far.yaml") << far;
  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml, far.yaml]\n";
  result = palpate::testing::run_palpate("sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, "cannot reach the first reference", out);

  result = palpate::testing::run_palpate(
      "sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out) + " --jobs 0", dir);
  palpate::testing::expect_rejected(result, "--jobs", out);

  // A planned strategy needs the scene's exploration region.
  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml]\nstrategies:\n  - fixed\n  - random\n";
  result = palpate::testing::run_palpate("sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, (dir / "sweep.yaml").string() + ":4: strategy 'random' needs an exploration region", out);
}

TEST(SweepCli, RunsEachStrategyForItsDurationOrBudget) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_cli_strategies");
  std::string scene = short_scene(-0.012);
  scene.replace(scene.find("duration_s: 0.2\n"), 16,
                "exploration:\n  strategy: fixed\n  region: {center: [0, 0, 0.06], size: [0.2, 0.2, 0.12]}\n"
                "  budget_s: 0.2\nduration_s: 0.2\n");
  std::ofstream(dir / "near.yaml") << scene;
  std::ofstream(dir / "sweep.yaml") << "scenes: [near.yaml]\nstrategies: [fixed, random]\nduration_s: 0.1\nbudget_s: 0.3\n";
  const fs::path out = dir / "runs";
  auto result = palpate::testing::run_palpate(
      "sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out) + " --jobs 2", dir);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const std::string fixed = palpate::testing::read_text(out / "near-active-fixed-seed0" / "run.json");
  EXPECT_NE(fixed.find("\"strategy\": \"fixed\""), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("\"sim_s\": 0.1"), std::string::npos) << fixed;
  const std::string random = palpate::testing::read_text(out / "near-active-random-seed0" / "run.json");
  EXPECT_NE(random.find("\"strategy\": \"random\""), std::string::npos) << random;
  EXPECT_NE(random.find("\"sim_s\": 0.3"), std::string::npos) << random;
  // The report's tables tell the strategies apart.
  EXPECT_NE(palpate::testing::read_text(out / "report.md").find("| near | active | random | 0 |"), std::string::npos);
}

}  // namespace
