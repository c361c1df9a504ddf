// Comparing strategies object by object: synthetic run directories (run.json,
// timeseries.csv and metrics.json written by the project's own writers) are
// grouped by object and strategy; each group's coverage at the time the
// object's fixed runs end and at its runs' end is the mean ± std of its
// seeds, its curve the mean with the seeds' range; the text report and the
// HTML page show them.

#include "palpate/experiment/coverage_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/evaluate/metrics_report.hpp"
#include "palpate/experiment/html_report.hpp"
#include "palpate/experiment/run_record.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct SyntheticRun {
  std::string name;
  std::string object;  // mesh stem
  std::string region;
  std::string strategy;
  std::uint64_t seed = 1;
  double sim_s = 0.0;
  /// Coverage at each whole second 0 … last_second (none: the run is not scored).
  int last_second = -1;
  std::function<double(double)> coverage;
};

/// Writes the run's directory under `root` as palpate explore and score_run would.
fs::path write_run(const fs::path& root, const SyntheticRun& run) {
  const fs::path dir = root / run.name;
  fs::create_directories(dir);
  const std::vector<core::TimeSeriesRow> rows{{0.0, 1, 0.5, 0.5, 0}, {run.sim_s, 2, 0.6, 0.5, 0}};
  core::write_time_series_csv(rows, dir / "timeseries.csv");
  RunRecord record;
  record.scene = "/x/" + run.object + "-scene.yaml";
  record.controller = "active";
  record.strategy = run.strategy;
  record.seed = run.seed;
  record.sim_s = run.sim_s;
  record.wall_s = run.sim_s / 5.0;
  record.object_mesh = "/x/objects/" + run.object + ".ply";
  write_run_record(dir / "run.json", record);
  if (run.last_second >= 0) {
    evaluate::MetricsReport metrics;
    metrics.inputs.region = run.region;
    metrics.coverage.curve_delta_m = 0.005;
    for (int second = 0; second <= run.last_second; ++second)
      metrics.coverage.over_time.push_back({static_cast<double>(second), run.coverage(second)});
    const double final_coverage = metrics.coverage.over_time.back().coverage;
    metrics.coverage.by_delta = {{0.002, 0.5 * final_coverage}, {0.005, final_coverage}, {0.010, final_coverage}};
    std::ofstream(dir / "metrics.json") << metrics.to_json() << '\n';
  }
  return dir;
}

/// The table's runs, and a cup explored by `random` only, and a run left unscored.
std::vector<ReportedRun> synthetic_runs(const fs::path& root) {
  const auto linear = [](double rate) { return [rate](double t) { return rate * t; }; };
  const std::vector<SyntheticRun> runs{
      // Listed before the fixed runs: the order of strategies is touch_strategy_names()'s.
      {"table-random-1", "table-bump", "top", "random", 1, 120.0, 120, linear(0.006)},
      // Nothing sensed after 100 s: its coverage holds from there.
      {"table-random-2", "table-bump", "top", "random", 2, 120.0, 100, linear(0.002)},
      {"table-fixed-1", "table-bump", "top", "fixed", 1, 35.0, 35, linear(0.01)},
      // Ended a hair before 35 s; its curve still counts the 35th second.
      {"table-fixed-2", "table-bump", "top", "fixed", 2, 34.9996, 35, linear(0.02)},
      {"cup-random-1", "cup1", "inside", "random", 1, 60.0, 60, linear(0.01)},
      {"cup-unscored", "cup1", "inside", "fixed", 1, 30.0, -1, nullptr},
  };
  std::vector<ReportedRun> reported;
  for (const SyntheticRun& run : runs) reported.push_back(read_reported_run(write_run(root, run)));
  return reported;
}

TEST(CoverageComparison, CoverageAtATimeIsTheCurveAtTheLastWholeSecondBefore) {
  ReportedRun run;
  run.coverage_over_time = {{0.0, 0.0}, {1.0, 0.1}, {2.0, 0.3}, {3.0, 0.35}};
  EXPECT_EQ(coverage_at(run, -1.0), 0.0);
  EXPECT_EQ(coverage_at(run, 1.0), 0.1);
  EXPECT_EQ(coverage_at(run, 1.99), 0.1);
  EXPECT_EQ(coverage_at(run, 1.9996), 0.3);  // within the 1 ms of a step
  EXPECT_EQ(coverage_at(run, 2.5), 0.3);
  EXPECT_EQ(coverage_at(run, 100.0), 0.35);  // held after the curve ends
}

