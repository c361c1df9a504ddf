#include "palpate/experiment/sweep_scheduler.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/temporary_paths.hpp"
#include "palpate/experiment/box_plots.hpp"
#include "palpate/experiment/child_process.hpp"
#include "palpate/experiment/coverage_comparison.hpp"
#include "palpate/experiment/experiment_table.hpp"
#include "palpate/experiment/html_report.hpp"
#include "palpate/experiment/mpi_world.hpp"
#include "palpate/experiment/run_scoring.hpp"
#include "palpate/experiment/sweep.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;


/// palpate evaluate (and bump) of every run not scored yet, against the
/// ground truth beside its object's mesh.
void score_runs(const std::vector<const SweepRun*>& runs, const fs::path& out) {
  for (const SweepRun* run_pointer : runs) {
    const SweepRun& run = *run_pointer;
    const fs::path dir = out / run.name;
    if (!fs::exists(dir / "run.json") || fs::exists(dir / "metrics.json")) continue;
    std::string why_not;
    const std::optional<RunScores> scores = score_run(dir, &why_not);
    if (!scores) {
      std::printf("%s: not scored (%s)\n", run.name.c_str(), why_not.c_str());
      continue;
    }
    std::printf("%s: coverage@5mm %.1f %% of %s", run.name.c_str(), 100.0 * scores->metrics.coverage.at(0.005),
                scores->region.c_str());
    if (scores->bump && scores->bump->truth) {
      const evaluate::BumpTruthComparison& truth = *scores->bump->truth;
      if (truth.center_error_m) std::printf(", bump center error %.1f mm", 1e3 * *truth.center_error_m);
      std::printf(", %s", truth.hit ? "hit" : "miss");
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

/// Starts `palpate explore` for `run`, its output going to `log`.
pid_t start_explore(const std::filesystem::path& program, const SweepRun& run, const fs::path& run_dir,
                    const fs::path& log) {
  std::vector<std::string> arguments = {"explore", run.scene.string(), "--controller", run.controller,
                                        "--seed",  std::to_string(run.seed), "--out",      run_dir.string()};
  const auto add_seconds = [&](const char* flag, const std::optional<double>& seconds) {
    if (!seconds) return;
    std::ostringstream text;
    text.precision(17);
    text << *seconds;
    arguments.insert(arguments.end(), {flag, text.str()});
  };
  add_seconds("--duration", run.duration_s);
  add_seconds("--budget", run.budget_s);
  if (run.strategy) arguments.insert(arguments.end(), {"--strategy", *run.strategy});
  // A log left by an earlier sweep's child is unlinked, not truncated: a
  // child still writing it then writes to a file nobody reads.
  std::error_code ec;
  fs::remove(log, ec);
  return start_child(program.string(), arguments, {.output = log, .directory = std::nullopt, .die_with_parent = true});
}

/// A resumed sweep may find a run of the killed one still ending (its
/// temporary removed as it dies of the parent's death): the run waits for it
/// rather than race it.
void wait_for_other_writers(const fs::path& run_dir) {
  for (int tries = 0; tries < 300 && core::clean_stale_temporaries(run_dir); ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

/// Runs `pending`, up to --jobs at once, each line of progress marked with
/// `on_process`; returns the names of the runs that failed.
std::vector<std::string> make_runs(const std::vector<const SweepRun*>& pending, const SweepOptions& arguments,
                                   const std::string& on_process) {
  std::error_code ec;
  std::map<pid_t, const SweepRun*> running;
  std::vector<std::string> failed;
  std::size_t next = 0, done = 0;
  const auto log_of = [&](const SweepRun& run) { return arguments.out / ("." + run.name + ".log"); };
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < arguments.jobs) {
      const SweepRun& run = *pending[next++];
      wait_for_other_writers(arguments.out / run.name);
      running[start_explore(arguments.explore_program, run, arguments.out / run.name, log_of(run))] = &run;
    }
    const FinishedChild child = wait_for_child();
    const auto it = running.find(child.pid);
    if (it == running.end()) continue;
    const SweepRun& run = *it->second;
    running.erase(it);
    const bool ok = child.succeeded;
    const std::string line = last_output_line(log_of(run));
    fs::remove(log_of(run), ec);
    std::printf("[%zu/%zu%s] %s: %s%s\n", ++done, pending.size(), on_process.c_str(), run.name.c_str(),
                ok ? "" : "failed: ", line.c_str());
    std::fflush(stdout);
    if (!ok) failed.push_back(run.name);
  }

  return failed;
}

/// The sweep's runs, checked as explore would, and the output directory
/// (made by process 0). Under MPI every process checks; all stop if any
/// fails, and the error is printed once: by process 0 if it failed, else by
/// each process that did.
std::vector<SweepRun> prepare_sweep(const SweepOptions& arguments, const MpiWorld* mpi) {
  std::vector<SweepRun> runs;
  std::exception_ptr failure;
  try {
    runs = sweep_runs(load_sweep(arguments.sweep));
    std::error_code ec;
    if (fs::exists(arguments.out, ec) && !fs::is_directory(arguments.out, ec))
      throw core::InputError(arguments.out, "exists and is not a directory");
    if (!mpi || mpi->rank() == 0) fs::create_directories(arguments.out);
  } catch (const core::InputError&) {
    failure = std::current_exception();
  }
  if (!mpi) {
    if (failure) std::rethrow_exception(failure);
    return runs;
  }
  if (mpi->sum(failure ? 1 : 0) == 0) return runs;
  const bool first_failed = mpi->first_process_value(static_cast<bool>(failure));
  if (failure && (mpi->rank() == 0 || !first_failed)) std::rethrow_exception(failure);
  throw ReportedByAnotherProcess{2};
}

}  // namespace

void run_sweep(const SweepOptions& arguments) {
  core::require_at_least(arguments.jobs, 1, "SweepOptions::jobs");
  std::optional<MpiWorld> mpi;
  if (arguments.mpi) mpi.emplace();
  const int rank = mpi ? mpi->rank() : 0, processes = mpi ? mpi->size() : 1;
  // Every run is checked as explore would before the output directory is made.
  const std::vector<SweepRun> runs = prepare_sweep(arguments, mpi ? &*mpi : nullptr);

  // Split on the sweep's list, not on what is left to run: each process
  // decides alone, and a run another process just finished is not taken twice.
  std::vector<const SweepRun*> mine, pending;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % processes) == rank) mine.push_back(&runs[i]);
  for (const SweepRun* run : mine) {
    if (fs::exists(arguments.out / run->name / "run.json")) {
      std::printf("%s: kept (already run)\n", run->name.c_str());
    } else {
      pending.push_back(run);
    }
  }
  std::fflush(stdout);
  const std::string on_process =
      mpi ? " on process " + std::to_string(rank) + " of " + std::to_string(processes) : std::string();

  std::vector<std::string> failed;
  try {
    failed = make_runs(pending, arguments, on_process);
    if (arguments.score) score_runs(mine, arguments.out);
  } catch (const std::exception& e) {
    if (!mpi) throw;
    // This process's failure alone: the others would wait for it forever.
    const int exit_code = arguments.report_failure(e);
    std::cerr.flush();
    mpi->abort(exit_code);
  }
  // Every process is done once each has counted its own.
  const long total_failed = mpi ? mpi->sum(static_cast<long>(failed.size())) : static_cast<long>(failed.size());
  const long total_pending = mpi ? mpi->sum(static_cast<long>(pending.size())) : static_cast<long>(pending.size());
  if (rank != 0) {
    if (total_failed > 0) throw ReportedByAnotherProcess{1};
    return;
  }

  std::vector<ReportedRun> records;
  for (const SweepRun& run : runs)
    if (fs::exists(arguments.out / run.name / "run.json")) records.push_back(read_reported_run(arguments.out / run.name));
  core::write_file_atomically(arguments.out / "report.md",
                              [&](std::ostream& out) { out << report_markdown(records); });
  core::write_file_atomically(arguments.out / "runs.csv", [&](std::ostream& out) { out << runs_csv(records); });
  if (!records.empty()) {
    write_box_plots(records, arguments.out / "plots");
    write_html_report(records, arguments.out / "report.html");
  }
  std::cout << "\n" << controllers_markdown(pool_by_controller(records));
  const std::vector<ObjectCoverage> coverage = coverage_by_object_and_strategy(records);
  if (!coverage.empty()) std::cout << "\n" << coverage_markdown(coverage);
  std::cout << "\nwrote "
            << (arguments.out / "report.md").string() << ", " << (arguments.out / "runs.csv").string() << ", "
            << (arguments.out / "report.html").string() << " and " << (arguments.out / "plots").string() << "/\n";
  if (total_failed > 0) {
    std::string names;
    for (const std::string& name : failed) names += (names.empty() ? "" : ", ") + name;
    if (total_failed > static_cast<long>(failed.size())) names += (names.empty() ? "" : ", ") + std::string("and others");
    throw std::runtime_error(std::to_string(total_failed) + " of " + std::to_string(total_pending) +
                             " runs failed: " + names);
  }
}

}  // namespace palpate::experiment
