#include "palpate/experiment/run_directory.hpp"

#include <system_error>

#include "palpate/core/input_error.hpp"
#include "palpate/core/temporary_paths.hpp"

namespace palpate::experiment {
namespace {

/// "runs/a/" names the directory "runs/a".
std::filesystem::path without_trailing_separator(const std::filesystem::path& dir) {
  std::filesystem::path normal = dir.lexically_normal();
  if (normal.has_parent_path() && normal.filename().empty()) normal = normal.parent_path();
  return normal;
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path dir) : dir_(without_trailing_separator(dir)) {
  if (dir_.empty() || dir_.filename().empty() || dir_.filename() == "." || dir_.filename() == "..")
    throw core::InputError("'" + dir.string() + "'", "names no run directory");
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec)) throw core::InputError(dir_, "run directory already exists");
  const std::filesystem::path parent = dir_.parent_path().empty() ? "." : dir_.parent_path();
  if (!std::filesystem::is_directory(parent, ec))
    throw core::InputError(dir_, "parent directory " + parent.string() + " does not exist");
  if (const std::optional<int> writer = core::clean_stale_temporaries(dir_))
    throw core::InputError(dir_, "process " + std::to_string(*writer) + " is writing this run directory");
  tmp_ = core::temporary_path(dir_);
  if (!std::filesystem::create_directory(tmp_, ec) || ec)
    throw core::InputError(dir_, "cannot create a directory beside it (" + ec.message() + ")");
  core::register_temporary(tmp_);
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ignored;  // a destructor must not throw; the directory is scratch
  std::filesystem::remove_all(tmp_, ignored);
  core::release_temporary(tmp_);
}

std::filesystem::path RunDirectory::file(std::string_view name) const { return tmp_ / name; }

void RunDirectory::commit(const RunRecord& record) {
  if (committed_) throw std::logic_error("RunDirectory::commit called twice");
  write_run_record(file("run.json"), record);
  std::error_code ec;
  std::filesystem::rename(tmp_, dir_, ec);
  if (ec) throw core::InputError(dir_, "cannot rename the finished run into place (" + ec.message() + ")");
  core::release_temporary(tmp_);
  committed_ = true;
}

}  // namespace palpate::experiment