TEST(CoverageComparison, GroupsByObjectThenStrategyAndComparesAtTheFixedRunsEnd) {
  const fs::path root = palpate::testing::fresh_test_dir();
  const std::vector<ReportedRun> runs = synthetic_runs(root);
  const std::vector<ObjectCoverage> objects = coverage_by_object_and_strategy(runs);
  ASSERT_EQ(objects.size(), 2u);

  const ObjectCoverage& table = objects[0];
  EXPECT_EQ(table.object, "table-bump");
  EXPECT_EQ(table.region, "top");
  EXPECT_EQ(table.delta_m, 0.005);
  ASSERT_TRUE(table.fixed_end_s);
  EXPECT_EQ(*table.fixed_end_s, 35.0);  // the later of the two fixed runs
  ASSERT_EQ(table.strategies.size(), 2u);
  const StrategyCoverage& fixed = table.strategies[0];
  const StrategyCoverage& random = table.strategies[1];
  EXPECT_EQ(fixed.strategy, "fixed");
  EXPECT_EQ(random.strategy, "random");
  ASSERT_EQ(fixed.runs.size(), 2u);
  EXPECT_EQ(fixed.runs[0].filename(), "table-fixed-1");

  // Fixed: 0.35 and 0.70 at 35 s, which is also their end.
  ASSERT_TRUE(fixed.at_fixed_end);
  EXPECT_NEAR(fixed.at_fixed_end->mean, (0.35 + 0.70) / 2, 1e-12);
  EXPECT_NEAR(fixed.at_fixed_end->std, (0.70 - 0.35) / 2, 1e-12);
  EXPECT_NEAR(fixed.at_end.mean, fixed.at_fixed_end->mean, 1e-12);
  EXPECT_NEAR(fixed.end_s, (35.0 + 34.9996) / 2, 1e-12);
  // Random: 0.006·35 and 0.002·35 at the fixed end; 0.006·120 and 0.002·100 (held) at the budget.
  ASSERT_TRUE(random.at_fixed_end);
  EXPECT_NEAR(random.at_fixed_end->mean, (0.21 + 0.07) / 2, 1e-12);
  EXPECT_NEAR(random.at_fixed_end->std, (0.21 - 0.07) / 2, 1e-12);
  EXPECT_NEAR(random.at_end.mean, (0.72 + 0.20) / 2, 1e-12);
  EXPECT_NEAR(random.at_end.std, (0.72 - 0.20) / 2, 1e-12);
  EXPECT_EQ(random.end_s, 120.0);

  // The curve: every whole second of the longest run, the mean and the seeds' range.
  ASSERT_EQ(random.t_s.size(), 121u);
  EXPECT_EQ(random.t_s.back(), 120.0);
  EXPECT_NEAR(random.mean[110], (0.006 * 110 + 0.2) / 2, 1e-12);
  EXPECT_NEAR(random.low[110], 0.2, 1e-12);
  EXPECT_NEAR(random.high[110], 0.006 * 110, 1e-12);
  for (std::size_t i = 0; i < random.t_s.size(); ++i) {
    EXPECT_LE(random.low[i], random.mean[i]);
    EXPECT_LE(random.mean[i], random.high[i]);
  }
  EXPECT_EQ(fixed.t_s.size(), 36u);

  // The cup has no fixed run scored: nothing to compare at its end; the unscored run is left out.
  const ObjectCoverage& cup = objects[1];
  EXPECT_EQ(cup.object, "cup1");
  EXPECT_FALSE(cup.fixed_end_s);
  ASSERT_EQ(cup.strategies.size(), 1u);
  EXPECT_FALSE(cup.strategies[0].at_fixed_end);
  EXPECT_EQ(cup.strategies[0].runs.size(), 1u);
  EXPECT_NEAR(cup.strategies[0].at_end.mean, 0.6, 1e-12);
  EXPECT_EQ(cup.strategies[0].at_end.std, 0.0);
}

