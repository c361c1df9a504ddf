// palpate view: one self-contained HTML page replaying a run (the hand's
// links, the tactile cloud growing, the object, the occupied voxels), and
// with --figures PNG pictures of it from fixed views, drawn by headless
// Chromium.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "palpate/experiment/headless_browser.hpp"
#include "palpate/experiment/run_figures.hpp"
#include "palpate/experiment/run_view.hpp"

namespace palpate::cli {
namespace {

struct ViewArguments {
  std::filesystem::path run;
  std::filesystem::path mesh;
  std::filesystem::path out;
  std::filesystem::path figures;
};

void run_view(const ViewArguments& arguments) {
  experiment::ViewOptions options;
  if (!arguments.mesh.empty()) options.mesh = arguments.mesh;
  // Everything the figures need is there before the page is written.
  if (!arguments.figures.empty()) {
    if (!experiment::find_chromium())
      throw std::runtime_error("--figures: no chromium to draw them (install it: scripts/bootstrap)");
    experiment::check_figures_directory(arguments.figures);
  }
  const std::uintmax_t bytes = experiment::write_run_view(arguments.run, options, arguments.out);
  std::cout << "wrote " << arguments.out.string() << " (" << (bytes + 512 * 1024) / (1024 * 1024) << " MB)\n";
  if (!arguments.figures.empty()) {
    for (const std::filesystem::path& png : experiment::write_run_figures(arguments.out, arguments.figures))
      std::cout << "wrote " << png.string() << "\n";
  }
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto arguments = std::make_shared<ViewArguments>();
  CLI::App* command = app.add_subcommand(
      "view",
      "One self-contained HTML page (works offline) replaying a run: the hand's links with a time slider, the "
      "tactile cloud growing (coloured by time or force), the object, the occupied voxels; orbit, pan, zoom");
  command->add_option("RUN_DIR", arguments->run, "Run directory written by palpate explore")->required();
  command->add_option("--mesh", arguments->mesh, "Also show this reconstruction (palpate reconstruct's mesh)");
  command->add_option("--out", arguments->out, "The HTML page to write")->required();
  command->add_option("--figures", arguments->figures,
                      "Also draw PNG figures of the cloud and object from fixed views into this directory "
                      "(headless Chromium)");
  command->callback([arguments] { run_view(*arguments); });
}

}  // namespace palpate::cli
