#include "palpate/experiment/sweep.hpp"

#include <algorithm>

#include "palpate/control/controller_factory.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/experiment/touch_strategy.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/core/text_file.hpp"
#include "yaml_reader.hpp"

namespace palpate::experiment {

Sweep parse_sweep(const std::string& text, const std::filesystem::path& source) {
  const yaml::Reader r(source);
  const YAML::Node root = yaml::parse(text, source);
  if (!root || root.IsNull()) throw core::InputError(source, "empty sweep");
  r.check_map(root, "", {"scenes", "controllers", "strategies", "seeds", "duration_s", "budget_s"});
  Sweep sweep;
  sweep.file = source;
  const YAML::Node scenes = r.required(root, "", "scenes");
  if (!scenes.IsSequence() || scenes.size() == 0) r.fail(scenes, "key 'scenes': expected a non-empty list of scene files");
  for (const YAML::Node& scene : scenes) sweep.scenes.push_back(r.file(scene, "scenes"));
  if (const YAML::Node controllers = root["controllers"]) {
    if (!controllers.IsSequence()) r.fail(controllers, "key 'controllers': expected a list of controller names");
    for (const YAML::Node& controller : controllers) {
      const std::string name = r.text(controller, "controllers");
      if (!control::is_controller_name(name))
        r.fail(controller, "unknown controller '" + name + "' (known: " + control::controller_name_list() + ")");
      sweep.controllers.push_back(name);
    }
  }
  if (const YAML::Node strategies = root["strategies"]) {
    if (!strategies.IsSequence() || strategies.size() == 0)
      r.fail(strategies, "key 'strategies': expected a non-empty list of strategy names");
    for (const YAML::Node& strategy : strategies) {
      const std::string name = r.text(strategy, "strategies");
      if (const std::string problem = touch_strategy_problem(name); !problem.empty())
        r.fail(strategy, "key 'strategies': " + problem);
      sweep.strategies.push_back({name, r.line(strategy)});
    }
  }
  if (const YAML::Node seeds = root["seeds"]) {
    if (!seeds.IsSequence()) r.fail(seeds, "key 'seeds': expected a list of non-negative integers");
    for (const YAML::Node& seed : seeds) sweep.seeds.push_back(r.count(seed, "seeds"));
  }
  // Both are the runs' simulated duration, in the episode's range.
  const auto read_duration = [&](const char* key) -> std::optional<double> {
    const YAML::Node node = root[key];
    if (!node) return std::nullopt;
    const double duration_s = r.number(node, key);
    core::OptionNames written;
    written.add("EpisodeOptions::duration_s", key, source, r.line(node));
    written.translate([&] { sim::EpisodeOptions{.duration_s = duration_s}.validate(); });
    return duration_s;
  };
  sweep.duration_s = read_duration("duration_s");
  sweep.budget_s = read_duration("budget_s");
  return sweep;
}

Sweep load_sweep(const std::filesystem::path& file) {
  return parse_sweep(core::read_text_file(file, "sweep"), file);
}

std::vector<SweepRun> sweep_runs(const Sweep& sweep) {
  std::vector<SweepRun> runs;
  for (const std::filesystem::path& file : sweep.scenes) {
    const Scene scene = load_scene(file);
    const std::vector<std::string> controllers =
        sweep.controllers.empty() ? std::vector<std::string>{scene.controller} : sweep.controllers;
    const std::vector<std::uint64_t> seeds =
        sweep.seeds.empty() ? std::vector<std::uint64_t>{scene.seed} : sweep.seeds;
    // Without `strategies`, one pass with the scene's own (not passed on).
    std::vector<std::optional<Sweep::Strategy>> strategies;
    for (const Sweep::Strategy& strategy : sweep.strategies) strategies.emplace_back(strategy);
    if (strategies.empty()) strategies.emplace_back(std::nullopt);
    for (const std::optional<Sweep::Strategy>& strategy : strategies) {
      if (strategy && strategy->name != "fixed" && !(scene.exploration && scene.exploration->region))
        throw core::InputError(sweep.file, strategy->line,
                               "strategy '" + strategy->name + "' needs an exploration region, which " +
                                   file.string() + " has not");
    }
    for (const std::string& controller : controllers) {
      for (const std::optional<Sweep::Strategy>& strategy : strategies) {
        const std::string strategy_name =
            strategy ? strategy->name : (scene.exploration ? scene.exploration->strategy : std::string("fixed"));
        const bool planned = strategy_name != "fixed";
        // The seed changes none of what explore checks.
        ExploreSettings settings;
        settings.controller = controller;
        if (strategy) settings.strategy = strategy->name;
        if (planned) {
          settings.budget_s = sweep.budget_s;
        } else {
          settings.duration_s = sweep.duration_s;
        }
        check_explore(scene, settings);
        const std::string stem = file.stem().string() + "-" + controller + (strategy ? "-" + strategy->name : "");
        for (const std::uint64_t seed : seeds) {
          SweepRun run{file,
                       controller,
                       seed,
                       settings.strategy,
                       settings.duration_s,
                       settings.budget_s,
                       stem + "-seed" + std::to_string(seed)};
          if (std::any_of(runs.begin(), runs.end(), [&](const SweepRun& r) { return r.name == run.name; }))
            throw core::InputError(sweep.file, "two runs would be called '" + run.name +
                                                   "' (a scene, a strategy or a seed listed twice?)");
          runs.push_back(std::move(run));
        }
      }
    }
  }
  return runs;
}

}  // namespace palpate::experiment
