#pragma once
// What `palpate explore` runs, for the commands that explore a scene
// themselves (`palpate demo`).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/experiment/exploration.hpp"

namespace palpate::cli {

struct ExploreArguments {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::optional<std::string> controller;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::optional<std::string> strategy;
  std::optional<double> budget_s;
  bool occupancy = true;
  reconstruct::OccupancyOptions occupancy_options;
};

/// Runs the scene into `arguments.out` with the live progress line and,
/// unless disabled, the occupancy recorder; prints the run's summary.
experiment::ExploreResult run_explore(const ExploreArguments& arguments);

}  // namespace palpate::cli
