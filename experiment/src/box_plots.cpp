#include "palpate/experiment/box_plots.hpp"

#include <stdexcept>
#include <string>

#include "palpate/experiment/child_process.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::experiment {

void make_plots_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, "cannot make the plots directory (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir, ec)) throw core::InputError(dir, "is a file, not a plots directory");
}

void write_box_plots(const std::vector<ReportedRun>& runs, const std::filesystem::path& dir) {
  make_plots_directory(dir);
  core::write_file_atomically(dir / "box_plots.dat", [&](std::ostream& out) { out << box_plot_data(runs); });
  core::write_file_atomically(dir / "box_plots.gp",
                              [&](std::ostream& out) { out << box_plot_script(runs, "box_plots.dat"); });
  // gnuplot's notices are kept off the terminal, and its last line names the
  // problem when it fails. The log's path is absolute: gnuplot opens it after
  // changing to `dir`.
  const std::filesystem::path log = std::filesystem::absolute(dir / ".gnuplot.log");
  const ChildOptions in_dir{.output = log, .directory = dir};
  const FinishedChild gnuplot = wait_for_child(start_child("gnuplot", {"-e", "suffix='.tmp'", "box_plots.gp"}, in_dir));
  const std::string last = last_output_line(log);
  std::error_code ec;
  std::filesystem::remove(log, ec);
  if (!gnuplot.succeeded)
    throw std::runtime_error("gnuplot failed on " + (dir / "box_plots.gp").string() + " (exit " +
                             std::to_string(gnuplot.exit_code) + "): " + last);
  for (const char* svg : {"contacts.svg", "max_force.svg"})
    std::filesystem::rename(dir / (std::string(svg) + ".tmp"), dir / svg);
}

}  // namespace palpate::experiment
