// The run tables of palpate report: a controller's runs are pooled over the
// union of their steps in contact (as the thesis pools its cups), not averaged
// run by run; a run directory is read from its run.json and timeseries.csv.

#include "palpate/experiment/box_plots.hpp"
#include "palpate/experiment/experiment_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

std::vector<core::TimeSeriesRow> random_rows(std::mt19937& rng, int steps, int max_contacts, double force_scale) {
  std::uniform_int_distribution<int> contacts(0, max_contacts);
  std::uniform_real_distribution<double> force(0.0, force_scale);
  std::vector<core::TimeSeriesRow> rows;
  for (int i = 0; i < steps; ++i) {
    const int n = contacts(rng);
    const double a = n > 0 ? force(rng) : 0.0, b = n > 0 ? force(rng) : 0.0;
    rows.push_back({1e-3 * i, n, std::max(a, b), std::min(a, b), 0});
  }
  return rows;
}

void write_run(const fs::path& dir, const std::string& controller, const std::vector<core::TimeSeriesRow>& rows) {
  fs::create_directories(dir);
  core::write_time_series_csv(rows, dir / "timeseries.csv");
  RunRecord record;
  record.scene = std::string("data/scenes/exp2-cup") + dir.filename().string().back() + ".yaml";
  record.controller = controller;
  record.seed = 3;
  record.sim_s = 2.5;
  record.wall_s = 2.5 / 7.25;
  write_run_record(dir / "run.json", record);
}

std::vector<ReportedRun> read_runs(const fs::path& dir, std::initializer_list<const char*> names) {
  std::vector<ReportedRun> runs;
  for (const char* name : names) runs.push_back(read_reported_run(dir / name));
  return runs;
}

TEST(ExperimentTable, PoolsAControllersRunsOverTheUnionOfTheirSteps) {
  const fs::path dir = palpate::testing::fresh_dir("experiment_table_pool");
  std::mt19937 rng(5);
  const auto a1 = random_rows(rng, 700, 6, 0.8), a2 = random_rows(rng, 300, 3, 0.6), b1 = random_rows(rng, 500, 2, 1.5);
  write_run(dir / "active-1", "active", a1);
  write_run(dir / "low-1", "low-compliance", b1);
  write_run(dir / "active-2", "active", a2);
  const std::vector<ReportedRun> runs = read_runs(dir, {"active-1", "low-1", "active-2"});
  EXPECT_EQ(runs[0].scene, "exp2-cup1");
  EXPECT_EQ(runs[2].scene, "exp2-cup2");
  EXPECT_EQ(runs[1].record.controller, "low-compliance");
  EXPECT_EQ(runs[0].record.seed, 3u);
  EXPECT_NEAR(runs[0].record.real_time_factor, 7.25, 1e-12);

  const std::vector<ControllerPool> pools = pool_by_controller(runs);
  ASSERT_EQ(pools.size(), 2u);
  EXPECT_EQ(pools[0].controller, "active");  // first seen first
  EXPECT_EQ(pools[0].runs, 2);
  std::vector<core::TimeSeriesRow> both = a1;
  both.insert(both.end(), a2.begin(), a2.end());
  const core::ContactStatistics expected = core::contact_statistics(both);
  const core::ContactStatistics& got = pools[0].statistics;
  EXPECT_EQ(got.steps_in_contact, expected.steps_in_contact);
  EXPECT_NEAR(got.contacts.mean, expected.contacts.mean, 1e-12);
  EXPECT_NEAR(got.contacts.std, expected.contacts.std, 1e-12);
  EXPECT_NEAR(got.max_force_N.mean, expected.max_force_N.mean, 1e-12);
  EXPECT_NEAR(got.max_force_N.std, expected.max_force_N.std, 1e-12);
  EXPECT_NEAR(got.mean_force_N.std, expected.mean_force_N.std, 1e-12);
  // Pooling is not the mean of the runs' means when the runs differ in length.
  const double mean_of_means = 0.5 * (runs[0].statistics.contacts.mean + runs[2].statistics.contacts.mean);
  EXPECT_GT(std::abs(got.contacts.mean - mean_of_means), 0.1);

  const std::string table = controllers_markdown(pools);
  EXPECT_NE(table.find("| | active | low-compliance |"), std::string::npos) << table;
  EXPECT_NE(table.find("| runs / steps in contact | 2 / " + std::to_string(expected.steps_in_contact)),
            std::string::npos)
      << table;
  const std::string per_run = runs_markdown(runs);
  EXPECT_NE(per_run.find("| exp2-cup1 | active | 3 |"), std::string::npos) << per_run;
  const std::string csv = runs_csv(runs);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  // Box plots: a box per scene and controller, side by side in the scene's
  // group, in the controller's colour; every scene pooled in a last group.
  const std::string data = box_plot_data(runs);
  EXPECT_NE(data.find("\n2 16744206 \"exp2-cup1\" \"low-compliance\" 1 "), std::string::npos) << data;
  EXPECT_NE(data.find("\n4 2062260 \"exp2-cup2\" \"active\" 1 "), std::string::npos) << data;
  EXPECT_NE(data.find("\n7 2062260 \"all scenes\" \"active\" 2 "), std::string::npos) << data;
}

