#include "palpate/experiment/run_record.hpp"

#include <sys/resource.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "json_file.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/sim/versions.hpp"

namespace palpate::experiment {
namespace {

constexpr double kUnitQuaternionTolerance = 1e-6;

nlohmann::json to_json(const core::MeanStd& value) { return {{"mean", value.mean}, {"std", value.std}}; }

/// Position (m) and orientation as a unit quaternion [x, y, z, w] and as
/// roll-pitch-yaw (rad, the scenes' convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
nlohmann::json to_json(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Matrix3d R = pose.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2)), yaw = std::atan2(R(1, 0), R(0, 0));
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}, {"rpy", {roll, pitch, yaw}}};
}

/// Reads the keys of one run.json, each error naming the file and the key.
class RecordReader {
 public:
  RecordReader(const nlohmann::json& root, std::filesystem::path file) : root_(root), file_(std::move(file)) {
    if (!root_.is_object()) throw core::InputError(file_, "expected a JSON object");
  }

  template <typename T>
  T get(const nlohmann::json& at, const std::string& key, const std::string& path) const {
    if (!at.is_object() || !at.contains(key)) throw core::InputError(file_, "no key '" + path + "'");
    try {
      return at.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      throw core::InputError(file_, "key '" + path + "' has the wrong type");
    }
  }
  template <typename T>
  T get(const std::string& key) const {
    return get<T>(root_, key, key);
  }

  core::MeanStd mean_std(const nlohmann::json& at, const std::string& key, const std::string& path) const {
    if (!at.contains(key)) throw core::InputError(file_, "no key '" + path + "'");
    return {get<double>(at.at(key), "mean", path + ".mean"), get<double>(at.at(key), "std", path + ".std")};
  }

  std::vector<double> finite_numbers(const nlohmann::json& pose, const char* key, std::size_t count) const {
    const std::string where = std::string("object.pose.") + key;
    if (!pose.contains(key) || !pose[key].is_array() || pose[key].size() != count)
      throw core::InputError(file_, where + ": expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> values;
    for (const nlohmann::json& value : pose[key]) {
      if (!value.is_number() || !std::isfinite(value.get<double>()))
        throw core::InputError(file_, where + ": expected finite numbers");
      values.push_back(value.get<double>());
    }
    return values;
  }

  /// The events, when there are any.
  void events(RunRecord& record) const {
    if (!root_.contains("events")) return;
    const nlohmann::json& events = root_["events"];
    if (!events.is_array()) throw core::InputError(file_, "events: expected a list");
    for (std::size_t i = 0; i < events.size(); ++i) {
      const std::string path = "events[" + std::to_string(i) + "]";
      RunEvent event;
      event.t_s = get<double>(events[i], "t_s", path + ".t_s");
      event.kind = get<std::string>(events[i], "kind", path + ".kind");
      event.link = get<std::string>(events[i], "link", path + ".link");
      event.force_N = get<double>(events[i], "force_N", path + ".force_N");
      if (event.kind != "yield" && event.kind != "retreat")
        throw core::InputError(file_, path + ".kind: expected yield or retreat, got '" + event.kind + "'");
      record.events.push_back(std::move(event));
    }
  }

  /// The approaches, when there are any.
  void approaches(RunRecord& record) const {
    if (!root_.contains("approaches")) return;
    const nlohmann::json& approaches = root_["approaches"];
    if (!approaches.is_array()) throw core::InputError(file_, "approaches: expected a list");
    for (std::size_t i = 0; i < approaches.size(); ++i) {
      const std::string path = "approaches[" + std::to_string(i) + "]";
      RunApproach approach;
      approach.t_s = get<double>(approaches[i], "t_s", path + ".t_s");
      const std::vector<double> xyz = get<std::vector<double>>(approaches[i], "xyz", path + ".xyz");
      const std::vector<double> rpy = get<std::vector<double>>(approaches[i], "rpy", path + ".rpy");
      if (xyz.size() != 3 || rpy.size() != 3) throw core::InputError(file_, path + ": xyz and rpy need 3 numbers each");
      approach.T_world_palm.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      approach.T_world_palm.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
      const nlohmann::json score = get<nlohmann::json>(approaches[i], "score", path + ".score");
      if (!score.is_null()) approach.score = get<double>(approaches[i], "score", path + ".score");
      approach.outcome = get<std::string>(approaches[i], "outcome", path + ".outcome");
      if (approach.outcome != "touched" && approach.outcome != "no_contact" && approach.outcome != "unreachable" &&
          approach.outcome != "unfinished")
        throw core::InputError(file_, path + ".outcome: expected touched, no_contact, unreachable or unfinished, got '" +
                                          approach.outcome + "'");
      // Records written before plunges have no kind: every approach was a touch.
      if (approaches[i].contains("kind")) {
        approach.kind = get<std::string>(approaches[i], "kind", path + ".kind");
        if (approach.kind != "touch" && approach.kind != "plunge" && approach.kind != "side")
          throw core::InputError(file_, path + ".kind: expected touch, plunge or side, got '" + approach.kind + "'");
      }
      record.approaches.push_back(std::move(approach));
    }
  }

  /// The object block, when there is one.
  void object(RunRecord& record) const {
    if (!root_.contains("object")) return;
    const nlohmann::json& object = root_["object"];
    if (!object.is_object()) throw core::InputError(file_, "object: expected a mapping with mesh and pose");
    if (object.contains("mesh")) {
      if (!object["mesh"].is_string()) throw core::InputError(file_, "object.mesh: expected a file name");
      record.object_mesh = object["mesh"].get<std::string>();
    }
    if (!object.contains("pose") || !object["pose"].is_object())
      throw core::InputError(file_, "object.pose: expected a mapping with xyz and quaternion_xyzw");
    const std::vector<double> xyz = finite_numbers(object["pose"], "xyz", 3);
    const std::vector<double> q = finite_numbers(object["pose"], "quaternion_xyzw", 4);
    const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
    if (std::abs(rotation.norm() - 1.0) > kUnitQuaternionTolerance)
      throw core::InputError(file_, "object.pose.quaternion_xyzw: not a unit quaternion");
    record.T_world_object = Eigen::Translation3d(xyz[0], xyz[1], xyz[2]) * rotation;
  }

 private:
  const nlohmann::json& root_;
  std::filesystem::path file_;
};

}  // namespace

