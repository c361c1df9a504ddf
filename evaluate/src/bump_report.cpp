#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "object_pose_json.hpp"
#include "palpate/evaluate/bump.hpp"

namespace palpate::evaluate {
namespace {

nlohmann::json vector_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

template <typename T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json options_json(const BumpOptions& o) {
  return {{"plane_distance_threshold_m", o.plane_distance_threshold_m},
          {"plane_band_per_noise", o.plane_band_per_noise},
          {"ransac_max_iterations", o.ransac_max_iterations},
          {"min_rise_m", o.min_rise_m},
          {"rise_per_noise", o.rise_per_noise},
          {"rise_cell_m", o.rise_cell_m},
          {"cluster_tolerance_m", o.cluster_tolerance_m},
          {"min_cluster_size", o.min_cluster_size},
          {"max_footprint_m", o.max_footprint_m},
          {"fit_margin_m", o.fit_margin_m},
          {"time_step_s", o.time_step_s},
          {"settle_center_tolerance_m", o.settle_center_tolerance_m},
          {"settle_height_tolerance_m", o.settle_height_tolerance_m}};
}

}  // namespace

std::string BumpReport::to_json() const {
  const BumpReport& report = *this;
  const BumpEstimate& e = report.estimate;
  nlohmann::json j;
  j["detected"] = e.detected;
  j["center"] = e.detected ? vector_json(e.center) : nlohmann::json(nullptr);
  j["height"] = e.detected ? nlohmann::json(e.height_m) : nlohmann::json(nullptr);
  j["radius"] = e.detected ? nlohmann::json(e.radius_m) : nlohmann::json(nullptr);
  j["observed_rise"] = e.detected ? nlohmann::json(e.observed_rise_m) : nlohmann::json(nullptr);
  j["bump_samples"] = e.bump_samples;
  j["first_detected_t"] = optional_json(report.first_detected_t_s);
  j["false_bumps"] = e.false_bumps;
  j["noise_sigma"] = e.plane.noise_sigma_m;
  j["thresholds"] = {{"plane_band", e.plane.band_m},
                     {"lone_sample_rise", e.lone_sample_rise_m},
                     {"min_rise", report.options.min_rise_m},
                     {"rise_per_noise", report.options.rise_per_noise},
                     {"rise_cell", report.options.rise_cell_m}};
  j["plane"] = {{"normal", vector_json(e.plane.normal)}, {"offset", e.plane.offset_m}, {"inliers", e.plane.inliers}};
  j["num_samples"] = report.num_samples;
  j["options"] = options_json(report.options);
  if (report.truth) {
    const BumpTruthComparison& t = *report.truth;
    j["truth"] = {{"center", vector_json(t.truth.center)},
                  {"plane_normal", vector_json(t.truth.plane_normal)},
                  {"radius", t.truth.radius_m},
                  {"height", t.truth.height_m}};
    j["center_error"] = optional_json(t.center_error_m);
    j["height_error"] = optional_json(t.height_error_m);
    j["hit"] = t.hit;
    j["object_pose"] = object_pose_json<nlohmann::json>(report.object_pose);
  }
  return j.dump(2);
}

std::string BumpReport::brief() const {
  const BumpReport& report = *this;
  const BumpEstimate& e = report.estimate;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "plane: " << e.plane.inliers << " of " << report.num_samples << " samples within " << e.plane.band_m * 1e3
      << " mm, noise sigma " << std::setprecision(3) << e.plane.noise_sigma_m * 1e3 << " mm\n"
      << std::setprecision(1);
  out << "raised: above " << report.options.min_rise_m * 1e3 << " mm, in " << report.options.rise_cell_m * 1e3
      << " mm cells rising " << std::defaultfloat << report.options.rise_per_noise << std::fixed
      << " sigma / sqrt(n) (a lone sample: above " << e.lone_sample_rise_m * 1e3 << " mm)\n";
  if (!e.detected) {
    out << "bump: not detected" << (report.truth ? " (truth: miss)" : "") << "\n";
    return out.str();
  }
  out << "bump: center (" << e.center.x() * 1e3 << ", " << e.center.y() * 1e3 << ", " << e.center.z() * 1e3
      << ") mm, height " << e.height_m * 1e3 << " mm, radius " << e.radius_m * 1e3 << " mm, " << e.bump_samples
      << " samples";
  if (report.first_detected_t_s)
    out << ", settled at t = " << std::setprecision(2) << *report.first_detected_t_s << " s";
  out << "\n" << std::setprecision(1);
  out << "false bumps: " << e.false_bumps << "\n";
  if (const auto placement = describe_placement(report.object_pose); report.truth && placement)
    out << *placement << "\n";
  if (report.truth && report.truth->center_error_m) {
    out << "truth: center error " << *report.truth->center_error_m * 1e3 << " mm, height error " << std::showpos
        << *report.truth->height_error_m * 1e3 << std::noshowpos << " mm, " << (report.truth->hit ? "hit" : "miss")
        << "\n";
  }
  return out.str();
}

}  // namespace palpate::evaluate
