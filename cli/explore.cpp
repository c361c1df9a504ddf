// palpate explore: run a scene (robot, object, controller) and write its run
// directory: tactile.pcd/.ply, timeseries.csv, trajectory.csv, links.json,
// occupancy.bt, run.json.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "explore_command.hpp"
#include "option_table.hpp"
#include "palpate/control/controller_factory.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/experiment/touch_strategy.hpp"

namespace palpate::cli {

experiment::ExploreResult run_explore(const ExploreArguments& arguments) {
  const experiment::Scene scene = experiment::load_scene(arguments.scene);
  experiment::ExploreSettings settings;
  settings.controller = arguments.controller;
  settings.seed = arguments.seed;
  settings.duration_s = arguments.duration_s;
  settings.strategy = arguments.strategy;
  settings.budget_s = arguments.budget_s;
  settings.occupancy = arguments.occupancy;
  settings.occupancy_options = arguments.occupancy_options;
  settings.progress_line = true;
  const experiment::ExploreResult result = experiment::explore(scene, arguments.out, settings);
  const experiment::RunRecord& info = result.info;
  const core::ContactStatistics& s = info.summary;
  std::printf("run: %s (%s, controller %s, strategy %s, seed %llu)\n", result.run_dir.string().c_str(),
              info.status.c_str(), info.controller.c_str(), info.strategy.c_str(),
              static_cast<unsigned long long>(info.seed));
  if (!info.approaches.empty()) {
    const auto count = [&](const char* outcome) {
      return std::count_if(info.approaches.begin(), info.approaches.end(),
                           [&](const experiment::RunApproach& approach) { return approach.outcome == outcome; });
    };
    std::printf("  approaches: %zu (touched %td, no contact %td, unreachable %td, unfinished %td)\n",
                info.approaches.size(), count("touched"), count("no_contact"), count("unreachable"), count("unfinished"));
  }
  if (!info.error.empty()) std::printf("  %s\n", info.error.c_str());
  std::printf("  %.2f s simulated in %.2f s (real-time factor %.2f)\n", info.sim_s, info.wall_s,
              info.wall_s > 0 ? info.sim_s / info.wall_s : 0.0);
  std::printf("  over %lld steps in contact: contacts %.2f ± %.2f, max force %.2f ± %.2f N, mean force %.2f ± %.2f N\n",
              s.steps_in_contact, s.contacts.mean, s.contacts.std, s.max_force_N.mean, s.max_force_N.std,
              s.mean_force_N.mean, s.mean_force_N.std);
  return result;
}

void add_explore_command(CLI::App& app) {
  auto arguments = std::make_shared<ExploreArguments>();
  CLI::App* command = app.add_subcommand(
      "explore", "Run a scene: the hand explores the object under a controller; writes the run directory "
                 "(tactile.pcd, tactile.ply, timeseries.csv, occupancy.bt, run.json)");
  OptionTable table(command);
  command->add_option("SCENE", arguments->scene, "Scene file (YAML), e.g. data/scenes/exp2-cup4.yaml")->required();
  std::string names;
  for (const std::string& name : control::controller_names()) names += (names.empty() ? "" : "|") + name;
  table.add("--controller", arguments->controller, "ExploreSettings::controller", "Controller instead of the scene's: " + names);
  command->add_option("--seed", arguments->seed, "Seed of the sensor noise instead of the scene's")
      ->check(whole_number());
  table.add("--duration", arguments->duration_s, "ExploreSettings::duration_s", "Simulated duration instead of the scene's, s");
  table.add("--strategy", arguments->strategy, "ExploreSettings::strategy",
            "Exploration strategy instead of the scene's: " + experiment::touch_strategy_name_list("|"));
  table.add("--budget", arguments->budget_s, "ExploreSettings::budget_s",
            "Exploration budget instead of the scene's (the run's simulated duration), s");
  command->add_option("--out", arguments->out, "Run directory to create (must not exist)")->required();
  command->add_flag("!--no-occupancy", arguments->occupancy, "Do not record the OctoMap occupancy (occupancy.bt)");
  table.add("--occupancy-resolution", arguments->occupancy_options.resolution_m, "OccupancyOptions::resolution_m",
            "Voxel edge of occupancy.bt, m")
      ->capture_default_str();
  table.on_run([arguments] { (void)run_explore(*arguments); });
}

}  // namespace palpate::cli
