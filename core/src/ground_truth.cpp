#include "palpate/core/ground_truth.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <system_error>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/text_file.hpp"
#include "palpate/core/yaml_keys.hpp"
#include "palpate/core/mesh_io.hpp"

namespace palpate::core {
namespace {

namespace fs = std::filesystem;
using core::InputError;

/// Reads one metadata YAML; every failure names the file, the 1-based line and
/// the dotted key path (e.g. "regions.inside.mesh").
class MetadataParser {
 public:
  explicit MetadataParser(fs::path yaml_path) : yaml_path_(std::move(yaml_path)) {}

  GroundTruthObject parse() const {
    const std::string text = read_text_file(yaml_path_, "object metadata");
    check_unique_yaml_keys(text, yaml_path_);
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw InputError(yaml_path_, e.mark.line + 1, "malformed YAML: " + e.msg);
    }
    if (!root.IsMap()) throw InputError(yaml_path_, 1, "expected a mapping of keys (name, units, mesh, ...)");

    check_keys(root, "", {"name", "description", "units", "mesh", "frame", "regions", "bump"});
    const YAML::Node units = require(root, "", "units");
    if (as_string(units, "units") != "m") fail(units, "units", "only metres are accepted (units: m)");

    GroundTruthObject object;
    object.source = yaml_path_;
    object.name = as_string(require(root, "", "name"), "name");
    if (root["description"]) as_string(root["description"], "description");
    if (root["frame"]) as_string(root["frame"], "frame");
    object.mesh = load_mesh(require(root, "", "mesh"), "mesh");

    if (const YAML::Node regions = root["regions"]) {
      if (!regions.IsMap()) fail(regions, "regions", "expected a mapping of region names");
      for (const auto& entry : regions) {
        const std::string name = as_string(entry.first, "regions");
        const std::string key = "regions." + name;
        if (name == kWholeMeshRegion) fail(entry.first, key, "the name 'all' is reserved for the whole mesh");
        const YAML::Node region = entry.second;
        if (!region.IsMap()) fail(region, key, "expected a mapping with keys mesh, description");
        check_keys(region, key + ".", {"mesh", "description"});
        if (region["description"]) as_string(region["description"], key + ".description");
        object.regions[name] = load_mesh(require(region, key + ".", "mesh"), key + ".mesh");
      }
    }

    if (const YAML::Node bump = root["bump"]) object.bump = parse_bump(bump);
    return object;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem) const {
    throw InputError(yaml_path_, at.Mark().line + 1, key + ": " + problem);
  }

  void check_keys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& allowed) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (allowed.count(key) == 0) {
        std::string expected;
        for (const std::string& name : allowed) expected += (expected.empty() ? "" : ", ") + name;
        fail(entry.first, prefix + key, "unknown key (expected one of: " + expected + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& prefix, const std::string& key) const {
    const YAML::Node value = map[key];
    if (!value) fail(map, prefix + key, "missing required key");
    return value;
  }

  std::string as_string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.Scalar();
  }

  double as_number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(node, key, "expected a finite number");
    return value;
  }

  Eigen::Vector3d as_vector3(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, key, "expected a list of 3 numbers [x, y, z]");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = as_number(node[i], key);
    return v;
  }

  core::TriangleMesh load_mesh(const YAML::Node& node, const std::string& key) const {
    const fs::path file = as_string(node, key);
    const fs::path path = file.is_absolute() ? file : yaml_path_.parent_path() / file;
    try {
      return core::read_mesh(path);
    } catch (const InputError& e) {
      fail(node, key, e.what());
    }
  }

  BumpTruth parse_bump(const YAML::Node& bump) const {
    if (!bump.IsMap()) fail(bump, "bump", "expected a mapping with keys center, radius, height, plane_normal");
    check_keys(bump, "bump.", {"center", "radius", "height", "plane_normal"});
    BumpTruth truth;
    truth.center = as_vector3(require(bump, "bump.", "center"), "bump.center");
    const YAML::Node radius = require(bump, "bump.", "radius");
    truth.radius_m = as_number(radius, "bump.radius");
    if (truth.radius_m <= 0.0) fail(radius, "bump.radius", "must be > 0");
    const YAML::Node height = require(bump, "bump.", "height");
    truth.height_m = as_number(height, "bump.height");
    if (truth.height_m <= 0.0) fail(height, "bump.height", "must be > 0");
    if (const YAML::Node normal = bump["plane_normal"]) {
      truth.plane_normal = as_vector3(normal, "bump.plane_normal");
      // Hand-written normals carry a few digits ([0, 0.707, 0.707]); anything
      // farther from unit length is a mistake. Normals already unit to rounding
      // are kept bit for bit, so a written file reads back exactly.
      const double norm = truth.plane_normal.norm();
      if (std::abs(norm - 1.0) > 1e-3) fail(normal, "bump.plane_normal", "must be a unit vector");
      if (std::abs(norm - 1.0) > 1e-12) truth.plane_normal /= norm;
    }
    return truth;
  }

  fs::path yaml_path_;
};

