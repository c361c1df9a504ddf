#pragma once
// Figures of a run for papers: PNG pictures of its view page (run_view.hpp)
// from fixed views, drawn without a display by headless Chromium
// (headless_browser.hpp): the tactile cloud, coloured by time, and the
// semi-transparent object from four sides, and the hand at the step with
// the most contacts.

#include <filesystem>
#include <vector>

namespace palpate::experiment {

/// Makes DIR (and its parents). Throws core::InputError naming DIR when it
/// cannot be made or a file is in its place.
void check_figures_directory(const std::filesystem::path& dir);

/// Draws the page `view_html` (palpate view's) into DIR: cloud-iso.png,
/// cloud-top.png, cloud-front.png, cloud-side.png (the cloud and the object,
/// no hand) and hand-iso.png (the hand and its contacts at the step with the
/// most contacts, the cloud up to then), 1600 × 1200 px
/// each, written atomically; returns their paths. Throws std::runtime_error
/// when the browser is missing or fails, or the page reports an error.
std::vector<std::filesystem::path> write_run_figures(const std::filesystem::path& view_html,
                                                     const std::filesystem::path& dir);

}  // namespace palpate::experiment
