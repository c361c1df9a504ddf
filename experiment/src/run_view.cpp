#include "palpate/experiment/run_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/experiment/link_trajectory.hpp"
#include "palpate/experiment/run_record.hpp"
#include "palpate/reconstruct/occupied_voxels.hpp"
#include "html_text.hpp"
#include "number_text.hpp"
#include "viewer_assets.hpp"

namespace palpate::experiment {
namespace {

/// The colour scale of force ends at this quantile of the samples' forces, so
/// that a few strikes do not wash the rest out (the colour bar says "+").
constexpr double kForceScaleQuantile = 0.99;

/// Base64 of the bytes of `values` (little-endian on every machine palpate
/// builds for, which is what the page's typed arrays read).
template <class T>
std::string base64(const std::vector<T>& values) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  const std::size_t size = values.size() * sizeof(T);
  std::string text;
  text.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t chunk = (std::uint32_t{bytes[i]} << 16) | (i + 1 < size ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                                (i + 2 < size ? std::uint32_t{bytes[i + 2]} : 0);
    text += kAlphabet[(chunk >> 18) & 63];
    text += kAlphabet[(chunk >> 12) & 63];
    text += i + 1 < size ? kAlphabet[(chunk >> 6) & 63] : '=';
    text += i + 2 < size ? kAlphabet[chunk & 63] : '=';
  }
  return text;
}

nlohmann::json mesh_json(const core::TriangleMesh& mesh, const Eigen::Isometry3d& T_world_mesh) {
  std::vector<float> positions;
  positions.reserve(static_cast<std::size_t>(mesh.vertices.rows()) * 3);
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    const Eigen::Vector3d p_world = T_world_mesh * Eigen::Vector3d(mesh.vertices.row(i).transpose());
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p_world[k]));
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<std::size_t>(mesh.faces.rows()) * 3);
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(mesh.faces(f, k)));
  return {{"positions", base64(positions)}, {"indices", base64(indices)}};
}

nlohmann::json cloud_json(core::TactileCloud cloud) {
  // The page draws the samples up to the replay's time: in time order.
  std::stable_sort(cloud.samples.begin(), cloud.samples.end(),
                   [](const core::TactileSample& a, const core::TactileSample& b) { return a.t_s < b.t_s; });
  std::vector<float> positions, force, t;
  std::vector<std::int32_t> link;
  for (const core::TactileSample& sample : cloud.samples) {
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(sample.position[k]));
    force.push_back(static_cast<float>(sample.force_N));
    t.push_back(static_cast<float>(sample.t_s));
    link.push_back(sample.link);
  }
  std::vector<float> sorted_force = force;
  double force_scale_N = 0.0;
  if (!sorted_force.empty()) {
    const auto at = sorted_force.begin() +
                    static_cast<std::ptrdiff_t>(kForceScaleQuantile * static_cast<double>(sorted_force.size() - 1));
    std::nth_element(sorted_force.begin(), at, sorted_force.end());
    force_scale_N = *at;
  }
  return {{"count", cloud.samples.size()}, {"positions", base64(positions)}, {"force", base64(force)},
          {"t", base64(t)},           {"link", base64(link)},           {"force_scale_N", force_scale_N}};
}

nlohmann::json links_json(const LinkTrajectory& trajectory) {
  nlohmann::json links = nlohmann::json::array();
  for (const TrajectoryLink& link : trajectory.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const geometry::LinkPrimitive& primitive : link.shapes) {
      nlohmann::json shape;
      std::visit(
          [&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, geometry::Box>) {
              shape = {{"type", "box"}, {"size_m", {s.size_m.x(), s.size_m.y(), s.size_m.z()}}};
            } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
              shape = {{"type", "cylinder"}, {"radius_m", s.radius_m}, {"length_m", s.length_m}};
            } else {
              shape = {{"type", "sphere"}, {"radius_m", s.radius_m}};
            }
          },
          primitive.shape);
      const Eigen::Vector3d xyz = primitive.T_link_shape.translation();
      const Eigen::Quaterniond q(primitive.T_link_shape.rotation());
      shape["xyz"] = {xyz.x(), xyz.y(), xyz.z()};
      shape["quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
      shapes.push_back(shape);
    }
    links.push_back({{"name", link.name}, {"tactile", link.tactile}, {"shapes", shapes}});
  }
  return links;
}

nlohmann::json frames_json(const LinkTrajectory& trajectory) {
  std::vector<float> t(trajectory.t_s.begin(), trajectory.t_s.end());
  std::vector<float> poses;
  poses.reserve(trajectory.T_world_body.size() * 7);
  for (const Eigen::Isometry3d& T : trajectory.T_world_body) {
    const Eigen::Quaterniond q(T.rotation());
    for (const double value : {T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(), q.w()})
      poses.push_back(static_cast<float>(value));
  }
  return {{"count", trajectory.frames()}, {"t", base64(t)}, {"poses", base64(poses)}};
}

