// The force guard in a real run: the held arm drives the palm down through
// a table. Without the guard the fingers are crushed between palm and table;
// with it the hand retreats once the jam is held (and resumes, or abandons
// the reference when told to), and the run records the event. (The touch's own strike, before any guard
// can act, is not the guard's to bound.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "palpate/control/force_guard.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/arm_hand_scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

/// Palm down over the table's top, fingers slightly bent, 2 cm above where
/// the fingertips meet it; the second reference is 7 cm lower.
std::string driven_into_table(const std::string& guard_parameters) {
  const std::string data = PALPATE_DATA_DIR;
  return testing::arm_hand_robot_yaml("[-0.5, 0, 0.35]") +
         "initial_posture: {lwr_a2: -0.6, lwr_a4: 1.4, lwr_a6: 0.6, index_joint_1: 0.25, middle_joint_1: 0.25,\n"
         "  ring_joint_1: 0.25, thumb_joint_0: 0.3}\n"
         "object: {mesh: " + data + "/objects/table-bump.ply, pose: {xyz: [0, 0.05, 0]}}\n"
         "controller: {name: active, parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300,\n"
         "  arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15, arm_speed_m_s: 0.05" +
         guard_parameters + "}}\n"
         "references:\n"
         "  - {xyz: [-0.12, 0, 0.21], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.12, 0, 0.10], rpy: [3.14159265, 0, 0]}\n"
         "  - {xyz: [-0.12, 0, 0.21], rpy: [3.14159265, 0, 0]}\n"
         "duration_s: 3\n"
         "friction: 0.4\n";
}

struct Outcome {
  RunRecord record;
  /// The largest force once the first touch's strike is over (10 ms after
  /// it): what the arm's pressing causes, not the impact of the touch.
  double pressing_peak_N = 0.0;
  int last_reference = -1;
};

Outcome run(const std::string& guard_parameters, const std::string& name) {
  const std::filesystem::path dir = testing::fresh_dir("force_guard_" + name);
  const Scene scene = parse_scene(driven_into_table(guard_parameters), dir / "scene.yaml");
  const ExploreResult result = explore(scene, dir / "run", {});
  Outcome outcome{read_run_record(result.run_dir / "run.json")};
  double first_touch_s = -1.0;
  for (const core::TimeSeriesRow& row : core::read_time_series_csv(result.run_dir / "timeseries.csv")) {
    if (first_touch_s < 0.0 && row.n_contacts > 0) first_touch_s = row.t_s;
    if (first_touch_s >= 0.0 && row.t_s > first_touch_s + 0.01)
      outcome.pressing_peak_N = std::max(outcome.pressing_peak_N, row.max_force_N);
    outcome.last_reference = std::max(outcome.last_reference, row.reference_index);
  }
  std::filesystem::remove_all(dir);
  return outcome;
}

TEST(ForceGuardEpisode, APalmDrivenIntoTheTableRetreatsInsteadOfCrushingTheFingers) {
  const Outcome unguarded = run(", arm_force_limit_N: 0, arm_force_hard_limit_N: 0", "off");
  ASSERT_EQ(unguarded.record.status, "completed") << unguarded.record.error;
  EXPECT_TRUE(unguarded.record.events.empty());
  const double hard_limit_N = control::ForceGuardOptions{}.hard_limit_N;
  EXPECT_GT(unguarded.pressing_peak_N, 2.5 * hard_limit_N);

  // By default each retreat resumes the descent, which the table stops
  // again: the jam recurs, each time bounded.
  const Outcome resuming = run("", "on");
  ASSERT_EQ(resuming.record.status, "completed") << resuming.record.error;
  const auto retreats = std::count_if(resuming.record.events.begin(), resuming.record.events.end(),
                                      [](const RunEvent& event) { return event.kind == "retreat"; });
  EXPECT_GE(retreats, 2);
  const auto first = std::find_if(resuming.record.events.begin(), resuming.record.events.end(),
                                  [](const RunEvent& event) { return event.kind == "retreat"; });
  ASSERT_NE(first, resuming.record.events.end());
  EXPECT_GT(first->force_N, hard_limit_N);
  EXPECT_FALSE(first->link.empty());
  EXPECT_LT(resuming.pressing_peak_N, 0.5 * unguarded.pressing_peak_N);
  EXPECT_EQ(resuming.last_reference, 1);

  // Told to abandon a reference at its first retreat, the hand goes on to the
  // next one, and nothing presses harder than 3 N after the first touch.
  const Outcome abandoning = run(", arm_retreats_to_abandon: 1", "abandon");
  std::printf("pressing peak: unguarded %.2f N, resuming %.2f N, abandoning %.2f N\n", unguarded.pressing_peak_N,
              resuming.pressing_peak_N, abandoning.pressing_peak_N);
  EXPECT_LE(abandoning.pressing_peak_N, 3.0);
  EXPECT_EQ(abandoning.last_reference, 2);
}

}  // namespace
}  // namespace palpate::experiment
