// palpate sweep: every scene × controller × strategy × seed of a sweep file, resumable,
// on one machine or under MPI (experiment::run_sweep), then the report.

#include <memory>

#include "commands.hpp"
#include "option_table.hpp"
#include "palpate/experiment/child_process.hpp"
#include "palpate/experiment/sweep_scheduler.hpp"

namespace palpate::cli {

void add_sweep_command(CLI::App& app) {
  auto arguments = std::make_shared<experiment::SweepOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Run every scene × controller × strategy × seed of a sweep file (data/sweeps/) into "
      "OUT/<scene>-<controller>[-<strategy>]-seed<N>, "
      "keeping runs already there, then write OUT/report.md, OUT/runs.csv, OUT/report.html and OUT/plots/ (palpate "
      "report's tables, HTML page and box plots)");
  OptionTable table(command);
  command->add_option("SWEEP", arguments->sweep, "Sweep file (YAML: scenes, controllers, strategies, seeds, duration_s, budget_s)")
      ->required();
  command->add_option("--out", arguments->out, "Output directory of the runs and the report")->required();
  table.add("--jobs", arguments->jobs, "SweepOptions::jobs", "Runs at once, each a process")->capture_default_str();
  command->add_flag("--score", arguments->score,
                    "Also score each run (palpate evaluate, and palpate bump for an object with a bump) against "
                    "the ground-truth YAML beside its object's mesh, on its own region (the cups' inside, the table's top), else "
                    "its exposed surface: RUN/metrics.json, "
                    "RUN/bump.json, and their columns in the report");
  command->add_flag("--mpi", arguments->mpi,
                    "Share the runs among the processes of an MPI job (mpirun -np N palpate sweep … --mpi): "
                    "process r takes runs r, r + N, … (up to --jobs at once), process 0 writes the report; the "
                    "sweep file, its scenes and OUT must be at the same paths for every process");
  table.on_run([arguments] {
    arguments->explore_program = experiment::own_executable();
    arguments->report_failure = print_failure;
    experiment::run_sweep(*arguments);
  });
}

}  // namespace palpate::cli