TEST(ExperimentTable, PoolsEachScenesSeedsApartAndKeepsTheirPeakForce) {
  const fs::path dir = palpate::testing::fresh_dir("experiment_table_scenes");
  std::mt19937 rng(11);
  // Two seeds on cup1, one on cup2, all active (the scene is the directory name's last digit).
  const auto s1 = random_rows(rng, 400, 5, 0.7), s2 = random_rows(rng, 600, 5, 0.9), other = random_rows(rng, 300, 4, 2.0);
  write_run(dir / "seed1-1", "active", s1);
  write_run(dir / "cup-2", "active", other);
  write_run(dir / "seed2-1", "active", s2);
  const std::vector<ReportedRun> runs = read_runs(dir, {"seed1-1", "cup-2", "seed2-1"});
  const auto peak = [](const std::vector<core::TimeSeriesRow>& rows) {
    double value = 0.0;
    for (const core::TimeSeriesRow& row : rows)
      if (row.n_contacts > 0) value = std::max(value, row.max_force_N);
    return value;
  };
  EXPECT_DOUBLE_EQ(runs[0].peak_force_N, peak(s1));

  const std::vector<ControllerPool> pools = pool_by_scene_and_controller(runs);
  ASSERT_EQ(pools.size(), 2u);
  EXPECT_EQ(pools[0].scene, "exp2-cup1");
  EXPECT_EQ(pools[0].runs, 2);
  EXPECT_EQ(pools[1].scene, "exp2-cup2");
  std::vector<core::TimeSeriesRow> seeds = s1;
  seeds.insert(seeds.end(), s2.begin(), s2.end());
  EXPECT_NEAR(pools[0].statistics.contacts.mean, core::contact_statistics(seeds).contacts.mean, 1e-12);
  EXPECT_NEAR(pools[0].statistics.max_force_N.std, core::contact_statistics(seeds).max_force_N.std, 1e-12);
  EXPECT_DOUBLE_EQ(pools[0].peak_force_N, std::max(peak(s1), peak(s2)));
  EXPECT_TRUE(pool_by_controller(runs)[0].scene.empty());
  EXPECT_DOUBLE_EQ(pool_by_controller(runs)[0].peak_force_N, std::max({peak(s1), peak(s2), peak(other)}));

  // The per-scene table appears once a scene has several seeds.
  const std::string report = report_markdown(runs);
  EXPECT_NE(report.find("Per scene and controller"), std::string::npos) << report;
  EXPECT_NE(report.find("| exp2-cup1 | active | 2 | " + std::to_string(pools[0].statistics.steps_in_contact) + " |"),
            std::string::npos)
      << report;
  const std::vector<ReportedRun> single(runs.begin(), runs.begin() + 2);
  EXPECT_EQ(report_markdown(single).find("Per scene and controller"), std::string::npos);
}

