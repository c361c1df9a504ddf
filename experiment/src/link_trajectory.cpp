#include "palpate/experiment/link_trajectory.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string_view>

#include "json_file.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::experiment {
namespace {

constexpr const char* kHeader = "t,body,x,y,z,qx,qy,qz,qw";
/// A quaternion farther than this from unit length is not a rotation written
/// with 7 decimals.
constexpr double kUnitQuaternionTolerance = 1e-4;

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Rounded as the file keeps it, so that the JSON text does not depend on
/// the last bits of a computed value.
double rounded(double value, double resolution) { return std::round(value / resolution) * resolution; }

nlohmann::json shape_json(const geometry::LinkPrimitive& primitive) {
  nlohmann::json shape;
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Box>) {
          shape["type"] = "box";
          shape["size_m"] = vector_json(s.size_m);
        } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
          shape["type"] = "cylinder";
          shape["radius_m"] = s.radius_m;
          shape["length_m"] = s.length_m;
        } else {
          shape["type"] = "sphere";
          shape["radius_m"] = s.radius_m;
        }
      },
      primitive.shape);
  const Eigen::Vector3d xyz = primitive.T_link_shape.translation();
  const Eigen::Quaterniond q(primitive.T_link_shape.rotation());
  shape["xyz"] = {rounded(xyz.x(), 1e-9), rounded(xyz.y(), 1e-9), rounded(xyz.z(), 1e-9)};
  shape["quaternion_xyzw"] = {rounded(q.x(), 1e-9), rounded(q.y(), 1e-9), rounded(q.z(), 1e-9), rounded(q.w(), 1e-9)};
  return shape;
}

/// The numbers of `node[key]`, which must be an array of `count` finite numbers.
std::vector<double> numbers(const nlohmann::json& node, const char* key, std::size_t count,
                            const std::filesystem::path& file, const std::string& where) {
  const auto found = node.find(key);
  if (found == node.end() || !found->is_array() || found->size() != count)
    throw core::InputError(file, where + "." + key + ": expected " + std::to_string(count) + " numbers");
  std::vector<double> values;
  for (const nlohmann::json& value : *found) {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw core::InputError(file, where + "." + key + ": expected finite numbers");
    values.push_back(value.get<double>());
  }
  return values;
}

double positive(const nlohmann::json& node, const char* key, const std::filesystem::path& file,
                const std::string& where) {
  const auto found = node.find(key);
  if (found == node.end() || !found->is_number() || !(found->get<double>() > 0.0) ||
      !std::isfinite(found->get<double>()))
    throw core::InputError(file, where + "." + key + ": expected a number > 0");
  return found->get<double>();
}

geometry::LinkPrimitive read_shape(const nlohmann::json& node, int link, const std::filesystem::path& file,
                                   const std::string& where) {
  if (!node.is_object()) throw core::InputError(file, where + ": expected an object");
  const auto type = node.find("type");
  if (type == node.end() || !type->is_string()) throw core::InputError(file, where + ".type: expected a string");
  geometry::LinkPrimitive primitive;
  primitive.link = link;
  const std::string name = type->get<std::string>();
  if (name == "box") {
    const std::vector<double> size = numbers(node, "size_m", 3, file, where);
    for (const double s : size)
      if (!(s > 0.0)) throw core::InputError(file, where + ".size_m: expected sizes > 0");
    primitive.shape = geometry::Box{Eigen::Vector3d(size[0], size[1], size[2])};
  } else if (name == "cylinder") {
    primitive.shape = geometry::Cylinder{positive(node, "radius_m", file, where), positive(node, "length_m", file, where)};
  } else if (name == "sphere") {
    primitive.shape = geometry::Sphere{positive(node, "radius_m", file, where)};
  } else {
    throw core::InputError(file, where + ".type: unknown shape '" + name + "' (box, cylinder, sphere)");
  }
  const std::vector<double> xyz = numbers(node, "xyz", 3, file, where);
  const std::vector<double> q = numbers(node, "quaternion_xyzw", 4, file, where);
  const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
  if (std::abs(rotation.norm() - 1.0) > kUnitQuaternionTolerance)
    throw core::InputError(file, where + ".quaternion_xyzw: not a unit quaternion");
  primitive.T_link_shape = Eigen::Isometry3d::Identity();
  primitive.T_link_shape.translate(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
  primitive.T_link_shape.rotate(rotation.normalized());
  return primitive;
}

std::vector<TrajectoryLink> read_links_json(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw core::InputError(file, "no such file (the run's links)");
  const nlohmann::json root = read_json_file(file);
  const auto links = root.is_object() ? root.find("links") : root.end();
  if (!root.is_object() || links == root.end() || !links->is_array())
    throw core::InputError(file, "expected an object with an array 'links'");
  std::vector<TrajectoryLink> result;
  for (std::size_t i = 0; i < links->size(); ++i) {
    const nlohmann::json& node = (*links)[i];
    const std::string where = "links[" + std::to_string(i) + "]";
    if (!node.is_object()) throw core::InputError(file, where + ": expected an object");
    TrajectoryLink& link = result.emplace_back();
    const auto name = node.find("name");
    const auto parent = node.find("parent");
    const auto tactile = node.find("tactile");
    const auto shapes = node.find("shapes");
    if (name == node.end() || !name->is_string() || name->get<std::string>().empty())
      throw core::InputError(file, where + ".name: expected a non-empty string");
    if (parent == node.end() || !parent->is_number_integer() || parent->get<long long>() < -1 ||
        parent->get<long long>() >= static_cast<long long>(i))
      throw core::InputError(file, where + ".parent: expected the index of an earlier link, or -1");
    if (tactile == node.end() || !tactile->is_boolean())
      throw core::InputError(file, where + ".tactile: expected true or false");
    if (shapes == node.end() || !shapes->is_array()) throw core::InputError(file, where + ".shapes: expected an array");
    link.name = name->get<std::string>();
    if (link.name == kTrajectoryObjectName)
      throw core::InputError(file, where + ".name: '" + link.name + "' names the object's rows");
    link.parent = static_cast<int>(parent->get<long long>());
    link.tactile = tactile->get<bool>();
    for (std::size_t s = 0; s < shapes->size(); ++s)
      link.shapes.push_back(
          read_shape((*shapes)[s], static_cast<int>(i), file, where + ".shapes[" + std::to_string(s) + "]"));
  }
  return result;
}

void put_fixed(std::ostream& out, double value, int digits) {
  char buffer[64];
  // −0.000000 and 0.000000 are one value: written alike, so equal runs stay byte-identical.
  if (std::abs(value) < 0.5 * std::pow(10.0, -digits)) value = 0.0;
  const int length = std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  out.write(buffer, length);
}

/// The next comma-separated field of `rest` (and drops it from `rest`).
std::string_view next_field(std::string_view& rest) {
  const std::size_t comma = rest.find(',');
  const std::string_view field = rest.substr(0, comma);
  rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  return field;
}

bool parse_double(std::string_view field, double& value) {
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return error == std::errc() && end == field.data() + field.size() && !field.empty() && std::isfinite(value);
}

}  // namespace