TEST(CoverageComparison, TheTextReportPrintsTheTableAndTheStrategies) {
  const fs::path root = palpate::testing::fresh_test_dir();
  const std::vector<ReportedRun> runs = synthetic_runs(root);
  const std::string table = coverage_markdown(coverage_by_object_and_strategy(runs));
  EXPECT_NE(table.find("| object | region | strategy | runs | fixed runs' end (s) | coverage@5mm then (%) | end (s) | "
                       "coverage@5mm at the end (%) |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| table-bump | top | fixed | 2 | 35.0 | 52.5 ± 17.5 | 35.0 | 52.5 ± 17.5 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| table-bump | top | random | 2 | 35.0 | 14.0 ± 7.0 | 120.0 | 46.0 ± 26.0 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| cup1 | inside | random | 1 |  |  | 60.0 | 60.0 ± 0.0 |"), std::string::npos) << table;
  EXPECT_EQ(coverage_markdown({}), "");

  const std::string report = report_markdown(runs);
  EXPECT_NE(report.find("Coverage per object and strategy"), std::string::npos) << report;
  EXPECT_NE(report.find(table), std::string::npos);
  // The strategies split the per-scene pools and appear in the per-run table.
  // (a pool: runs, steps in contact; a run: seed, steps in contact)
  EXPECT_NE(report.find("| table-bump-scene | active | random | 2 | 4 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| table-bump-scene | active | fixed | 2 | 4 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| table-bump-scene | active | random | 2 | 2 |"), std::string::npos) << report;
  // Runs of the fixed strategy only keep the run table as it was.
  const std::vector<ReportedRun> fixed_only(runs.begin() + 2, runs.begin() + 4);
  const std::string fixed_report = report_markdown(fixed_only);
  EXPECT_NE(fixed_report.find("Per run:\n\n| scene | controller | seed |"), std::string::npos) << fixed_report;
}

TEST(CoverageComparison, TheHtmlPageDrawsAPlotPerObject) {
  const fs::path root = palpate::testing::fresh_test_dir();
  const std::vector<ReportedRun> runs = synthetic_runs(root);
  const std::vector<std::string> object_svgs{"<svg id=\"table\"></svg>", "<svg id=\"cup\"></svg>"};
  const std::string page =
      html_report_page(runs, root, "", "", {}, "", coverage_by_object_and_strategy(runs), object_svgs);
  const std::size_t section = page.find("<h2>Coverage over time per object and strategy</h2>");
  ASSERT_NE(section, std::string::npos);
  const std::size_t table_plot = page.find("<svg id=\"table\">", section);
  const std::size_t cup_plot = page.find("<svg id=\"cup\">", section);
  ASSERT_NE(table_plot, std::string::npos);
  ASSERT_NE(cup_plot, std::string::npos);
  EXPECT_LT(table_plot, cup_plot);
  EXPECT_NE(page.find("table-bump (top)", table_plot), std::string::npos);
  EXPECT_NE(page.find("<th>coverage@5mm then (%)</th>"), std::string::npos);  // the table, as HTML

  // Drawn by gnuplot: a curve and a band per strategy, the fixed runs' end marked.
  write_html_report(runs, root / "report.html");
  const std::string drawn = file_text(root / "report.html");
  const std::size_t drawn_section = drawn.find("<h2>Coverage over time per object and strategy</h2>");
  ASSERT_NE(drawn_section, std::string::npos);
  EXPECT_NE(drawn.find("<svg", drawn_section), std::string::npos);
  EXPECT_NE(drawn.find("random (2 runs)", drawn_section), std::string::npos);
  EXPECT_NE(drawn.find("fixed (2 runs)", drawn_section), std::string::npos);
  EXPECT_NE(drawn.find("random (1 run)", drawn_section), std::string::npos);
  // The runs' own figures name a planned run's strategy.
  EXPECT_NE(drawn.find("table-bump-scene, active, random, seed 2"), std::string::npos);
}

}  // namespace
}  // namespace palpate::experiment
