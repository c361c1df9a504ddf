// `palpate report` run as a user would: the tables and box plots of two small
// runs, and on bad input one error line naming the file, exit code 2, and no
// table written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/run_record.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

/// A run directory as palpate explore writes it, with `steps` steps of
/// `contacts` contacts at `force_N`.
void write_run(const fs::path& dir, const std::string& controller, int steps, int contacts, double force_N) {
  fs::create_directories(dir);
  std::vector<palpate::core::TimeSeriesRow> rows;
  for (int i = 0; i < steps; ++i) rows.push_back({1e-3 * i, contacts, force_N, force_N, 1});
  palpate::core::write_time_series_csv(rows, dir / "timeseries.csv");
  palpate::experiment::RunRecord record;
  record.scene = "scenes/exp2-cup1.yaml";
  record.controller = controller;
  record.seed = 1;
  record.sim_s = 1.0;
  record.wall_s = 1.0 / 6.5;
  // The active run's arm met the force guard: two yields and a retreat.
  if (controller == "active")
    record.events = {{0.01, "yield", "index_tip", 1.2}, {0.02, "yield", "index_tip", 1.4},
                     {0.03, "retreat", "index_tip", 2.6}};
  palpate::experiment::write_run_record(dir / "run.json", record);
}

TEST(ReportCli, PrintsAndWritesTheTables) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_tables");
  write_run(dir / "a", "active", 100, 5, 0.5);
  write_run(dir / "b", "low-compliance", 300, 2, 0.25);
  const auto result = palpate::testing::run_palpate("report " + quoted(dir / "a") + " " + quoted(dir / "b") +
                                                        " --out " + quoted(dir / "table.md") + " --csv " +
                                                        quoted(dir / "runs.csv") + " --plots " +
                                                        quoted(dir / "plots"),
                                                    dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("| Nb. contacts | 5.00 ± 0.00 | 2.00 ± 0.00 |"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| Max force (N) | 0.50 ± 0.00 | 0.25 ± 0.00 |"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| exp2-cup1 | low-compliance | 1 | 300 |"), std::string::npos) << result.out;
  const std::string table = palpate::testing::read_text(dir / "table.md");
  EXPECT_NE(table.find("| | active | low-compliance |"), std::string::npos) << table;
  for (const char* file : {"contacts.svg", "max_force.svg", "box_plots.dat", "box_plots.gp"})
    EXPECT_TRUE(fs::exists(dir / "plots" / file)) << file;
  EXPECT_NE(palpate::testing::read_text(dir / "plots" / "contacts.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "plots" / "contacts.svg.tmp"));
  const std::string csv = palpate::testing::read_text(dir / "runs.csv");
  EXPECT_NE(csv.find(",exp2-cup1,active,1,completed,100,5,0,0.5,0,0.5,0,0.5,1,6.5,,,,2,1,fixed\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",exp2-cup1,low-compliance,1,completed,300,2,0,0.25,0,0.25,0,0.25,1,6.5,,,,0,0,fixed\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(result.out.find("| Guard: yields / retreats | 2 / 1 | 0 / 0 |"), std::string::npos) << result.out;
}

// From the runs' own directory, with paths relative to it (gnuplot runs in the
// plots' directory); nothing but errors goes to stderr.
TEST(ReportCli, PlotsIntoADirectoryRelativeToTheWorkingDirectory) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_relative");
  write_run(dir / "a", "active", 10, 0, 0.0);
  const auto result = palpate::testing::run_palpate("report a --plots plots", dir, "cd " + quoted(dir) + " &&");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  for (const char* file : {"contacts.svg", "max_force.svg"}) EXPECT_TRUE(fs::exists(dir / "plots" / file)) << file;
  EXPECT_FALSE(fs::exists(dir / "plots" / ".gnuplot.log"));
}

TEST(ReportCli, ReadsTheRunsOfASweepsOutputDirectory) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_sweep");
  write_run(dir / "sweep" / "a", "active", 100, 5, 0.5);
  write_run(dir / "sweep" / "b", "low-compliance", 300, 2, 0.25);
  fs::create_directories(dir / "sweep" / "plots");
  const auto result = palpate::testing::run_palpate("report " + quoted(dir / "sweep"), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("| | active | low-compliance |"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| runs / steps in contact | 1 / 100 | 1 / 300 |"), std::string::npos) << result.out;
}

TEST(ReportCli, RejectsARunWithoutItsRecordAndWritesNothing) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_bad");
  write_run(dir / "a", "active", 10, 1, 0.5);
  fs::create_directories(dir / "not-a-run");
  const fs::path out = dir / "table.md";
  auto result = palpate::testing::run_palpate(
      "report " + quoted(dir / "a") + " " + quoted(dir / "not-a-run") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, (dir / "not-a-run" / "run.json").string(), out);

  std::ofstream(dir / "a" / "timeseries.csv", std::ios::app) << "0.5,1,NaN,0.5,1\n";
  result = palpate::testing::run_palpate("report " + quoted(dir / "a") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, (dir / "a" / "timeseries.csv").string() + ":12:", out);

  result = palpate::testing::run_palpate("report " + quoted(dir / "missing") + " --out " + quoted(out), dir);
  palpate::testing::expect_rejected(result, "not a run directory", out);
}

TEST(ReportCli, WritesOneSelfContainedHtmlPage) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_html");
  write_run(dir / "a", "active", 100, 5, 0.5);
  write_run(dir / "b", "low-compliance", 300, 2, 0.25);
  const auto result = palpate::testing::run_palpate(
      "report " + quoted(dir / "a") + " " + quoted(dir / "b") + " --html " + quoted(dir / "report.html"), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("wrote " + (dir / "report.html").string()), std::string::npos) << result.out;
  const std::string page = palpate::testing::read_text(dir / "report.html");
  // The Table 4.3 block, as the Markdown has it.
  EXPECT_NE(page.find("<tr><td>Nb. contacts</td><td>5.00 ± 0.00</td><td>2.00 ± 0.00</td></tr>"), std::string::npos);
  // Two box plots and a figure over time per run, inline.
  std::size_t svgs = 0;
  for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) ++svgs;
  EXPECT_EQ(svgs, 4u);
  EXPECT_NE(page.find("exp2-cup1, low-compliance, seed 1"), std::string::npos);
  // A link to each run's view, relative to the page; nothing to fetch.
  EXPECT_NE(page.find("href=\"a/view.html\""), std::string::npos);
  EXPECT_NE(page.find("href=\"b/view.html\""), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  // No temporary left beside it.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  fs::remove_all(dir);
}

TEST(ReportCli, ViewsNeedTheirRunsFilesAndTheHtmlPage) {
  const fs::path dir = palpate::testing::fresh_dir("report_cli_views");
  write_run(dir / "a", "active", 10, 1, 0.5);
  // The run has no cloud: its view cannot be made, and nothing is written.
  auto result = palpate::testing::run_palpate(
      "report " + quoted(dir / "a") + " --html " + quoted(dir / "report.html") + " --views", dir);
  palpate::testing::expect_rejected(result, (dir / "a" / "tactile.ply").string(), dir / "report.html");
  EXPECT_FALSE(fs::exists(dir / "a" / "view.html"));
  result = palpate::testing::run_palpate("report " + quoted(dir / "a") + " --views --out " + quoted(dir / "t.md"), dir);
  palpate::testing::expect_rejected(result, "--views", dir / "t.md");
  fs::remove_all(dir);
}

}  // namespace
