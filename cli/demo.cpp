// palpate demo: the main job on the built-in default scene. The active
// controller explores cup4 (Exp 2), the run's cloud is scored on the cup's
// inside, and the headline figures are printed: mean contacts, mean max
// force, coverage@5mm.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "evaluate_command.hpp"
#include "explore_command.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::cli {
namespace {

constexpr char kDemoScene[] = "scenes/exp2-cup4.yaml";
constexpr char kDemoObject[] = "objects/cup4.yaml";
constexpr char kDemoRegion[] = "inside";
constexpr double kHeadlineCoverageDelta_m = 0.005;

struct DemoArguments {
  std::filesystem::path data = PALPATE_DATA_DIR;
  std::filesystem::path out = "palpate-demo";
};

void run_demo(const DemoArguments& arguments) {
  const std::filesystem::path scene = arguments.data / kDemoScene;
  const std::filesystem::path object = arguments.data / kDemoObject;
  // Both inputs are checked before the run, so a missing object does not
  // leave a run directory without its score.
  for (const std::filesystem::path& file : {scene, object}) {
    if (!std::filesystem::is_regular_file(file)) {
      throw core::InputError(file, "no such file (the demo reads its scene and object from --data)");
    }
  }

  ExploreArguments explore;
  explore.scene = scene;
  explore.out = arguments.out;
  explore.controller = "active";
  const experiment::ExploreResult run = run_explore(explore);

  EvaluateArguments evaluate;
  evaluate.files.ground_truth = object;
  evaluate.files.cloud = run.run_dir / "tactile.pcd";
  evaluate.options.region = kDemoRegion;
  evaluate.out = run.run_dir / "metrics.json";
  const evaluate::MetricsReport metrics = run_evaluate(evaluate);

  const core::ContactStatistics& s = run.info.summary;
  std::vector<std::string> names;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(run.run_dir))
    names.push_back(entry.path().filename().string());
  std::ranges::sort(names);
  std::string written;
  for (const std::string& name : names) written += (written.empty() ? "" : ", ") + name;
  std::printf("demo: %s (%s)\n", run.run_dir.string().c_str(), written.c_str());
  std::printf("  mean contacts %.2f, mean max force %.2f N, mean force %.2f N, coverage@5mm %.1f %% of cup4's %s\n",
              s.contacts.mean, s.max_force_N.mean, s.mean_force_N.mean,
              100.0 * metrics.coverage.at(kHeadlineCoverageDelta_m), kDemoRegion);
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  CLI::App* command = app.add_subcommand(
      "demo", "The main job on the built-in default scene: the active controller explores cup4 (Exp 2), then the "
              "run's cloud is scored on the cup's inside; prints mean contacts, mean max force and coverage@5mm");
  command->add_option("--out", arguments->out, "Run directory to create (must not exist)")->capture_default_str();
  command->add_option("--data", arguments->data, "Data directory holding scenes/ and objects/")
      ->capture_default_str();
  command->callback([arguments] { run_demo(*arguments); });
}

}  // namespace palpate::cli
