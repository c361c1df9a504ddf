#include "palpate/experiment/gnuplot.hpp"

#include <stdexcept>

#include "palpate/experiment/child_process.hpp"

namespace palpate::experiment {

std::string gnuplot_string(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

void run_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::vector<std::string>& outputs) {
  // gnuplot's notices are kept off the terminal, and its last line names the
  // problem when it fails. The log's path is absolute: gnuplot opens it after
  // changing to `dir`.
  const std::filesystem::path log = std::filesystem::absolute(dir / ".gnuplot.log");
  const ChildOptions in_dir{.output = log, .directory = dir};
  const FinishedChild gnuplot = wait_for_child(start_child("gnuplot", {"-e", "suffix='.tmp'", script}, in_dir));
  const std::string last = last_output_line(log);
  std::error_code ec;
  std::filesystem::remove(log, ec);
  if (!gnuplot.succeeded)
    throw std::runtime_error("gnuplot failed on " + (dir / script).string() + " (exit " +
                             std::to_string(gnuplot.exit_code) + "): " + last);
  for (const std::string& output : outputs) std::filesystem::rename(dir / (output + ".tmp"), dir / output);
}

}  // namespace palpate::experiment
