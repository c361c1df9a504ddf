// `palpate demo` run as a user would: the built-in default scene explored by
// the active controller and scored, its headline taken from the run's own
// records; on bad input one error line, exit code 2, and no run directory.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

TEST(DemoCli, ExploresCup4AndPrintsTheHeadlineOfItsRecords) {
  const fs::path dir = palpate::testing::fresh_dir("demo_cli_run");
  const fs::path run = dir / "run";
  const auto result = palpate::testing::run_palpate("demo --out " + quoted(run), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"tactile.pcd", "tactile.ply", "timeseries.csv", "occupancy.bt", "run.json", "metrics.json"})
    EXPECT_TRUE(fs::exists(run / file)) << file;

  const nlohmann::json record = nlohmann::json::parse(palpate::testing::read_text(run / "run.json"));
  const nlohmann::json metrics = nlohmann::json::parse(palpate::testing::read_text(run / "metrics.json"));
  EXPECT_EQ(record["controller"], "active");
  EXPECT_NE(record["scene"].get<std::string>().find("exp2-cup4.yaml"), std::string::npos);
  EXPECT_EQ(metrics["region"]["name"], "inside") << metrics["region"];
  const double contacts = record["summary"]["contacts"]["mean"];
  const double max_force = record["summary"]["max_force"]["mean"];
  const double coverage = metrics["coverage"]["0.005"];
  const std::string headline = "mean contacts " + formatted("%.2f", contacts) + ", mean max force " +
                               formatted("%.2f", max_force) + " N";
  EXPECT_NE(result.out.find(headline), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("coverage@5mm " + formatted("%.1f", 100.0 * coverage) + " % of cup4's inside"),
            std::string::npos)
      << result.out;

  // What the demo shows: several links held on the cup's wall at low force,
  // and part of its inside touched.
  EXPECT_GT(contacts, 3.0);
  EXPECT_LT(max_force, 0.8);
  EXPECT_GT(coverage, 0.02);
}

TEST(DemoCli, RejectsADataDirectoryWithoutTheSceneAndWritesNothing) {
  const fs::path dir = palpate::testing::fresh_dir("demo_cli_no_data");
  fs::create_directories(dir / "empty");
  const fs::path run = dir / "run";
  const auto result = palpate::testing::run_palpate("demo --data " + quoted(dir / "empty") + " --out " + quoted(run), dir);
  palpate::testing::expect_rejected(result, "scenes/exp2-cup4.yaml", run);
}

TEST(DemoCli, RejectsAnExistingRunDirectoryAndLeavesItAlone) {
  const fs::path dir = palpate::testing::fresh_dir("demo_cli_exists");
  const fs::path run = dir / "run";
  fs::create_directories(run);
  const auto result = palpate::testing::run_palpate("demo --out " + quoted(run), dir);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find(run.string()), std::string::npos) << result.err;
  EXPECT_TRUE(fs::is_empty(run));
}

}  // namespace
