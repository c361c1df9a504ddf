// palpate report: the tables of a set of exploration runs, like the thesis'
// Table 4.3 (a column per controller, pooled over its runs), a row per run,
// and the coverage of each object per strategy; their box plots (--plots) and
// one HTML page of all of it (--html).

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "palpate/experiment/box_plots.hpp"
#include "commands.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/experiment/experiment_table.hpp"
#include "palpate/experiment/html_report.hpp"

namespace palpate::cli {
namespace {

struct ReportArguments {
  std::vector<std::filesystem::path> runs;
  std::filesystem::path out;
  std::filesystem::path csv;
  std::filesystem::path plots;
  std::filesystem::path html;
  bool views = false;
};

void run_report(const ReportArguments& arguments) {
  // Every run is read before anything is written.
  std::vector<experiment::ReportedRun> runs;
  for (const std::filesystem::path& dir : experiment::run_directories(arguments.runs)) {
    if (!std::filesystem::is_directory(dir)) throw core::InputError(dir, "not a run directory");
    runs.push_back(experiment::read_reported_run(dir));
  }
  // ... and every output checked (the plots' directory made) before the first is.
  if (!arguments.out.empty()) core::check_output_file(arguments.out);
  if (!arguments.csv.empty()) core::check_output_file(arguments.csv);
  if (!arguments.html.empty()) core::check_output_file(arguments.html);
  if (arguments.views && arguments.html.empty()) throw core::InputError(std::string("--views"), "needs --html (the page that links to the views)");
  if (!arguments.plots.empty()) experiment::make_plots_directory(arguments.plots);
  const std::string markdown = experiment::report_markdown(runs);
  std::cout << markdown;
  if (!arguments.out.empty()) {
    core::write_file_atomically(arguments.out, [&](std::ostream& out) { out << markdown; });
    std::cout << "wrote " << arguments.out.string() << "\n";
  }
  if (!arguments.csv.empty()) {
    core::write_file_atomically(arguments.csv, [&](std::ostream& out) { out << experiment::runs_csv(runs); });
    std::cout << "wrote " << arguments.csv.string() << "\n";
  }
  if (!arguments.plots.empty()) {
    experiment::write_box_plots(runs, arguments.plots);
    std::cout << "wrote " << (arguments.plots / "contacts.svg").string() << " and "
              << (arguments.plots / "max_force.svg").string() << "\n";
  }
  if (!arguments.html.empty()) {
    experiment::write_html_report(runs, arguments.html, {.write_views = arguments.views});
    if (arguments.views)
      for (const experiment::ReportedRun& run : runs) std::cout << "wrote " << (run.dir / "view.html").string() << "\n";
    std::cout << "wrote " << arguments.html.string() << "\n";
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto arguments = std::make_shared<ReportArguments>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Tables of exploration runs like the thesis' Table 4.3: contacts, max and mean force per controller "
      "(pooled over its runs) and per run, from each run directory's run.json and timeseries.csv");
  command->add_option("RUN_DIR", arguments->runs,
                      "Run directories written by palpate explore, or a sweep's output directory (its runs)")
      ->required();
  command->add_option("--out", arguments->out, "Also write the tables (Markdown) to this file");
  command->add_option("--csv", arguments->csv, "Write one CSV row per run, full precision, to this file");
  command->add_option("--plots", arguments->plots,
                      "Draw box plots of each run's contacts and max force (contacts.svg, max_force.svg, with "
                      "their data and gnuplot script) into this directory");
  command->add_option("--html", arguments->html,
                      "Write one self-contained HTML page: the tables, the box plots, each run's contacts and forces "
                      "over time, the coverage over time of scored runs, and a link to each run's view");
  command->add_flag("--views", arguments->views,
                    "With --html: also write each run's view page (RUN/view.html, as palpate view does)");
  command->callback([arguments] { run_report(*arguments); });
}

}  // namespace palpate::cli
