#include "palpate/sim/run_directory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <system_error>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::sim {
namespace {

nlohmann::json to_json(const core::MeanStd& value) { return {{"mean", value.mean}, {"std", value.std}}; }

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
