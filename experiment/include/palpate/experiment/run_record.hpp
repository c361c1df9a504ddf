#pragma once
// run.json, the record of one run of palpate explore: what was run (scene,
// controller, seed, the object and where it was placed), how it ended, how
// long it took and its contact statistics. One type, one writer, one reader;
// docs/ARCHITECTURE.md lists its keys.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/evaluate/run_object_pose.hpp"
#include "palpate/sim/versions.hpp"

namespace palpate::experiment {

/// A force-guard event of the run (control::ArmEvent, with the link's name).
struct RunEvent {
  double t_s = 0.0;
  /// "yield" (a contact above the soft limit: the palm's target gives way)
  /// or "retreat" (above the hard limit: the reference is abandoned).
  std::string kind;
  std::string link;
  double force_N = 0.0;

  bool operator==(const RunEvent&) const = default;
};

/// An approach a touch planner drew (touch_planner.hpp).
struct RunApproach {
  /// When it was drawn, s.
  double t_s = 0.0;
  /// The palm's frame at the approach's entry (world); run.json writes its xyz and rpy.
  Eigen::Isometry3d T_world_palm = Eigen::Isometry3d::Identity();
  /// null in run.json when the planner gives none (random).
  std::optional<double> score;
  /// "touched", "no_contact", "unreachable" or "unfinished".
  std::string outcome;
  /// "touch" (come down onto the surface, press, stroke), "plunge" (come
  /// down with the hand narrowed into an opening, open, rise) or "side" (come
  /// level with the palm's face onto a side, press, stroke up): touch_planner.hpp.
  std::string kind = "touch";
};

struct RunRecord {
  /// The scene file (or the source name of a scene built in code), absolute.
  std::string scene;
  std::string controller;
  /// The exploration strategy (touch_strategy.hpp); optional in run.json
  /// (records before it: "fixed").
  std::string strategy = "fixed";
  std::uint64_t seed = 0;
  /// The object explored: its mesh file (absolute; empty in a record that
  /// names none) and its pose in the world (an exported cloud is in world
  /// coordinates; this maps it onto the mesh).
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
  /// The arm's force-guard events, in time order (optional in run.json:
  /// records before the guard have none).
  std::vector<RunEvent> events;
  /// Every approach the planner drew, in order (optional in run.json; none with "fixed").
  std::vector<RunApproach> approaches;
  /// Written by write_run_record (sim_s / wall_s, this process's peak RSS,
  /// the versions of palpate, Bullet and Eigen); filled in by read_run_record.
  double real_time_factor = 0.0;
  double peak_rss_mb = 0.0;
  sim::LibraryVersions versions;
};

/// Writes `record` to `file` (atomically) as run.json, with real_time_factor,
/// peak_rss_mb and versions computed here (the record's own are ignored).
void write_run_record(const std::filesystem::path& file, const RunRecord& record);

/// Reads a run.json. Throws core::InputError naming the file when it cannot
/// be opened, is not JSON, or lacks a key or has one of the wrong type (the
/// object block is optional: records before it had none).
[[nodiscard]] RunRecord read_run_record(const std::filesystem::path& file);

/// The object pose of the run.json beside `run_file` (a file of a run
/// directory: tactile.pcd, occupancy.bt, ...); absent when there is no
/// run.json there, or it has no object block or names no mesh. Throws what
/// read_run_record throws for a record with an object block.
[[nodiscard]] std::optional<evaluate::RunObjectPose> read_run_object_pose(const std::filesystem::path& run_file);

/// This process's peak resident set size so far, MB (getrusage).
[[nodiscard]] double peak_rss_mb();

}  // namespace palpate::experiment
