// palpate sweep: run every scene × controller × seed of a sweep file, each as
// its own `palpate explore` process (up to --jobs at once) into OUT/NAME, then
// write OUT/report.md and OUT/runs.csv (palpate report's tables of them all).
// A run whose directory already holds a run.json is kept, so an interrupted
// sweep resumes where it stopped.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/experiment_table.hpp"
#include "palpate/sim/sweep.hpp"

extern char** environ;

namespace palpate::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArguments {
  fs::path sweep;
  fs::path out;
  int jobs = 1;
};

/// The last non-empty line of a file (a run's summary, or its error).
std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    const std::size_t end = line.find_last_not_of(" \r\t");
    if (end != std::string::npos) last = line.substr(0, end + 1);
  }
  // A progress line rewritten in place ends at its last carriage return.
  const std::size_t cr = last.find_last_of('\r');
  if (cr != std::string::npos) last = last.substr(cr + 1);
  return last.substr(std::min(last.size(), last.find_first_not_of(" \t")));
}

/// Starts `palpate explore` for `run`, its output going to `log`.
pid_t start_explore(const sim::SweepRun& run, const fs::path& run_dir, const fs::path& log) {
  std::vector<std::string> words = {"palpate",      "explore", run.scene.string(), "--controller", run.controller,
                                    "--seed",       std::to_string(run.seed),      "--out",        run_dir.string()};
  if (run.duration_s) {
    std::ostringstream duration;
    duration.precision(17);
    duration << *run.duration_s;
    words.insert(words.end(), {"--duration", duration.str()});
  }
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start palpate explore for " + run.name + ": " + std::strerror(error));
  return pid;
}

void run_sweep(const SweepArguments& arguments) {
  // Every scene is read and checked before the output directory is made.
  const sim::Sweep sweep = sim::load_sweep(arguments.sweep);
  const std::vector<sim::SweepRun> runs = sim::sweep_runs(sweep);
  std::error_code ec;
  if (fs::exists(arguments.out, ec) && !fs::is_directory(arguments.out, ec))
    throw core::InputError(arguments.out, "exists and is not a directory");
  fs::create_directories(arguments.out);

  std::vector<const sim::SweepRun*> pending;
  for (const sim::SweepRun& run : runs) {
    if (fs::exists(arguments.out / run.name / "run.json")) {
      std::printf("%s: kept (already run)\n", run.name.c_str());
    } else {
      pending.push_back(&run);
    }
  }
  std::fflush(stdout);

  std::map<pid_t, const sim::SweepRun*> running;
  std::vector<std::string> failed;
  std::size_t next = 0, done = 0;
  const auto log_of = [&](const sim::SweepRun& run) { return arguments.out / ("." + run.name + ".log"); };
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < arguments.jobs) {
      const sim::SweepRun& run = *pending[next++];
      running[start_explore(run, arguments.out / run.name, log_of(run))] = &run;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const sim::SweepRun& run = *it->second;
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const std::string line = last_line(log_of(run));
    fs::remove(log_of(run), ec);
    std::printf("[%zu/%zu] %s: %s%s\n", ++done, pending.size(), run.name.c_str(), ok ? "" : "failed: ", line.c_str());
    std::fflush(stdout);
    if (!ok) failed.push_back(run.name);
  }

  std::vector<evaluate::RunRecord> records;
  for (const sim::SweepRun& run : runs)
    if (fs::exists(arguments.out / run.name / "run.json")) records.push_back(evaluate::read_run_record(arguments.out / run.name));
  const std::string markdown = evaluate::controllers_markdown(evaluate::pool_by_controller(records)) + "\n" +
                               evaluate::runs_markdown(records);
  core::write_file_atomically(arguments.out / "report.md", [&](std::ostream& out) { out << markdown; });
  core::write_file_atomically(arguments.out / "runs.csv", [&](std::ostream& out) { out << evaluate::runs_csv(records); });
  std::cout << "\n" << evaluate::controllers_markdown(evaluate::pool_by_controller(records)) << "\nwrote "
            << (arguments.out / "report.md").string() << " and " << (arguments.out / "runs.csv").string() << "\n";
  if (!failed.empty()) {
    std::string names;
    for (const std::string& name : failed) names += (names.empty() ? "" : ", ") + name;
    throw std::runtime_error(std::to_string(failed.size()) + " of " + std::to_string(pending.size()) +
                             " runs failed: " + names);
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto arguments = std::make_shared<SweepArguments>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Run every scene × controller × seed of a sweep file (data/sweeps/) into OUT/<scene>-<controller>-seed<N>, "
      "keeping runs already there, then write OUT/report.md and OUT/runs.csv (palpate report's tables)");
  command->add_option("SWEEP", arguments->sweep, "Sweep file (YAML: scenes, controllers, seeds, duration_s)")
      ->required();
  command->add_option("--out", arguments->out, "Output directory of the runs and the report")->required();
  command->add_option("--jobs", arguments->jobs, "Runs at once, each a process")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->callback([arguments] { run_sweep(*arguments); });
}

}  // namespace palpate::cli