nlohmann::json voxels_json(const std::vector<reconstruct::OccupiedVoxel>& voxels) {
  std::vector<float> centers, sizes;
  for (const reconstruct::OccupiedVoxel& voxel : voxels) {
    for (int k = 0; k < 3; ++k) centers.push_back(static_cast<float>(voxel.center_m[k]));
    sizes.push_back(static_cast<float>(voxel.size_m));
  }
  return {{"count", voxels.size()}, {"centers", base64(centers)}, {"sizes", base64(sizes)}};
}

/// viewer.html with each @NAME@ replaced by its text (markers are looked for
/// in the page only, not in what replaces them).
std::string filled_page(const std::map<std::string, std::string_view>& fills) {
  const std::string_view page = viewer_assets::kPage;
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find('@', at);
    const std::size_t close = open == std::string_view::npos ? open : page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    const auto fill = fills.find(std::string(page.substr(open + 1, close - open - 1)));
    if (fill == fills.end()) {
      out.append(page.substr(at, open + 1 - at));
      at = open + 1;
      continue;
    }
    out.append(page.substr(at, open - at));
    out.append(fill->second);
    at = close + 1;
  }
  out.append(page.substr(at));
  return out;
}

}  // namespace

std::string run_view_html(const std::filesystem::path& run_dir, const ViewOptions& options) {
  if (!std::filesystem::is_directory(run_dir)) throw core::InputError(run_dir, "not a run directory");
  const RunRecord record = read_run_record(run_dir / "run.json");
  nlohmann::json data;
  const std::string scene = std::filesystem::path(record.scene).stem().string();
  const core::TactileCloud cloud = core::read_cloud(run_dir / "tactile.ply");
  data["run"] = {{"title", scene + ", " + record.controller + ", seed " + std::to_string(record.seed)},
                 {"details", record.status + ", " + fixed(record.sim_s, 2) + " s simulated, " +
                                 std::to_string(cloud.size()) + " tactile samples; contacts " +
                                 fixed(record.summary.contacts.mean, 2) + " ± " + fixed(record.summary.contacts.std, 2) +
                                 ", max force " + fixed(record.summary.max_force_N.mean, 2) + " ± " +
                                 fixed(record.summary.max_force_N.std, 2) + " N"},
                 {"sim_s", record.sim_s}};
  data["object"] = record.object_mesh.empty() ? nlohmann::json()
                                              : mesh_json(core::read_mesh(record.object_mesh), record.T_world_object);
  data["reconstruction"] =
      options.mesh ? mesh_json(core::read_mesh(*options.mesh), Eigen::Isometry3d::Identity()) : nlohmann::json();
  data["cloud"] = cloud_json(cloud);
  if (has_link_trajectory(run_dir)) {
    const LinkTrajectory trajectory = read_link_trajectory(run_dir);
    data["links"] = links_json(trajectory);
    data["frames"] = frames_json(trajectory);
  } else {
    data["links"] = nlohmann::json::array();
    data["frames"] = nlohmann::json();
  }
  const std::filesystem::path occupancy = run_dir / "occupancy.bt";
  data["voxels"] =
      std::filesystem::exists(occupancy) ? voxels_json(reconstruct::read_occupied_voxels(occupancy)) : nlohmann::json();

  const std::string dumped = data.dump();
  // "</" would end the script block early; "<\/" is the same JSON string.
  std::string json;
  json.reserve(dumped.size());
  for (std::size_t i = 0; i < dumped.size(); ++i) {
    json += dumped[i];
    if (dumped[i] == '<' && i + 1 < dumped.size() && dumped[i + 1] == '/') json += '\\';
  }
  const std::string title = html_text("palpate view: " + scene + ", " + record.controller + ", seed " +
                                      std::to_string(record.seed));
  return filled_page({{"TITLE", title},
                      {"STYLE", viewer_assets::kStyle},
                      {"THREE", viewer_assets::kThreeScript},
                      {"ORBIT_CONTROLS", viewer_assets::kOrbitControlsScript},
                      {"DATA", json},
                      {"VIEWER", viewer_assets::kViewerScript}});
}

std::uintmax_t write_run_view(const std::filesystem::path& run_dir, const ViewOptions& options,
                              const std::filesystem::path& out) {
  core::check_output_file(out);
  const std::string page = run_view_html(run_dir, options);
  core::write_file_atomically(out, [&](std::ostream& stream) { stream.write(page.data(), static_cast<std::streamsize>(page.size())); });
  return page.size();
}

}  // namespace palpate::experiment