bool is_metadata_file(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".yaml" || ext == ".yml";
}

/// The shortest decimal text that reads back as exactly `value`.
std::string shortest_decimal(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) throw std::logic_error("to_chars failed");
  return std::string(buffer.data(), end);
}

void emit_vector3(YAML::Emitter& out, const Eigen::Vector3d& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out << shortest_decimal(v[i]);
  out << YAML::EndSeq;
}

const std::string& file_for(const std::map<std::string, std::string>& mesh_files, const std::string& key) {
  const auto it = mesh_files.find(key);
  if (it == mesh_files.end()) {
    throw std::invalid_argument("write_ground_truth_metadata: no mesh file for '" + key + "'");
  }
  return it->second;
}

}  // namespace

GroundTruthObject load_ground_truth(const std::filesystem::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "no such file");
  if (is_metadata_file(path)) return MetadataParser(path).parse();
  GroundTruthObject object;
  object.name = path.stem().string();
  object.source = path;
  object.mesh = core::read_mesh(path);
  return object;
}

const core::TriangleMesh& region_mesh(const GroundTruthObject& object, const std::string& name) {
  if (name == kWholeMeshRegion) return object.mesh;
  const auto it = object.regions.find(name);
  if (it != object.regions.end()) return it->second;
  std::string available = kWholeMeshRegion;
  for (const auto& [region, mesh] : object.regions) available += ", " + region;
  throw InputError(object.source, "no region '" + name + "' (regions: " + available + ")");
}

GroundTruthObject placed(GroundTruthObject object, const Eigen::Isometry3d& T_world_object) {
  const auto place = [&T_world_object](core::TriangleMesh& mesh) {
    mesh.vertices = ((T_world_object.linear() * mesh.vertices.transpose()).colwise() + T_world_object.translation())
                        .transpose();
  };
  place(object.mesh);
  for (auto& [name, region] : object.regions) place(region);
  if (object.bump) {
    object.bump->center = T_world_object * object.bump->center;
    object.bump->plane_normal = T_world_object.linear() * object.bump->plane_normal;
  }
  return object;
}

void write_ground_truth_metadata(const GroundTruthObject& object,
                                 const std::map<std::string, std::string>& mesh_files,
                                 const std::string& description, const std::string& frame,
                                 const std::map<std::string, std::string>& region_descriptions,
                                 const std::filesystem::path& yaml_path) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << object.name;
  out << YAML::Key << "description" << YAML::Value << description;
  out << YAML::Key << "units" << YAML::Value << "m";
  out << YAML::Key << "mesh" << YAML::Value << file_for(mesh_files, "");
  out << YAML::Key << "frame" << YAML::Value << frame;
  if (!object.regions.empty()) {
    out << YAML::Key << "regions" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, mesh] : object.regions) {
      if (name == kWholeMeshRegion) {
        throw std::invalid_argument("write_ground_truth_metadata: region name 'all' is reserved");
      }
      out << YAML::Key << name << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "mesh" << YAML::Value << file_for(mesh_files, name);
      if (const auto it = region_descriptions.find(name); it != region_descriptions.end()) {
        out << YAML::Key << "description" << YAML::Value << it->second;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (object.bump) {
    const BumpTruth& bump = *object.bump;
    out << YAML::Key << "bump" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "center" << YAML::Value;
    emit_vector3(out, bump.center);
    out << YAML::Key << "radius" << YAML::Value << shortest_decimal(bump.radius_m);
    out << YAML::Key << "height" << YAML::Value << shortest_decimal(bump.height_m);
    out << YAML::Key << "plane_normal" << YAML::Value;
    emit_vector3(out, bump.plane_normal);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("write_ground_truth_metadata: " + out.GetLastError());
  core::write_file_atomically(yaml_path, [&](std::ostream& stream) { stream << out.c_str() << '\n'; });
}

}  // namespace palpate::core
