#pragma once
// Typed reading of the YAML files of sim (scenes, sweeps): every failure is a
// core::InputError naming the file, the line (from the node's mark) and the
// key path.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <utility>

#include "palpate/core/input_error.hpp"
#include "palpate/core/yaml_keys.hpp"

namespace palpate::experiment::yaml {

namespace fs = std::filesystem;

inline std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

class Reader {
 public:
  explicit Reader(fs::path source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    const YAML::Mark mark = at.Mark();
    if (mark.is_null()) throw core::InputError(source_, message);
    throw core::InputError(source_, mark.line + 1, message);
  }

  /// A map whose keys are all among `allowed`.
  void check_map(const YAML::Node& map, const std::string& path, std::initializer_list<const char*> allowed) const {
    check_map(map, path, std::span<const char* const>(allowed.begin(), allowed.size()));
  }
  void check_map(const YAML::Node& map, const std::string& path, std::span<const char* const> allowed) const {
    if (!map.IsMap()) fail(map, "key '" + path + "': expected a map");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string expected;
        for (const char* a : allowed) expected += std::string(expected.empty() ? "" : ", ") + a;
        fail(it->first, "unknown key '" + join(path, key) + "' (expected one of: " + expected + ")");
      }
    }
  }

  [[nodiscard]] YAML::Node required(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, "missing key '" + join(path, key) + "'");
    return node;
  }

  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, "key '" + path + "': expected a string");
    return node.Scalar();
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& path) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
      fail(node, "key '" + path + "': expected a number" + (node.IsScalar() ? ", got '" + node.Scalar() + "'" : ""));
    return value;
  }

  [[nodiscard]] std::uint64_t count(const YAML::Node& node, const std::string& path) const {
    std::uint64_t value = 0;
    if (!node.IsScalar() || node.Scalar().starts_with('-') || !YAML::convert<std::uint64_t>::decode(node, value))
      fail(node, "key '" + path + "': expected a non-negative integer" +
                     (node.IsScalar() ? ", got '" + node.Scalar() + "'" : ""));
    return value;
  }

  /// A file name, resolved against the scene file's folder.
  [[nodiscard]] fs::path file(const YAML::Node& node, const std::string& path) const {
    const fs::path name = text(node, path);
    return name.is_absolute() ? name : source_.parent_path() / name;
  }

  [[nodiscard]] Eigen::Vector3d vector3(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, "key '" + path + "': expected a list of 3 numbers");
    return {number(node[0], path), number(node[1], path), number(node[2], path)};
  }

  [[nodiscard]] Eigen::Isometry3d pose(const YAML::Node& node, const std::string& path,
                                       std::initializer_list<const char*> allowed = {"xyz", "rpy"}) const {
    check_map(node, path, allowed);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (const YAML::Node xyz = node["xyz"]) T.translation() = vector3(xyz, join(path, "xyz"));
    if (const YAML::Node rpy = node["rpy"]) {
      const Eigen::Vector3d a = vector3(rpy, join(path, "rpy"));
      T.linear() = (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    }
    return T;
  }

  [[nodiscard]] const fs::path& source() const { return source_; }
  /// The node's 1-based line, 0 when unknown.
  [[nodiscard]] static int line(const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? 0 : mark.line + 1;
  }

 private:
  fs::path source_;
};

/// Parses `text`; a syntax error names the source and line.
inline YAML::Node parse(const std::string& text, const fs::path& source) {
  core::check_unique_yaml_keys(text, source);
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw core::InputError(source, error.mark.line + 1, error.msg);
  }
}

}  // namespace palpate::experiment::yaml
