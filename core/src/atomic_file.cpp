#include "palpate/core/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

#include "palpate/core/input_error.hpp"

namespace palpate::core {
namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  // Same directory, so the final rename never crosses a file system; pid and
  // a counter keep concurrent writers (threads or processes) apart.
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  name.append("-").append(std::to_string(counter++));
  return target.parent_path() / name;
}

}  // namespace

void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path& tmp)>& write) {
  const std::filesystem::path dir = target.parent_path().empty() ? "." : target.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(target, "output directory " + dir.string() + " does not exist");
  }
  if (target.filename().empty()) throw InputError(target, "output path names no file");
  const std::filesystem::path tmp = temporary_beside(target);
  try {
    write(tmp);
    std::filesystem::rename(tmp, target);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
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
