#include "palpate/experiment/headless_browser.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "palpate/core/temporary_paths.hpp"
#include "palpate/experiment/child_process.hpp"

namespace palpate::experiment {
namespace {

/// A page of palpate's holds everything it draws; more than this is a hang.
constexpr const char* kTimeout_s = "120";
/// Virtual time the page's scripts get before the picture, ms.
constexpr const char* kVirtualTimeBudget_ms = "3000";

bool executable(const std::filesystem::path& file) {
  return std::filesystem::is_regular_file(file) && ::access(file.c_str(), X_OK) == 0;
}

/// file://PATH#HASH, the path's bytes outside the unreserved ones %-escaped.
std::string file_url(const std::filesystem::path& page, const std::string& hash) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string url = "file://";
  for (const unsigned char c : std::filesystem::absolute(page).lexically_normal().string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return hash.empty() ? url : url + "#" + hash;
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<std::filesystem::path> find_chromium() {
  if (const char* chosen = std::getenv("PALPATE_CHROMIUM"); chosen != nullptr && *chosen != '\0')
    return executable(chosen) ? std::optional<std::filesystem::path>(chosen) : std::nullopt;
  const char* path = std::getenv("PATH");
  std::istringstream directories(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string directory; std::getline(directories, directory, ':');)
    if (!directory.empty() && executable(std::filesystem::path(directory) / "chromium"))
      return std::filesystem::path(directory) / "chromium";
  return std::nullopt;
}

BrowserRun run_headless_browser(const std::filesystem::path& page, const std::string& hash,
                                const std::optional<std::filesystem::path>& png, int width_px, int height_px) {
  const std::optional<std::filesystem::path> chromium = find_chromium();
  if (!chromium) throw std::runtime_error("no chromium to draw " + page.string() + " (install it: scripts/bootstrap)");
  // The profile, the log and the picture's temporary sit in one scratch directory.
  const core::TemporaryDirectory scratch_directory(std::filesystem::temp_directory_path() / "palpate-browser");
  const std::filesystem::path& scratch = scratch_directory.path();

  const std::filesystem::path log = scratch / "browser.log", picture = scratch / "shot.png";
  std::vector<std::string> arguments = {kTimeout_s,
                                        chromium->string(),
                                        "--headless=new",
                                        "--no-sandbox",
                                        "--disable-gpu",
                                        "--use-gl=swiftshader",
                                        "--enable-unsafe-swiftshader",
                                        "--no-first-run",
                                        "--disable-background-networking",
                                        "--disable-component-update",
                                        "--disable-sync",
                                        "--disable-extensions",
                                        "--host-resolver-rules=MAP * ~NOTFOUND",
                                        "--proxy-server=127.0.0.1:9",
                                        "--hide-scrollbars",
                                        "--enable-logging=stderr",
                                        "--v=0",
                                        "--user-data-dir=" + (scratch / "profile").string(),
                                        "--window-size=" + std::to_string(width_px) + "," + std::to_string(height_px),
                                        std::string("--virtual-time-budget=") + kVirtualTimeBudget_ms};
  if (png) arguments.push_back("--screenshot=" + picture.string());
  else arguments.push_back("--dump-dom");
  arguments.push_back(file_url(page, hash));
  // --dump-dom prints the DOM on stdout: kept apart from the log on stderr.
  const std::filesystem::path dom_file = scratch / "dom.html";
  const FinishedChild browser = wait_for_child(start_child("/bin/sh", [&] {
    std::string command = "exec timeout";
    for (const std::string& argument : arguments) {
      std::string quoted = " '";
      for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      command += quoted + "'";
    }
    return std::vector<std::string>{"-c", command + " > '" + dom_file.string() + "' 2> '" + log.string() + "'"};
  }()));
  BrowserRun run{read_all(log), png ? std::string() : read_all(dom_file)};
  if (!browser.succeeded)
    throw std::runtime_error("chromium failed on " + page.string() + " (exit " + std::to_string(browser.exit_code) +
                             "): " + last_output_line(log));
  if (png) {
    if (!std::filesystem::exists(picture))
      throw std::runtime_error("chromium drew no picture of " + page.string() + ": " + last_output_line(log));
    const std::filesystem::path tmp = core::temporary_path(*png);
    std::filesystem::copy_file(picture, tmp, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(tmp, *png);
  }
  return run;
}

}  // namespace palpate::experiment
