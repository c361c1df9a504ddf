// The box plots of a set of runs, drawn by the real gnuplot.

#include <gtest/gtest.h>

#include <cstdio>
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
  for (int i = -2; i <= 2; ++i) {
    run.contacts_steps.push_back(static_cast<float>(contacts_median + i));
    run.max_force_steps_N.push_back(static_cast<float>(0.5 + 0.1 * i));
  }
  return run;
}

TEST(BoxPlots, ScenesAndControllersLabelledInEachPlotAndNothingHalfWritten) {
  const fs::path dir = testing::fresh_test_dir() / "plots";  // made by write_box_plots
  const std::vector<ReportedRun> runs = {run_of("exp2-cup1", "active", 5), run_of("exp2-cup1", "low-compliance", 3),
                                         run_of("exp2-cup2", "active", 4)};
  write_box_plots(runs, dir);
  for (const char* svg : {"contacts.svg", "max_force.svg"}) {
    const std::string text = read_text(dir / svg);
    ASSERT_NE(text.find("<svg"), std::string::npos) << svg;
    ASSERT_NE(text.find("</svg>"), std::string::npos) << svg;
    // The scenes' groups on the x axis, the controllers in the key.
    for (const char* label : {"exp2-cup1", "exp2-cup2", "all scenes", "active", "low-compliance"})
      EXPECT_NE(text.find(label), std::string::npos) << svg << " has no label " << label;
  }
  // Only the plots and their sources remain: no temporaries, no gnuplot log.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"box_plots.dat", "box_plots.gp", "contacts.svg", "max_force.svg"}));
  fs::remove_all(dir.parent_path());
}

TEST(BoxPlots, PoolEachScenesRunsPerControllerWithClearlyDifferentColours) {
  const std::vector<ReportedRun> runs = {run_of("exp2-cup1", "active", 5), run_of("exp2-cup1", "low-compliance", 3),
                                         run_of("exp2-cup1", "active", 7), run_of("exp2-cup2", "high-compliance", 2)};
  const std::vector<PooledBox> boxes = pooled_boxes(runs);
  ASSERT_EQ(boxes.size(), 6u);  // cup1: active, low; cup2: high; all scenes: the three
  EXPECT_EQ(boxes[0].scene, "exp2-cup1");
  EXPECT_EQ(boxes[0].controller, "active");
  EXPECT_EQ(boxes[0].runs, 2);
  EXPECT_DOUBLE_EQ(boxes[0].contacts.median, 6.0);  // 3..7 and 5..9 pooled
  EXPECT_NEAR(boxes[0].contacts.whisker_low, 3.45, 1e-6);  // 5th and 95th percentiles of 3 4 5 5 6 6 7 7 8 9
  EXPECT_NEAR(boxes[0].contacts.whisker_high, 8.55, 1e-6);
  EXPECT_EQ(boxes[3].scene, "all scenes");
  const std::vector<std::string> controllers = {"active", "low-compliance", "high-compliance"};
  EXPECT_NE(controller_colour("active", controllers), controller_colour("low-compliance", controllers));
  EXPECT_NE(controller_colour("low-compliance", controllers), controller_colour("high-compliance", controllers));
  // The y range leaves a margin beyond the whiskers (0.2 of 0 1 2 3 4 up to
  // 8.55): 8 % of their span on each side.
  const std::string script = box_plot_script(runs, "box_plots.dat");
  const std::size_t at = script.find("set yrange [");
  ASSERT_NE(at, std::string::npos) << script;
  double low = 0.0, high = 0.0;
  ASSERT_EQ(std::sscanf(script.c_str() + at, "set yrange [%lf:%lf]", &low, &high), 2);
  EXPECT_NEAR(low, 0.2 - 0.08 * 8.35, 1e-9);
  EXPECT_NEAR(high, 8.55 + 0.08 * 8.35, 1e-9);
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