TEST(ExperimentTable, PooledMatchesTheConcatenatedSample) {
  const core::MeanStd a{2.0, 1.0}, b{5.0, 0.0};
  // {1, 3} and {5, 5, 5, 5}: mean 4, variance (9 + 1 + 4 · 1) / 6.
  const core::MeanStd p = pooled(a, 2, b, 4);
  EXPECT_NEAR(p.mean, 4.0, 1e-15);
  EXPECT_NEAR(p.std, std::sqrt(14.0 / 6.0), 1e-15);
  const core::MeanStd none = pooled({}, 0, {}, 0);
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.std, 0.0);
}

TEST(ExperimentTable, BoxSummaryHasTukeysWhiskers) {
  const BoxSummary box = box_summary({9, 1, 8, 2, 7, 3, 6, 4, 5});
  EXPECT_DOUBLE_EQ(box.q1, 3.0);
  EXPECT_DOUBLE_EQ(box.median, 5.0);
  EXPECT_DOUBLE_EQ(box.q3, 7.0);
  EXPECT_DOUBLE_EQ(box.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(box.whisker_high, 9.0);
  // An outlier beyond 1.5 interquartile ranges is left out of the whiskers.
  const BoxSummary outlier = box_summary({1, 2, 3, 4, 5, 6, 7, 8, 9, 100, -50});
  EXPECT_DOUBLE_EQ(outlier.whisker_high, 9.0);
  EXPECT_DOUBLE_EQ(outlier.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(box_summary({2.5, 0.5}).median, 1.5);
  EXPECT_DOUBLE_EQ(box_summary({}).median, 0.0);
}

TEST(ExperimentTable, ARunDirectoryWithoutItsRecordIsNamed) {
  const fs::path dir = palpate::testing::fresh_dir("experiment_table_bad");
  fs::create_directories(dir / "empty");
  try {
    static_cast<void>(read_reported_run(dir / "empty"));
    FAIL() << "accepted a directory without run.json";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "empty" / "run.json").string()), std::string::npos) << e.what();
  }
  fs::create_directories(dir / "no-controller");
  std::ofstream(dir / "no-controller" / "run.json") << "{\"scene\": \"x.yaml\", \"seed\": 1}";
  try {
    static_cast<void>(read_reported_run(dir / "no-controller"));
    FAIL() << "accepted a run.json without controller";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no key 'controller'"), std::string::npos) << e.what();
  }
  fs::create_directories(dir / "broken");
  std::ofstream(dir / "broken" / "run.json") << "{\"scene\": ";
  EXPECT_THROW(static_cast<void>(read_reported_run(dir / "broken")), core::InputError);
}

TEST(ExperimentTable, ASweepsOutputDirectoryStandsForItsRuns) {
  const fs::path dir = palpate::testing::fresh_dir("experiment_table_sweep");
  const std::vector<core::TimeSeriesRow> rows{{0.0, 1, 0.5, 0.5, 0}};
  for (const char* run : {"b-run", "a-run"}) write_run(dir / "sweep" / run, "active", rows);
  fs::create_directories(dir / "sweep" / "plots");                        // no run.json: not a run
  write_run(dir / "sweep" / "c-run.tmp-host-1-0", "active", rows);         // a run under way
  write_run(dir / "single", "active", rows);
  fs::create_directories(dir / "empty");
  const std::vector<fs::path> given{dir / "single", dir / "sweep", dir / "empty", dir / "missing"};
  const std::vector<fs::path> expected{dir / "single", dir / "sweep" / "a-run", dir / "sweep" / "b-run", dir / "empty",
                                       dir / "missing"};
  EXPECT_EQ(run_directories(given), expected);
}

}  // namespace
}  // namespace palpate::experiment
