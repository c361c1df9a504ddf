#pragma once
// Running a sweep: every scene × controller × strategy × seed of a sweep file, each as
// its own `palpate explore` process (up to `jobs` at once) into OUT/NAME,
// then OUT/report.md, OUT/runs.csv, OUT/report.html and OUT/plots/ (palpate
// report's tables, page and box plots of them all).
//
// A run whose directory already holds a run.json is kept, so an interrupted
// sweep resumes where it stopped. With `mpi`, under mpirun, process r of N
// takes runs r, r + N, … of the sweep's list (each up to `jobs` at once), and
// process 0 writes the report once all are done; the sweep, its scenes and
// OUT must be at the same paths for all of them (a shared file system).

#include <exception>
#include <filesystem>
#include <functional>

namespace palpate::experiment {

struct SweepOptions {
  std::filesystem::path sweep;
  std::filesystem::path out;
  /// Runs at once per process, ≥ 1.
  int jobs = 1;
  /// Also score each run (score_run) and report its scores.
  bool score = false;
  bool mpi = false;
  /// The program run as `PROGRAM explore …` for each run (palpate itself).
  std::filesystem::path explore_program;
  /// Under MPI, a failure of this process alone is printed by this (the
  /// caller's one error line) before the job is aborted with its exit code.
  std::function<int(const std::exception&)> report_failure;
};

/// Runs the sweep. Every run is checked as explore would (sweep_runs) before
/// OUT is made: a bad sweep or scene throws core::InputError and writes
/// nothing. Runs that fail are reported at the end by a std::runtime_error
/// naming them, after the report is written. Under MPI, a process whose error
/// another process printed throws ReportedByAnotherProcess.
void run_sweep(const SweepOptions& options);

}  // namespace palpate::experiment
