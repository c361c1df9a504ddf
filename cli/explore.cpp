// palpate explore: run a scene (robot, object, controller) and write its run
// directory: tactile.pcd/.ply, timeseries.csv, occupancy.bt, run.json.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "explore_command.hpp"
#include "palpate/control/controller_factory.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/sim/exploration.hpp"
#include "palpate/sim/scene.hpp"

namespace palpate::cli {
namespace {

/// The collision shapes of the hand's links (the palm and what hangs from
/// it), as the occupancy recorder sweeps them.
std::vector<reconstruct::LinkVolume> hand_volumes(const sim::RobotModel& robot) {
  std::vector<reconstruct::LinkVolume> volumes;
  const std::optional<int> palm = robot.find_link(sim::kPalmLink);
  for (int link = 0; link < robot.num_links(); ++link) {
    if (!palm || !sim::in_subtree(robot, link, *palm)) continue;
    for (const sim::CollisionShape& shape : robot.links[link].collisions) {
      reconstruct::LinkVolume volume;
      volume.link = link;
      volume.T_link_shape = shape.T_link_shape;
      if (const auto* box = std::get_if<sim::BoxGeometry>(&shape.geometry)) {
        volume.kind = reconstruct::LinkVolume::Kind::box;
        volume.size_m = box->size_m;
      } else if (const auto* cylinder = std::get_if<sim::CylinderGeometry>(&shape.geometry)) {
        volume.kind = reconstruct::LinkVolume::Kind::cylinder;
        volume.radius_m = cylinder->radius_m;
        volume.length_m = cylinder->length_m;
      } else if (const auto* sphere = std::get_if<sim::SphereGeometry>(&shape.geometry)) {
        volume.kind = reconstruct::LinkVolume::Kind::sphere;
        volume.radius_m = sphere->radius_m;
      } else {
        continue;  // a mesh link: not swept
      }
      volumes.push_back(volume);
    }
  }
  return volumes;
}

/// The live progress line on stderr: rewritten in place on a terminal, one
/// line every few seconds in a pipe or a CI log.
class ProgressLine final : public core::StepRecorder {
 public:
  explicit ProgressLine(double duration_s)
      : duration_s_(duration_s), terminal_(isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}

  void record(const core::StepRecord& step) override {
    const Clock::time_point now = Clock::now();
    if (now - last_ < (terminal_ ? std::chrono::milliseconds(200) : std::chrono::seconds(5))) return;
    last_ = now;
    print(step.t_s, static_cast<int>(step.contacts.size()), now);
  }
  void finish() override {
    if (terminal_) std::fputs("\n", stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  void print(double t_s, int contacts, Clock::time_point now) const {
    const double wall_s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "%s%7.2f / %.2f s  contacts %2d  real-time factor %.2f%s", terminal_ ? "\r" : "", t_s,
                 duration_s_, contacts, wall_s > 0 ? t_s / wall_s : 0.0, terminal_ ? "" : "\n");
    std::fflush(stderr);
  }
  double duration_s_;
  bool terminal_;
  Clock::time_point start_, last_;
};

}  // namespace

sim::ExploreResult run_explore(const ExploreArguments& arguments) {
  arguments.occupancy_options.validate();
  const sim::Scene scene = sim::load_scene(arguments.scene);
  sim::ExploreSettings settings;
  settings.controller = arguments.controller;
  settings.seed = arguments.seed;
  settings.duration_s = arguments.duration_s;
  const double duration_s = arguments.duration_s.value_or(scene.duration_s);
  settings.recorders.push_back([duration_s](const sim::RunDirectory&, const sim::RobotModel&) {
    return std::make_unique<ProgressLine>(duration_s);
  });
  if (arguments.occupancy) {
    settings.recorders.push_back([options = arguments.occupancy_options](const sim::RunDirectory& run,
                                                                         const sim::RobotModel& robot) {
      return std::make_unique<reconstruct::OccupancyRecorder>(hand_volumes(robot), run.file("occupancy.bt"), options);
    });
  }
  const sim::ExploreResult result = sim::explore(scene, arguments.out, settings);
  const sim::RunInfo& info = result.info;
  const core::ContactStatistics& s = info.summary;
  std::printf("run: %s (%s, controller %s, seed %llu)\n", result.run_dir.string().c_str(), info.status.c_str(),
              info.controller.c_str(), static_cast<unsigned long long>(info.seed));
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
  command->add_option("SCENE", arguments->scene, "Scene file (YAML), e.g. data/scenes/exp2-cup4.yaml")->required();
  std::string names;
  for (const std::string& name : control::controller_names()) names += (names.empty() ? "" : "|") + name;
  command->add_option("--controller", arguments->controller, "Controller instead of the scene's: " + names);
  command->add_option("--seed", arguments->seed, "Seed of the sensor noise instead of the scene's");
  command->add_option("--duration", arguments->duration_s, "Simulated duration instead of the scene's, s");
  command->add_option("--out", arguments->out, "Run directory to create (must not exist)")->required();
  command->add_flag("!--no-occupancy", arguments->occupancy, "Do not record the OctoMap occupancy (occupancy.bt)");
  command->add_option("--occupancy-resolution", arguments->occupancy_options.resolution_m,
                      "Voxel edge of occupancy.bt, m")
      ->capture_default_str();
  command->callback([arguments] { (void)run_explore(*arguments); });
}

}  // namespace palpate::cli
