#pragma once
// The directory one run writes (DESIGN "Files a run writes"): tactile.pcd,
// tactile.ply, timeseries.csv (written by the recorders' finish()), run.json
// (written by commit()), and whatever other recorders add.
//
// All-or-nothing: files are written into a temporary sibling directory
// "DIR.tmp-<pid>-<n>", and commit() writes run.json last and then renames the
// directory to DIR. A run that throws before commit() (bad input, I/O error,
// a crash) leaves no DIR, and the destructor removes the temporary directory.
// A run that diverged is committed all the same, with status "diverged" and
// the error in run.json, because what it recorded up to then is valid.

#include <cstdint>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <string_view>

#include "palpate/core/time_series_recorder.hpp"

namespace palpate::sim {

struct RunInfo {
  /// The scene file (or the source name of a scene built in code), made
  /// absolute by explore.
  std::string scene;
  std::string controller;
  std::uint64_t seed = 0;
  /// The object explored: its mesh file (absolute) and its pose in the world
  /// (an exported cloud is in world coordinates; this maps it onto the mesh).
  std::string object_mesh;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  /// "completed" or "diverged".
  std::string status = "completed";
  /// The divergence message when status is "diverged", else empty.
  std::string error;
  /// Wall-clock and simulated duration of the episode, s.
  double wall_s = 0.0;
  double sim_s = 0.0;
  /// Over the steps with at least one contact (contact_statistics of the time series).
  core::ContactStatistics summary;
};

class RunDirectory {
 public:
  /// Creates the temporary directory beside `dir`. Throws core::InputError
  /// when `dir` already exists or its parent directory does not.
  explicit RunDirectory(std::filesystem::path dir);
  /// Removes the temporary directory unless commit() succeeded.
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  /// Where a file called `name` goes before commit (inside the temporary directory).
  [[nodiscard]] std::filesystem::path file(std::string_view name) const;

  /// Writes run.json (info plus the versions of palpate, Bullet and Eigen, real_time_factor =
  /// sim_s / wall_s and peak_rss_mb of this process) and renames the
  /// temporary directory to the final one. Call once, after the recorders' finish().
  void commit(const RunInfo& info);

  [[nodiscard]] const std::filesystem::path& final_path() const { return dir_; }
  [[nodiscard]] const std::filesystem::path& temporary_path() const { return tmp_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

/// This process's peak resident set size so far, MB (getrusage).
[[nodiscard]] double peak_rss_mb();

}  // namespace palpate::sim
