// Interrupted runs leave nothing behind: SIGTERM and SIGINT remove the run's
// temporary directory, a later run removes the temporaries of dead
// processes, a run refuses to race a live one, and a sweep's children die
// with it.

#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "palpate/core/temporary_paths.hpp"
#include "palpate/core/text_file.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kData = PALPATE_DATA_DIR;

/// exp2-cup4 with absolute paths, written into `dir`.
fs::path scene_in(const fs::path& dir) {
  std::string text = core::read_text_file(kData / "scenes" / "exp2-cup4.yaml", "scene");
  text = std::regex_replace(text, std::regex(R"(\.\./)"), kData.string() + "/");
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << text;
  return scene;
}

/// `palpate ARGUMENTS...` started in the background; its pid.
pid_t start_palpate(const std::vector<std::string>& arguments) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(PALPATE_BINARY)};
    for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    ::execv(PALPATE_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

/// The first entry of `dir` whose name starts with `prefix`, waiting up to 60 s for it.
std::optional<fs::path> wait_for_entry(const fs::path& dir, const std::string& prefix) {
  for (int tries = 0; tries < 600; ++tries) {
    for (const fs::directory_entry& entry : fs::directory_iterator(dir))
      if (entry.path().filename().string().starts_with(prefix)) return entry.path();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return std::nullopt;
}

/// Whether `pid`, a child or an orphan this process adopted (it is a
/// subreaper), ends within `limit`.
bool ends_within(pid_t pid, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return true;
    if (::kill(pid, 0) != 0 && errno == ESRCH) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int entries(const fs::path& dir) { return static_cast<int>(std::distance(fs::directory_iterator(dir), {})); }

class Signals : public ::testing::TestWithParam<int> {};

TEST_P(Signals, RemoveTheRunsTemporaryDirectory) {
  const fs::path dir = fresh_dir("signals");
  const fs::path scene = scene_in(dir);
  const fs::path out = dir / "runs";
  fs::create_directories(out);
  const pid_t pid = start_palpate({"explore", scene.string(), "--out", (out / "run").string()});
  ASSERT_TRUE(wait_for_entry(out, "run.tmp-").has_value());
  ::kill(pid, GetParam());
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << status;  // dies of the signal, as it would have
  EXPECT_EQ(entries(out), 0);
}

INSTANTIATE_TEST_SUITE_P(TermAndInt, Signals, ::testing::Values(SIGTERM, SIGINT));

/// The temporary name `prefix` would get from process `pid` of this host.
fs::path temporary_of(const fs::path& prefix, pid_t pid) {
  const std::string own = core::temporary_path(prefix).string();
  const std::string mine = std::string("-").append(std::to_string(::getpid())).append("-");
  return std::regex_replace(own, std::regex(mine + R"(\d+$)"), std::string("-").append(std::to_string(pid)).append("-0"));
}

TEST(StaleTemporaries, OfADeadProcessAreRemovedByTheNextRun) {
  const fs::path dir = fresh_dir("stale_tmp");
  const fs::path scene = scene_in(dir);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = temporary_of(dir / "run", dead);
  fs::create_directories(stale / "half");
  const CliResult result = run_palpate("explore " + quoted(scene) + " --duration 0.05 --out " + quoted(dir / "run"), dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(dir / "run" / "run.json"));
}

TEST(StaleTemporaries, OfALiveProcessStopTheRun) {
  const fs::path dir = fresh_dir("live_tmp");
  const fs::path scene = scene_in(dir);
  const fs::path live = temporary_of(dir / "run", ::getpid());
  fs::create_directories(live);
  const CliResult result = run_palpate("explore " + quoted(scene) + " --duration 0.05 --out " + quoted(dir / "run"), dir);
  expect_rejected(result, "process " + std::to_string(::getpid()) + " is writing this run directory", dir / "run");
  EXPECT_TRUE(fs::exists(live));
}

TEST(SweepChildren, DieWithTheSweep) {
  const fs::path dir = fresh_dir("sweep_kill");
  const fs::path scene = scene_in(dir);
  const fs::path sweep = dir / "sweep.yaml";
  std::ofstream(sweep) << "scenes: [" << scene.string() << "]\ncontrollers: [active]\nseeds: [1]\nduration_s: 30\n";
  const fs::path out = dir / "out";
  // The sweep's orphaned child is adopted by this process, which can then
  // tell its end from a zombie's wait for a reaper.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const pid_t pid = start_palpate({"sweep", sweep.string(), "--out", out.string(), "--jobs", "1"});
  ASSERT_TRUE(wait_for_entry(dir, "out").has_value());
  const std::optional<fs::path> temporary = wait_for_entry(out, "scene-active-seed1.tmp-");
  ASSERT_TRUE(temporary.has_value());
  std::smatch pid_text;
  const std::string name = temporary->filename().string();
  ASSERT_TRUE(std::regex_search(name, pid_text, std::regex(R"(-(\d+)-\d+$)")));
  const pid_t child = std::stoi(pid_text[1]);
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  EXPECT_TRUE(ends_within(child, std::chrono::seconds(10))) << "explore child " << child << " outlived its sweep";
  EXPECT_FALSE(fs::exists(*temporary));
}

}  // namespace
}  // namespace palpate::testing
