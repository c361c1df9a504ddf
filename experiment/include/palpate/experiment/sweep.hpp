#pragma once
// An experiment sweep (data/sweeps/*.yaml): every scene with every
// controller, every strategy and every seed, each run into its own run
// directory.
//
//   scenes: [exp2-cup1.yaml, …]   required; files relative to the sweep file
//   controllers: [active, …]      optional; default: each scene's own
//   strategies: [fixed, random]   optional; default: each scene's own; names of
//                                   touch_strategy_names() that can run
//   seeds: [1, 2, …]              optional; default: each scene's own
//   duration_s: 30                optional; the `fixed` runs' duration, s;
//                                   default: each scene's own
//   budget_s: 120                 optional; the planned runs' (any strategy but
//                                   `fixed`) budget, s; default: each scene's own
//
// A `fixed` run tracks the scene's references for its duration; a planned
// run needs the scene's exploration.region and ignores its references.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace palpate::experiment {

struct Sweep {
  std::filesystem::path file;
  std::vector<std::filesystem::path> scenes;
  std::vector<std::string> controllers;
  /// Each with its line in the file (for the errors of sweep_runs).
  struct Strategy {
    std::string name;
    int line = 0;
  };
  std::vector<Strategy> strategies;
  std::vector<std::uint64_t> seeds;
  std::optional<double> duration_s;
  std::optional<double> budget_s;
};

/// One run of a sweep.
struct SweepRun {
  std::filesystem::path scene;
  std::string controller;
  std::uint64_t seed = 0;
  /// Set when the sweep names strategies (else the scene's own is run).
  std::optional<std::string> strategy;
  /// Sweep::duration_s for a `fixed` run, Sweep::budget_s for a planned one
  /// (at most one of them is set).
  std::optional<double> duration_s;
  std::optional<double> budget_s;
  /// "<scene file stem>-<controller>-seed<N>", the run directory's name, or
  /// "<scene file stem>-<controller>-<strategy>-seed<N>" when the sweep names
  /// strategies.
  std::string name;
};

/// Throws core::InputError naming `source` and the line on malformed YAML,
/// an unknown key, a missing or empty `scenes`, a value of the wrong type, a
/// controller that is not one of control::controller_names(), a strategy
/// that cannot run (touch_strategy_problem: one it does not know), or a
/// duration or budget out of (0, 1800] s.
[[nodiscard]] Sweep parse_sweep(const std::string& yaml, const std::filesystem::path& source);
[[nodiscard]] Sweep load_sweep(const std::filesystem::path& file);

/// The runs, scene by scene, then controller, then strategy, then seed.
/// Loads every scene (for its default controller, strategy and seed) and
/// checks every run as explore() would before it writes (check_explore);
/// their errors propagate. A planned strategy on a scene without an
/// exploration region is an error naming the sweep file and the strategy's
/// line, as are two runs with the same name (naming the sweep).
[[nodiscard]] std::vector<SweepRun> sweep_runs(const Sweep& sweep);

}  // namespace palpate::experiment
