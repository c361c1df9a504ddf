// Exp 2's protocol found by touch, in a real run on a cup narrower than the
// hand's finger row at rest (data/scenes/exp2-cup-110.yaml): the descent ends
// at the first touch, on the rim; the hand lifts, closes its row, enters and
// opens it against the inside wall, with no strike or jam on the way.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

TEST(CupEntryEpisode, ANarrowCupIsEnteredFromItsRimFoundByTouch) {
  const std::filesystem::path dir = testing::fresh_dir("cup_entry");
  Scene scene = load_scene(std::filesystem::path(PALPATE_DATA_DIR) / "scenes/exp2-cup-110.yaml");
  ExploreSettings settings;
  settings.duration_s = 12.0;  // through the entry and the opening, before the turn
  const ExploreResult result = explore(scene, dir / "run", settings);
  ASSERT_EQ(result.info.status, "completed") << result.info.error;

  // cup-110's rim top (data/objects/cup-110.yaml): the scene does not know it.
  constexpr double kRimTop_m = 0.108;
  const core::TactileCloud cloud = core::read_cloud(result.run_dir / "tactile.ply");
  ASSERT_FALSE(cloud.empty());
  const core::TactileSample& first = cloud.samples.front();
  EXPECT_NEAR(first.position.z(), kRimTop_m, 0.01) << "the first touch is on the rim";

  // Inside: contacts well below the rim, from links of at least two fingers' worth.
  std::set<int> links_inside;
  for (const core::TactileSample& sample : cloud.samples)
    if (sample.position.z() < kRimTop_m - 0.02) links_inside.insert(sample.link);
  EXPECT_GE(links_inside.size(), 2u);

  int highest_reference = -1;
  double peak_N = 0.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv")) {
    highest_reference = std::max(highest_reference, row.reference_index);
    peak_N = std::max(peak_N, row.max_force_N);
  }
  EXPECT_GE(highest_reference, 4) << "the hand reached the opening against the wall";
  EXPECT_LT(peak_N, 3.0);
}

}  // namespace
}  // namespace palpate::experiment
