#pragma once
// An experiment sweep (data/sweeps/*.yaml): every scene with every
// controller and every seed, each run into its own run directory.
//
//   scenes: [exp2-cup1.yaml, …]   required; files relative to the sweep file
//   controllers: [active, …]      optional; default: each scene's own
//   seeds: [1, 2, …]              optional; default: each scene's own
//   duration_s: 30                optional; default: each scene's own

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
  std::vector<std::uint64_t> seeds;
  std::optional<double> duration_s;
};

/// One run of a sweep.
struct SweepRun {
  std::filesystem::path scene;
  std::string controller;
  std::uint64_t seed = 0;
  std::optional<double> duration_s;
  /// "<scene file stem>-<controller>-seed<N>", the run directory's name.
  std::string name;
};

/// Throws core::InputError naming `source` and the line on malformed YAML,
/// an unknown key, a missing or empty `scenes`, a value of the wrong type, a
/// controller that is not one of control::controller_names(), or a
/// non-positive duration.
[[nodiscard]] Sweep parse_sweep(const std::string& yaml, const std::filesystem::path& source);
[[nodiscard]] Sweep load_sweep(const std::filesystem::path& file);

/// The runs, scene by scene, then controller, then seed. Loads every scene
/// (for its default controller and seed) and checks every run as explore()
/// would before it writes (check_explore); their errors propagate. Two runs
/// with the same name are an error naming the sweep.
[[nodiscard]] std::vector<SweepRun> sweep_runs(const Sweep& sweep);

}  // namespace palpate::experiment
