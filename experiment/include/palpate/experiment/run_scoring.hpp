#pragma once
// A run directory of palpate explore scored as a researcher scores one: its
// cloud's coverage and accuracy against the object it explored (metrics.json)
// and, for an object with a bump, the bump's localization (bump.json).

#include <filesystem>
#include <optional>
#include <string>

#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/bump.hpp"
#include "palpate/evaluate/metrics_report.hpp"

namespace palpate::experiment {

struct RunScores {
  /// The object's metadata YAML and the region scored.
  std::filesystem::path ground_truth;
  std::string region;
  evaluate::MetricsReport metrics;
  /// For an object with a bump block.
  std::optional<evaluate::BumpReport> bump;
};

/// The region score_run scores `truth` on: the object's own region, any but
/// `exposed` (the cups' `inside`, the table's `top`; the first in name order
/// if it has several), else `exposed` (its surface without the faces it
/// stands on), else `all` (an object without regions, a bare mesh).
[[nodiscard]] std::string scored_region(const core::GroundTruthObject& truth);

/// Scores RUN (its run.json and tactile.pcd) against the metadata YAML beside
/// its object's mesh (MESH with the extension .yaml, as data/objects/ holds
/// them), on scored_region of that object, and writes RUN/metrics.json
/// and, for an object with a bump, RUN/bump.json (atomically). Absent, with
/// nothing written and the reason in `why_not`, when run.json names no
/// object, no YAML is beside its mesh, or the run sensed no contact. Throws
/// core::InputError naming the file for a malformed run.json, ground truth or
/// cloud.
[[nodiscard]] std::optional<RunScores> score_run(const std::filesystem::path& run_dir, std::string* why_not = nullptr);

}  // namespace palpate::experiment
