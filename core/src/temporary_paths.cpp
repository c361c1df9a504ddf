#include "palpate/core/temporary_paths.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <climits>
#include <mutex>
#include <set>
#include <system_error>
#include <vector>

namespace palpate::core {
namespace {

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::set<std::filesystem::path>& registry() {
  static std::set<std::filesystem::path> paths;
  return paths;
}

const std::string& host_name() {
  static const std::string name = [] {
    char text[HOST_NAME_MAX + 1] = {};
    if (::gethostname(text, sizeof text - 1) != 0 || text[0] == '\0') return std::string("localhost");
    std::string host(text);
    for (char& c : host)
      if (c == '/' || c == ' ') c = '_';
    return host;
  }();
  return name;
}

/// The pid in "HOST-PID-N" when HOST is this host.
std::optional<int> pid_on_this_host(std::string_view tail) {
  const std::size_t last = tail.rfind('-');
  if (last == std::string_view::npos || last == 0) return std::nullopt;
  const std::size_t middle = tail.rfind('-', last - 1);
  if (middle == std::string_view::npos || tail.substr(0, middle) != host_name()) return std::nullopt;
  const std::string_view digits = tail.substr(middle + 1, last - middle - 1);
  int pid = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
  if (error != std::errc{} || end != digits.data() + digits.size() || pid <= 0) return std::nullopt;
  return pid;
}

bool process_runs(int pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& prefix) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path path = prefix;
  path += ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return path;
}

void register_temporary(const std::filesystem::path& path) {
  const std::lock_guard lock(registry_mutex());
  registry().insert(path);
}

void release_temporary(const std::filesystem::path& path) {
  const std::lock_guard lock(registry_mutex());
  registry().erase(path);
}

TemporaryDirectory::TemporaryDirectory(const std::filesystem::path& prefix) : path_(temporary_path(prefix)) {
  std::filesystem::create_directories(path_);
  register_temporary(path_);
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
  release_temporary(path_);
}

void remove_registered_temporaries() {
  const std::lock_guard lock(registry_mutex());
  std::error_code ignored;
  for (const std::filesystem::path& path : registry()) std::filesystem::remove_all(path, ignored);
  registry().clear();
}

std::optional<int> clean_stale_temporaries(const std::filesystem::path& prefix) {
  const std::filesystem::path dir = prefix.parent_path().empty() ? "." : prefix.parent_path();
  const std::string start = prefix.filename().string() + ".tmp-";
  std::optional<int> live;
  std::vector<std::filesystem::path> stale;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(start)) continue;
    const std::optional<int> pid = pid_on_this_host(std::string_view(name).substr(start.size()));
    if (!pid || *pid == ::getpid()) continue;
    if (process_runs(*pid)) {
      live = *pid;
    } else {
      stale.push_back(it->path());
    }
  }
  for (const std::filesystem::path& path : stale) std::filesystem::remove_all(path, ec);
  return live;
}

}  // namespace palpate::core
