#pragma once
// palpate view: one self-contained HTML page (three.js inlined, nothing
// fetched) that replays a run: the object semi-transparent, the
// reconstruction when given, the tactile cloud growing with time (coloured by
// time or force), the hand's links moving with a time slider, the current
// step's contacts, and the occupied voxels. experiment/viewer/ holds the page
// and its script; the URL's hash sets its state (viewer.js).

#include <filesystem>
#include <optional>
#include <string>

namespace palpate::experiment {

struct ViewOptions {
  /// A reconstruction to show (palpate reconstruct's mesh, in the run's world
  /// frame), when set.
  std::optional<std::filesystem::path> mesh;
};

/// The page of the run in `run_dir`, from its run.json, tactile.ply,
/// links.json and trajectory.csv (runs from before them show no hand),
/// occupancy.bt (when there) and the object's mesh named by run.json, placed
/// where run.json says it was. Throws core::InputError naming the file when
/// run_dir is not a run directory or a file it needs is missing or malformed.
[[nodiscard]] std::string run_view_html(const std::filesystem::path& run_dir, const ViewOptions& options);

/// Checks `out` (core::check_output_file), reads everything, then writes the
/// page to `out` atomically; returns its size in bytes.
std::uintmax_t write_run_view(const std::filesystem::path& run_dir, const ViewOptions& options,
                              const std::filesystem::path& out);

}  // namespace palpate::experiment
