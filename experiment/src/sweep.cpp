#include "palpate/experiment/sweep.hpp"

#include <algorithm>

#include "palpate/control/controller_factory.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/experiment/exploration.hpp"
#include "palpate/experiment/scene.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/core/text_file.hpp"
#include "yaml_reader.hpp"

namespace palpate::experiment {

Sweep parse_sweep(const std::string& text, const std::filesystem::path& source) {
  const yaml::Reader r(source);
  const YAML::Node root = yaml::parse(text, source);
  if (!root || root.IsNull()) throw core::InputError(source, "empty sweep");
  r.check_map(root, "", {"scenes", "controllers", "seeds", "duration_s"});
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
  if (const YAML::Node seeds = root["seeds"]) {
    if (!seeds.IsSequence()) r.fail(seeds, "key 'seeds': expected a list of non-negative integers");
    for (const YAML::Node& seed : seeds) sweep.seeds.push_back(r.count(seed, "seeds"));
  }
  if (const YAML::Node duration = root["duration_s"]) {
    sweep.duration_s = r.number(duration, "duration_s");
    core::OptionNames written;
    written.add("EpisodeOptions::duration_s", "duration_s", source, r.line(duration));
    written.translate([&] { sim::EpisodeOptions{.duration_s = *sweep.duration_s}.validate(); });
  }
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
    for (const std::string& controller : controllers) {
      // The seed changes none of what explore checks.
      ExploreSettings settings;
      settings.controller = controller;
      settings.duration_s = sweep.duration_s;
      check_explore(scene, settings);
      for (const std::uint64_t seed : seeds) {
        SweepRun run{file, controller, seed, sweep.duration_s,
                     file.stem().string() + "-" + controller + "-seed" + std::to_string(seed)};
        if (std::any_of(runs.begin(), runs.end(), [&](const SweepRun& r) { return r.name == run.name; }))
          throw core::InputError(sweep.file, "two runs would be called '" + run.name + "' (a scene or a seed listed twice?)");
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

}  // namespace palpate::experiment
