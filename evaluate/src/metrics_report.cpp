#include "palpate/evaluate/metrics_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "object_pose_json.hpp"

namespace palpate::evaluate {
namespace {

using Json = nlohmann::ordered_json;

/// A distance as a JSON key: at least 3 decimals ("0.002", "0.010"), more
/// when needed to read back as the same value ("0.0025").
std::string distance_key(double value_m) {
  char buffer[32];
  for (int decimals = 3; decimals < 17; ++decimals) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value_m);
    if (std::abs(std::strtod(buffer, nullptr) - value_m) <= 1e-12 * std::abs(value_m)) break;
  }
  return buffer;
}

/// Millimetres with 2 decimals, for the terminal.
std::string mm(double value_m) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f mm", value_m * 1000.0);
  return buffer;
}

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", fraction * 100.0);
  return buffer;
}

Json summary_json(const DistanceSummary& summary) {
  return Json{{"mean", summary.mean_m},
              {"median", summary.median_m},
              {"p95", summary.p95_m},
              {"max", summary.max_m},
              {"count", summary.count}};
}

/// The F-score at the reported τ closest to `tau_m` (--tau is always reported).
const FScore& fscore_near(const MeshComparison& comparison, double tau_m) {
  return *std::min_element(comparison.fscores.begin(), comparison.fscores.end(),
                           [tau_m](const FScore& a, const FScore& b) {
                             return std::abs(a.tau_m - tau_m) < std::abs(b.tau_m - tau_m);
                           });
}

}  // namespace

std::string MetricsReport::to_json() const {
  Json json;
  json["units"] = "m";
  json["inputs"] = Json{{"gt", inputs.ground_truth_file.string()},
                        {"object", inputs.object_name},
                        {"region", inputs.region},
                        {"region_area_m2", inputs.region_area_m2},
                        {"region_faces", inputs.region_faces},
                        {"object_area_m2", inputs.object_area_m2},
                        {"cloud", inputs.cloud_file.string()},
                        {"cloud_samples", inputs.cloud_samples},
                        {"mesh", inputs.reconstruction_file.empty() ? Json(nullptr)
                                                                     : Json(inputs.reconstruction_file.string())},
                        {"samples", inputs.surface_samples},
                        {"seed", inputs.seed},
                        {"delta", inputs.delta_m},
                        {"tau", inputs.tau_m},
                        {"object_pose", object_pose_json<Json>(inputs.object_pose)}};
  Json measured_against_region = Json::array({"coverage", "coverage_over_time"});
  if (mesh_comparison) {
    for (const char* key : {"chamfer", "hausdorff", "normal_consistency", "fscore"}) {
      measured_against_region.push_back(key);
    }
  }
  json["region"] = Json{{"name", inputs.region},
                        {"area_m2", inputs.region_area_m2},
                        {"measured_against_region", measured_against_region},
                        {"measured_against_whole_object", Json::array({"accuracy"})}};

  Json coverage_json = Json::object();
  for (const auto& [delta, value] : coverage.by_delta) coverage_json[distance_key(delta)] = value;
  json["coverage"] = coverage_json;
  Json curve = Json::array();
  for (const CoverageAtTime& point : coverage.over_time) curve.push_back({{"t", point.t_s}, {"coverage", point.coverage}});
  json["coverage_over_time"] = curve;
  json["coverage_over_time_delta"] = coverage.curve_delta_m;
  json["accuracy"] = summary_json(accuracy);

  if (mesh_comparison) {
    const MeshComparison& comparison = *mesh_comparison;
    json["chamfer"] = comparison.chamfer_m;
    json["hausdorff"] = comparison.hausdorff_m;
    json["normal_consistency"] = comparison.normal_consistency;
    Json fscore = Json::object();
    for (const FScore& score : comparison.fscores) {
      fscore[distance_key(score.tau_m)] = {{"precision", score.precision}, {"recall", score.recall}, {"f", score.f}};
    }
    json["fscore"] = fscore;
    json["reconstruction_to_gt"] = summary_json(comparison.reconstruction_to_truth);
    json["gt_to_reconstruction"] = summary_json(comparison.truth_to_reconstruction);
  }
  return json.dump(2);
}

std::string MetricsReport::brief() const {
  std::ostringstream text;
  if (const auto placement = describe_placement(inputs.object_pose)) text << *placement << "\n";
  text << "region '" << inputs.region << "' of " << inputs.object_name << ": " << inputs.region_area_m2 * 1e4
       << " cm², " << inputs.surface_samples << " samples; cloud: " << inputs.cloud_samples << " samples\n";
  text << "coverage:";
  for (const auto& [delta, value] : coverage.by_delta) text << " " << percent(value) << " @" << mm(delta);
  text << "\naccuracy (whole object): mean " << mm(accuracy.mean_m) << ", median " << mm(accuracy.median_m)
       << ", p95 " << mm(accuracy.p95_m) << ", max " << mm(accuracy.max_m) << "\n";
  if (mesh_comparison) {
    const MeshComparison& comparison = *mesh_comparison;
    text << "mesh: chamfer " << mm(comparison.chamfer_m) << ", hausdorff " << mm(comparison.hausdorff_m)
         << ", normal consistency " << comparison.normal_consistency << "\n";
    const FScore& at_delta = fscore_near(comparison, inputs.tau_m);
    text << "F-score @" << mm(at_delta.tau_m) << ": " << at_delta.f << " (precision " << at_delta.precision
         << ", recall " << at_delta.recall << ")\n";
  }
  return text.str();
}

}  // namespace palpate::evaluate
