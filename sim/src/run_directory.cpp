#include "palpate/sim/run_directory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <LinearMath/btScalar.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::sim {
namespace {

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

std::string eigen_version() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec)) throw core::InputError(dir_, "run directory already exists");
  const std::filesystem::path parent = dir_.parent_path().empty() ? "." : dir_.parent_path();
  if (!std::filesystem::is_directory(parent, ec))
    throw core::InputError(dir_, "parent directory " + parent.string() + " does not exist");
  static std::atomic<unsigned> counter{0};
  tmp_ = dir_;
  tmp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  std::filesystem::create_directory(tmp_);
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ignored;  // a destructor must not throw; the directory is scratch
  std::filesystem::remove_all(tmp_, ignored);
}

std::filesystem::path RunDirectory::file(std::string_view name) const { return tmp_ / name; }

void RunDirectory::commit(const RunInfo& info) {
  if (committed_) throw std::logic_error("RunDirectory::commit called twice");
  const nlohmann::json run = {
      {"scene", info.scene},
      {"controller", info.controller},
      {"seed", info.seed},
      {"palpate_version", PALPATE_VERSION},
      {"versions", {{"palpate", PALPATE_VERSION}, {"bullet", btGetVersion()}, {"eigen", eigen_version()}}},
      {"object", {{"mesh", info.object_mesh}, {"pose", to_json(info.T_world_object)}}},
      {"status", info.status},
      {"error", info.error},
      {"wall_s", info.wall_s},
      {"sim_s", info.sim_s},
      {"real_time_factor", info.wall_s > 0.0 ? info.sim_s / info.wall_s : 0.0},
      {"peak_rss_mb", peak_rss_mb()},
      {"summary",
       {{"steps_in_contact", info.summary.steps_in_contact},
        {"contacts", to_json(info.summary.contacts)},
        {"max_force", to_json(info.summary.max_force_N)},
        {"mean_force", to_json(info.summary.mean_force_N)}}},
  };
  core::write_file_atomically(file("run.json"), [&](std::ostream& out) { out << run.dump(2) << '\n'; });
  std::filesystem::rename(tmp_, dir_);
  committed_ = true;
}

double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace palpate::sim
