// The box plots of a set of runs, drawn by the real gnuplot.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "palpate/experiment/box_plots.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ReportedRun run_of(const std::string& scene, const std::string& controller, double contacts_median) {
  ReportedRun run;
  run.scene = scene;
  run.record.controller = controller;
  run.contacts_box = {contacts_median - 2, contacts_median - 1, contacts_median, contacts_median + 1,
                      contacts_median + 2};
  run.max_force_box = {0.3, 0.45, 0.5, 0.55, 0.8};
  return run;
}

TEST(BoxPlots, OneLabelledBoxPerRunInEachPlotAndNothingHalfWritten) {
  const fs::path dir = testing::fresh_test_dir() / "plots";  // made by write_box_plots
  const std::vector<ReportedRun> runs = {run_of("exp2-cup1", "active", 5), run_of("exp2-cup1", "low-compliance", 3),
                                         run_of("exp2-cup2", "active", 4)};
  write_box_plots(runs, dir);
  for (const char* svg : {"contacts.svg", "max_force.svg"}) {
    const std::string text = read_text(dir / svg);
    ASSERT_NE(text.find("<svg"), std::string::npos) << svg;
    ASSERT_NE(text.find("</svg>"), std::string::npos) << svg;
    for (const char* label : {"exp2-cup1 active", "exp2-cup1 low-compliance", "exp2-cup2 active"})
      EXPECT_NE(text.find(label), std::string::npos) << svg << " has no box labelled " << label;
  }
  // Only the plots and their sources remain: no temporaries, no gnuplot log.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"box_plots.dat", "box_plots.gp", "contacts.svg", "max_force.svg"}));
  fs::remove_all(dir.parent_path());
}

TEST(BoxPlots, AnOutputDirectoryThatCannotBeMadeThrows) {
  // A directory where the plots cannot be made: its name is taken by a file.
  const fs::path dir = testing::fresh_test_dir();
  std::ofstream(dir / "plots") << "a file";
  EXPECT_ANY_THROW(write_box_plots({run_of("exp2-cup1", "active", 5)}, dir / "plots"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace palpate::experiment