void write_link_trajectory(const LinkTrajectory& trajectory, const std::filesystem::path& links_json,
                           const std::filesystem::path& trajectory_csv) {
  nlohmann::json links = nlohmann::json::array();
  for (const TrajectoryLink& link : trajectory.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const geometry::LinkPrimitive& primitive : link.shapes) shapes.push_back(shape_json(primitive));
    links.push_back({{"name", link.name}, {"parent", link.parent}, {"tactile", link.tactile}, {"shapes", shapes}});
  }
  const nlohmann::json root = {{"rate_Hz", kTrajectoryRate_Hz}, {"links", links}};
  core::write_file_atomically(links_json, [&](std::ostream& out) { out << root.dump(1) << '\n'; });
  core::write_file_atomically(trajectory_csv, [&](std::ostream& out) {
    out << kHeader << '\n';
    for (std::size_t f = 0; f < trajectory.frames(); ++f) {
      for (std::size_t b = 0; b < trajectory.bodies(); ++b) {
        const Eigen::Isometry3d& T = trajectory.pose(f, b);
        Eigen::Quaterniond q(T.rotation());
        // q and −q are one rotation: w ≥ 0 makes the file one of the two.
        if (q.w() < 0.0) q.coeffs() = -q.coeffs();
        put_fixed(out, trajectory.t_s[f], 6);
        out << ',' << (b < trajectory.links.size() ? trajectory.links[b].name : kTrajectoryObjectName);
        for (int i = 0; i < 3; ++i) {
          out << ',';
          put_fixed(out, T.translation()[i], 6);
        }
        for (const double c : {q.x(), q.y(), q.z(), q.w()}) {
          out << ',';
          put_fixed(out, c, 7);
        }
        out << '\n';
      }
    }
  });
}

bool has_link_trajectory(const std::filesystem::path& run_dir) {
  return std::filesystem::exists(run_dir / "trajectory.csv") || std::filesystem::exists(run_dir / "links.json");
}

LinkTrajectory read_link_trajectory(const std::filesystem::path& run_dir) {
  LinkTrajectory trajectory;
  trajectory.links = read_links_json(run_dir / "links.json");
  const std::filesystem::path file = run_dir / "trajectory.csv";
  std::ifstream in(file);
  if (!in) throw core::InputError(file, "no such file (the run's link poses)");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw core::InputError(file, 1, std::string("expected the header '") + kHeader + "'");
  const std::size_t bodies = trajectory.bodies();
  std::size_t body = 0;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::string_view rest = line;
    double t_s = 0.0;
    const bool timed = parse_double(next_field(rest), t_s);
    const std::string_view name = next_field(rest);
    double values[7];
    bool parsed = timed;
    for (double& value : values) parsed = parsed && parse_double(next_field(rest), value);
    if (!parsed || !rest.empty() || line.back() == ',')
      throw core::InputError(file, number, std::string("expected a time, a body and 7 numbers: ") + kHeader);
    const std::string_view expected =
        body < trajectory.links.size() ? std::string_view(trajectory.links[body].name) : kTrajectoryObjectName;
    if (name != expected)
      throw core::InputError(file, number, "body '" + std::string(name) + "' where links.json's order has '" +
                                               std::string(expected) + "'");
    if (body == 0) {
      if (!trajectory.t_s.empty() && !(t_s > trajectory.t_s.back()))
        throw core::InputError(file, number, "times must increase from frame to frame");
      trajectory.t_s.push_back(t_s);
    } else if (t_s != trajectory.t_s.back()) {
      throw core::InputError(file, number, "a frame's rows must share one time");
    }
    const Eigen::Quaterniond q(values[6], values[3], values[4], values[5]);
    if (std::abs(q.norm() - 1.0) > kUnitQuaternionTolerance)
      throw core::InputError(file, number, "not a unit quaternion");
    Eigen::Isometry3d& T = trajectory.T_world_body.emplace_back(Eigen::Isometry3d::Identity());
    T.translate(Eigen::Vector3d(values[0], values[1], values[2]));
    T.rotate(q.normalized());
    body = (body + 1) % bodies;
  }
  if (body != 0) throw core::InputError(file, number, "the last frame lacks bodies");
  return trajectory;
}

}  // namespace palpate::experiment
