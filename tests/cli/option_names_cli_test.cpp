// Every value a library's validate() rejects reaches the user under the flag
// they wrote: one line "palpate: error: FLAG: must be …", exit code 2, and
// nothing written. A flag missing from a command's option table would be
// reported under the options field's name instead, and fail here.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

struct BadFlag {
  std::string flag;
  std::string value;
};

class OptionNames : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = palpate::testing::fresh_dir("option_names_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `command` with FLAG VALUE for each bad flag; each must be refused under its own name.
  void expect_each_named(const std::string& command, const fs::path& output, const std::vector<BadFlag>& flags) {
    for (const BadFlag& bad : flags) {
      const palpate::testing::CliResult result =
          palpate::testing::run_palpate(command + " " + bad.flag + " " + bad.value, dir_);
      EXPECT_EQ(result.exit_code, 2) << bad.flag << ": " << result.err;
      EXPECT_EQ(result.err.rfind("palpate: error: " + bad.flag + ": ", 0), 0U) << bad.flag << ": " << result.err;
      EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
      EXPECT_FALSE(fs::exists(output)) << bad.flag;
    }
  }

  fs::path dir_;
  const fs::path data_ = PALPATE_DATA_DIR;
  const fs::path cloud_ = data_ / "examples" / "table-bump-scan.pcd";
};

TEST_F(OptionNames, ReconstructNamesEveryMethodsFlag) {
  const fs::path mesh = dir_ / "mesh.ply";
  const std::string base = "reconstruct " + quoted(cloud_) + " --out " + quoted(mesh) + " --method ";
  expect_each_named(base + "poisson", mesh,
                    {{"--voxel", "-1"},
                     {"--outlier-neighbours", "-1"},
                     {"--outlier-std", "0"},
                     {"--mls-radius", "-0.01"},
                     {"--normal-neighbours", "2"},
                     {"--poisson-spacing-neighbours", "0"},
                     {"--poisson-angle", "45"},
                     {"--poisson-radius", "0"},
                     {"--poisson-distance", "-1"},
                     {"--poisson-min-thickness", "2"},
                     {"--poisson-trim", "-1"}});
  expect_each_named(base + "alpha-wrap", mesh,
                    {{"--relative-alpha", "0"}, {"--relative-offset", "-5"}, {"--alpha", "-1"}, {"--offset", "-1"}});
  expect_each_named(base + "afsr", mesh, {{"--afsr-radius-ratio", "0.5"}, {"--afsr-beta", "2"}});
  expect_each_named(base + "gp3", mesh,
                    {{"--gp3-radius", "-1"},
                     {"--gp3-mu", "1"},
                     {"--gp3-neighbours", "2"},
                     {"--gp3-surface-angle", "0"},
                     {"--gp3-min-angle", "1.5"},
                     {"--gp3-max-angle", "0.5"}});
}

TEST_F(OptionNames, EvaluateAndBumpNameTheirFlags) {
  const fs::path truth = data_ / "objects" / "table-bump.yaml";
  const fs::path metrics = dir_ / "metrics.json";
  expect_each_named("evaluate --gt " + quoted(truth) + " --cloud " + quoted(cloud_) + " --out " + quoted(metrics),
                    metrics, {{"--delta", "0"}, {"--tau", "-0.001"}, {"--samples", "0"}, {"--region", "''"}});
  const fs::path bump = dir_ / "bump.json";
  expect_each_named("bump " + quoted(cloud_) + " --out " + quoted(bump), bump,
                    {{"--plane-threshold", "0"},
                     {"--ransac-iterations", "0"},
                     {"--min-rise", "-0.002"},
                     {"--cluster-tolerance", "0"},
                     {"--min-cluster-size", "0"},
                     {"--max-footprint", "0"},
                     {"--fit-margin", "-1"},
                     {"--time-step", "0"},
                     {"--settle-center", "-1"},
                     {"--settle-height", "0"}});
}

TEST_F(OptionNames, ExploreAndSweepNameTheirFlags) {
  const fs::path run = dir_ / "run";
  expect_each_named("explore " + quoted(data_ / "scenes" / "exp2-cup4.yaml") + " --out " + quoted(run), run,
                    {{"--duration", "0"}, {"--duration", "-1"}, {"--occupancy-resolution", "0"},
                     {"--controller", "gentle"}});
  const fs::path out = dir_ / "sweep";
  expect_each_named("sweep " + quoted(data_ / "sweeps" / "exp2.yaml") + " --out " + quoted(out), out,
                    {{"--jobs", "0"}, {"--jobs", "-3"}});
}

}  // namespace
