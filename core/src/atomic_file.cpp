#include "palpate/core/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "palpate/core/input_error.hpp"
#include "palpate/core/temporary_paths.hpp"

namespace palpate::core {
namespace {

/// The hidden prefix of target's temporaries: same directory, so that the
/// final rename never crosses a file system.
std::filesystem::path hidden_prefix(const std::filesystem::path& target) {
  return target.parent_path() / std::string(".").append(target.filename().string());
}

}  // namespace

void check_output_file(const std::filesystem::path& target) {
  if (target.empty() || target.filename().empty()) throw InputError("'" + target.string() + "'", "output path names no file");
  const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(target, "output directory " + dir.string() + " does not exist");
  }
  if (std::filesystem::is_directory(target, ec)) throw InputError(target, "is a directory, not an output file");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(target, "output directory " + dir.string() + " is not writable");
}

void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path& tmp)>& write) {
  check_output_file(target);
  std::error_code ec;
  (void)clean_stale_temporaries(hidden_prefix(target));
  const std::filesystem::path tmp = temporary_path(hidden_prefix(target));
  register_temporary(tmp);
  try {
    write(tmp);
    std::filesystem::rename(tmp, target);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    release_temporary(tmp);
    throw;
  }
  release_temporary(tmp);
}

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream&)>& write) {
  replace_atomically(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target, "cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw InputError(target, "write failed (disk full?)");
  });
}

}  // namespace palpate::core
