#include "palpate/experiment/run_figures.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "palpate/core/input_error.hpp"
#include "palpate/experiment/headless_browser.hpp"

namespace palpate::experiment {
namespace {

constexpr int kFigureWidth_px = 1600;
constexpr int kFigureHeight_px = 1200;

}  // namespace

void check_figures_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, "cannot make the figures directory (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir, ec)) throw core::InputError(dir, "is a file, not a figures directory");
}

std::vector<std::filesystem::path> write_run_figures(const std::filesystem::path& view_html,
                                                     const std::filesystem::path& dir) {
  check_figures_directory(dir);
  // The page's hash (viewer.js): figure=1 hides the controls but the colour bar.
  const std::vector<std::pair<std::string, std::string>> figures = {
      {"cloud-iso.png", "figure=1&t=end&hand=0&view=iso"},
      {"cloud-top.png", "figure=1&t=end&hand=0&view=top"},
      {"cloud-front.png", "figure=1&t=end&hand=0&view=front"},
      {"cloud-side.png", "figure=1&t=end&hand=0&view=side"},
      {"hand-iso.png", "figure=1&t=busiest&view=iso"},
  };
  // The DOM first: a page that reports an error draws no figure.
  const BrowserRun check = run_headless_browser(view_html, figures.front().second, std::nullopt);
  if (check.dom.find("data-status=\"ready\"") == std::string::npos ||
      check.dom.find("data-errors=\"0\"") == std::string::npos)
    throw std::runtime_error("the page " + view_html.string() + " did not draw without errors (open it in a browser)");
  std::vector<std::filesystem::path> written;
  for (const auto& [name, hash] : figures) {
    run_headless_browser(view_html, hash, dir / name, kFigureWidth_px, kFigureHeight_px);
    written.push_back(dir / name);
  }
  return written;
}

}  // namespace palpate::experiment
