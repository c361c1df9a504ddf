// The planned strategies in real runs on the Exp 1 table
// (data/scenes/explore-table-random.yaml, 20 s of its budget): each makes
// several touches, they end on the table's top, which the planner was never
// given (only the region around it), the forces stay bounded, next-best-touch
// scores its approaches, and the run repeats byte for byte for its seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class TouchEpisode : public ::testing::TestWithParam<std::string> {};

TEST_P(TouchEpisode, TouchesFindTheTableTopWithBoundedForcesAndRepeatForTheSeed) {
  const std::filesystem::path dir = testing::fresh_dir("touch_episode_" + GetParam());
  const Scene scene = load_scene(std::filesystem::path(PALPATE_DATA_DIR) / "scenes/explore-table-random.yaml");
  ExploreSettings settings;
  settings.strategy = GetParam();
  settings.budget_s = 20.0;
  settings.occupancy = false;
  const ExploreResult first = explore(scene, dir / "first", settings);
  ASSERT_EQ(first.info.status, "completed") << first.info.error;
  EXPECT_EQ(first.info.strategy, GetParam());
  EXPECT_DOUBLE_EQ(first.info.sim_s, 20.0);

  const std::vector<RunApproach>& approaches = read_run_record(first.run_dir / "run.json").approaches;
  const auto count = [&](const std::string& outcome) {
    return std::count_if(approaches.begin(), approaches.end(),
                         [&](const RunApproach& approach) { return approach.outcome == outcome; });
  };
  EXPECT_GE(static_cast<long>(approaches.size()) - count("unreachable"), 2) << "touches made";
  EXPECT_GE(count("touched"), 1);
  EXPECT_LE(count("unfinished"), 1) << "only the touch the budget cut short";
  for (const RunApproach& approach : approaches)
    EXPECT_EQ(approach.score.has_value(), GetParam() == "next-best-touch");

  // table-bump's top (data/objects/table-bump.yaml): z 0.05, its bump 1 cm higher.
  const core::TactileCloud cloud = core::read_cloud(first.run_dir / "tactile.ply");
  ASSERT_GE(cloud.size(), 100u);
  for (const core::TactileSample& sample : cloud.samples) {
    EXPECT_GT(sample.position.z(), 0.045);
    EXPECT_LT(sample.position.z(), 0.065);
  }
  double peak_N = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(first.run_dir / "timeseries.csv"))
    peak_N = std::max(peak_N, row.max_force_N);
  EXPECT_LT(peak_N, 5.0);

  const ExploreResult again = explore(scene, dir / "again", settings);
  EXPECT_EQ(bytes_of(first.run_dir / "tactile.ply"), bytes_of(again.run_dir / "tactile.ply"));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Strategies, TouchEpisode, ::testing::Values("random", "next-best-touch"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param == "random" ? std::string("Random") : std::string("NextBestTouch");
                         });

}  // namespace
}  // namespace palpate::experiment
