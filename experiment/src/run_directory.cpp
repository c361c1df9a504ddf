#include "palpate/experiment/run_directory.hpp"

#include <unistd.h>

#include <atomic>
#include <system_error>

#include "palpate/core/input_error.hpp"

namespace palpate::experiment {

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

void RunDirectory::commit(const RunRecord& record) {
  if (committed_) throw std::logic_error("RunDirectory::commit called twice");
  write_run_record(file("run.json"), record);
  std::filesystem::rename(tmp_, dir_);
  committed_ = true;
}

}  // namespace palpate::experiment
