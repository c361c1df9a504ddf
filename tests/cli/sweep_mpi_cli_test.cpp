// `palpate sweep --mpi` under mpirun with two processes, as on two machines
// sharing a file system: each run is made once, by one process; the report is
// written once and equals a one-process sweep's; a second call keeps every
// run; a bad sweep file is one error line from the whole job, exit code 2; a
// process that fails alone ends the job instead of leaving the others waiting.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "palpate/experiment/run_record.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

/// Two processes on this machine (the variables let Open MPI run as root, as in
/// CI; --quiet keeps mpirun's own notice of a failed process off stderr). A job
/// that hangs is ended after 5 minutes, with exit code 124.
std::string mpirun() {
  return std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout 300 ") + PALPATE_MPIEXEC +
         " --quiet --oversubscribe -n 2";
}

int occurrences(const std::string& text, const std::string& what) {
  int count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

/// runs.csv without the columns that name where a run went and how fast it was.
std::vector<std::string> runs_csv_results(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header, rows;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell, kept;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i)
      if (i < header.size() && header[i] != "dir" && header[i] != "real_time_factor") kept += cell + ",";
    rows.push_back(kept);
  }
  return rows;
}

TEST(SweepMpiCli, TwoProcessesShareTheRunsAndOneWritesTheReport) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_mpi_cli");
  const std::string data = PALPATE_DATA_DIR;
  // 4.5 s: the fingers are in the cups from about 3.5 s.
  std::ofstream(dir / "sweep.yaml") << "scenes: [" << data << "/scenes/exp2-cup1.yaml, " << data
                                    << "/scenes/exp2-cup2.yaml]\n"
                                       "controllers: [active, low-compliance]\nduration_s: 4.5\n";
  const fs::path shared = dir / "shared", alone = dir / "alone";
  const std::string sweep = "sweep " + quoted(dir / "sweep.yaml") + " --jobs 1 --out ";
  auto result = palpate::testing::run_palpate(sweep + quoted(shared) + " --mpi", dir, mpirun());
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const std::vector<std::string> names = {"exp2-cup1-active-seed1", "exp2-cup1-low-compliance-seed1",
                                          "exp2-cup2-active-seed1", "exp2-cup2-low-compliance-seed1"};
  for (const std::string& name : names) {
    EXPECT_TRUE(fs::exists(shared / name / "run.json")) << name;
    EXPECT_EQ(occurrences(result.out, "] " + name + ": "), 1) << result.out;
  }
  EXPECT_EQ(occurrences(result.out, " on process 0 of 2] "), 2) << result.out;
  EXPECT_EQ(occurrences(result.out, " on process 1 of 2] "), 2) << result.out;
  EXPECT_EQ(occurrences(result.out, "\nwrote "), 1) << result.out;

  const auto one_process = palpate::testing::run_palpate(sweep + quoted(alone), dir);
  ASSERT_EQ(one_process.exit_code, 0) << one_process.err;
  const std::vector<std::string> shared_rows = runs_csv_results(shared / "runs.csv");
  ASSERT_EQ(shared_rows.size(), names.size());
  EXPECT_EQ(shared_rows, runs_csv_results(alone / "runs.csv"));
  // The runs touched the cups: the comparison is of real figures.
  EXPECT_NE(palpate::testing::read_text(shared / "report.md").find("| runs / steps in contact | 2 / "),
            std::string::npos);
  EXPECT_EQ(palpate::testing::read_text(shared / "report.md").find("| runs / steps in contact | 2 / 0 |"),
            std::string::npos);

  result = palpate::testing::run_palpate(sweep + quoted(shared) + " --mpi", dir, mpirun());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const std::string& name : names) EXPECT_EQ(occurrences(result.out, name + ": kept (already run)"), 1);
  EXPECT_EQ(result.out.find("[1/"), std::string::npos) << result.out;
}

TEST(SweepMpiCli, ABadSweepIsOneErrorLineFromTheWholeJob) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_mpi_cli_bad");
  std::ofstream(dir / "sweep.yaml") << "scenes: [missing.yaml]\n";
  const fs::path out = dir / "runs";
  const auto result =
      palpate::testing::run_palpate("sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out) + " --mpi", dir,
                                    mpirun());
  palpate::testing::expect_rejected(result, "missing.yaml", out);
}

TEST(SweepMpiCli, AProcessThatFailsAloneEndsTheJob) {
  const fs::path dir = palpate::testing::fresh_dir("sweep_mpi_cli_alone");
  const std::string data = PALPATE_DATA_DIR;
  std::ofstream(dir / "sweep.yaml") << "scenes: [" << data << "/scenes/exp2-cup1.yaml, " << data
                                    << "/scenes/exp2-cup2.yaml]\ncontrollers: [active]\nduration_s: 3\n";
  // The second run (process 1's) was made before, and its cloud is broken:
  // process 1 fails while scoring it, as process 0 is still running the first.
  const fs::path out = dir / "runs", broken = out / "exp2-cup2-active-seed1";
  fs::create_directories(broken);
  palpate::experiment::RunRecord record;
  record.scene = data + "/scenes/exp2-cup2.yaml";
  record.controller = "active";
  record.seed = 1;
  record.sim_s = 3.0;
  record.object_mesh = data + "/objects/cup2.ply";
  palpate::experiment::write_run_record(broken / "run.json", record);
  std::ofstream(broken / "tactile.pcd") << "not a point cloud\n";
  const auto result = palpate::testing::run_palpate(
      "sweep " + quoted(dir / "sweep.yaml") + " --out " + quoted(out) + " --mpi --score", dir, mpirun());
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_NE(result.err.find((broken / "tactile.pcd").string()), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(fs::exists(out / "report.md"));
}

}  // namespace
