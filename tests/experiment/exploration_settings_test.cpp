// How a shipped scene with a region switches strategy (checked as explore()
// checks before it writes): a planner runs for the budget with the
// exploration's controller parameters over the scene's, whose errors name
// their key and line; the references run for their duration without them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::experiment {
namespace {

const std::filesystem::path kTable = std::filesystem::path(PALPATE_DATA_DIR) / "scenes/exp1-table.yaml";

TEST(ExplorationSettings, APlannerRunsForTheBudgetAndTheReferencesForTheirDuration) {
  const Scene scene = load_scene(kTable);
  ASSERT_TRUE(scene.exploration);
  EXPECT_EQ(scene.exploration->strategy, "fixed");
  ASSERT_TRUE(scene.exploration->budget_s);
  EXPECT_NE(scene.duration_s, *scene.exploration->budget_s);
  for (const std::string strategy : {"fixed", "random", "next-best-touch"}) {
    ExploreSettings settings;
    settings.strategy = strategy;
    EXPECT_NO_THROW(check_explore(scene, settings)) << strategy;
  }
}

TEST(ExplorationSettings, APlannersControllerParameterErrorNamesItsKeyAndLine) {
  const std::filesystem::path dir = testing::fresh_dir("exploration_settings");
  std::ifstream in(kTable);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "arm_speed_m_s: 0.2";
  const auto at = text.find(key, text.find("exploration:"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "arm_speed_m_s: -1");
  // The copy names the shipped robots and object from its own folder.
  const std::string data_dir = std::string(PALPATE_DATA_DIR) + "/";
  for (std::size_t p = text.find("../"); p != std::string::npos; p = text.find("../", p + data_dir.size()))
    text.replace(p, 3, data_dir);
  const std::filesystem::path file = dir / "table.yaml";
  std::ofstream(file) << text;
  const Scene scene = load_scene(file);
  EXPECT_NO_THROW(check_explore(scene, {})) << "the references run without the planner's parameters";
  ExploreSettings planned;
  planned.strategy = "next-best-touch";
  try {
    check_explore(scene, planned);
    ADD_FAILURE() << "a negative speed was accepted";
  } catch (const core::InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("exploration.parameters.arm_speed_m_s"), std::string::npos) << what;
    EXPECT_NE(what.find(file.filename().string() + ":"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace palpate::experiment