void write_run_record(const std::filesystem::path& file, const RunRecord& record) {
  const sim::LibraryVersions versions = sim::library_versions();
  nlohmann::json run = {
      {"scene", record.scene},
      {"controller", record.controller},
      {"strategy", record.strategy},
      {"seed", record.seed},
      {"palpate_version", versions.palpate},
      {"versions", {{"palpate", versions.palpate}, {"bullet", versions.bullet}, {"eigen", versions.eigen}}},
      {"object", {{"mesh", record.object_mesh}, {"pose", to_json(record.T_world_object)}}},
      {"status", record.status},
      {"error", record.error},
      {"wall_s", record.wall_s},
      {"sim_s", record.sim_s},
      {"real_time_factor", record.wall_s > 0.0 ? record.sim_s / record.wall_s : 0.0},
      {"peak_rss_mb", peak_rss_mb()},
      {"summary",
       {{"steps_in_contact", record.summary.steps_in_contact},
        {"contacts", to_json(record.summary.contacts)},
        {"max_force", to_json(record.summary.max_force_N)},
        {"mean_force", to_json(record.summary.mean_force_N)}}},
      {"events", nlohmann::json::array()},
      {"approaches", nlohmann::json::array()},
  };
  for (const RunApproach& approach : record.approaches) {
    const nlohmann::json pose = to_json(approach.T_world_palm);
    run["approaches"].push_back({{"t_s", approach.t_s},
                                 {"xyz", pose["xyz"]},
                                 {"rpy", pose["rpy"]},
                                 {"score", approach.score ? nlohmann::json(*approach.score) : nlohmann::json(nullptr)},
                                 {"outcome", approach.outcome},
                                 {"kind", approach.kind}});
  }
  for (const RunEvent& event : record.events)
    run["events"].push_back({{"t_s", event.t_s}, {"kind", event.kind}, {"link", event.link}, {"force_N", event.force_N}});
  core::write_file_atomically(file, [&](std::ostream& out) { out << run.dump(2) << '\n'; });
}

RunRecord read_run_record(const std::filesystem::path& file) {
  const nlohmann::json root = read_json_file(file);
  const RecordReader reader(root, file);
  RunRecord record;
  record.scene = reader.get<std::string>("scene");
  record.controller = reader.get<std::string>("controller");
  if (root.contains("strategy")) record.strategy = reader.get<std::string>("strategy");
  record.seed = reader.get<std::uint64_t>("seed");
  reader.object(record);
  record.status = reader.get<std::string>("status");
  record.error = reader.get<std::string>("error");
  record.wall_s = reader.get<double>("wall_s");
  record.sim_s = reader.get<double>("sim_s");
  record.real_time_factor = reader.get<double>("real_time_factor");
  record.peak_rss_mb = reader.get<double>("peak_rss_mb");
  const nlohmann::json versions = reader.get<nlohmann::json>("versions");
  record.versions.palpate = reader.get<std::string>(versions, "palpate", "versions.palpate");
  record.versions.bullet = reader.get<int>(versions, "bullet", "versions.bullet");
  record.versions.eigen = reader.get<std::string>(versions, "eigen", "versions.eigen");
  const nlohmann::json summary = reader.get<nlohmann::json>("summary");
  record.summary.steps_in_contact = reader.get<long long>(summary, "steps_in_contact", "summary.steps_in_contact");
  record.summary.contacts = reader.mean_std(summary, "contacts", "summary.contacts");
  record.summary.max_force_N = reader.mean_std(summary, "max_force", "summary.max_force");
  record.summary.mean_force_N = reader.mean_std(summary, "mean_force", "summary.mean_force");
  reader.events(record);
  reader.approaches(record);
  return record;
}

std::optional<evaluate::RunObjectPose> read_run_object_pose(const std::filesystem::path& run_file) {
  const std::filesystem::path file = run_file.parent_path() / "run.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  // A file of that name that records no object (not a run's record, or one
  // from before the object block) leaves the ground truth where it is.
  const nlohmann::json root = read_json_file(file);
  if (!root.is_object() || !root.contains("object")) return std::nullopt;
  const RunRecord record = read_run_record(file);
  if (record.object_mesh.empty()) return std::nullopt;
  return evaluate::RunObjectPose{file, record.T_world_object};
}

double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace palpate::experiment
