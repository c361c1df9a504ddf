#pragma once
// Headless Chromium (Debian's chromium, installed by scripts/bootstrap) for
// pictures of palpate's pages without a display: WebGL through SwiftShader,
// offline (every host name unresolvable, a proxy on a closed port), a fresh
// profile per call.

#include <filesystem>
#include <optional>
#include <string>

namespace palpate::experiment {

/// The browser: $PALPATE_CHROMIUM when set, else `chromium` on PATH; absent
/// when neither is an executable file.
[[nodiscard]] std::optional<std::filesystem::path> find_chromium();

struct BrowserRun {
  /// What the browser wrote on stderr and stdout: its log, with the page's
  /// console messages as lines holding "CONSOLE".
  std::string log;
  /// --dump-dom: the page's DOM once its scripts ran; else empty.
  std::string dom;
};

/// Loads file://PAGE#HASH in a window of width × height px, lets its scripts
/// run (up to 3 s of virtual time), then writes a PNG screenshot to `png`
/// (atomically) when one is given, or dumps the DOM when not. Throws
/// std::runtime_error when the browser is missing, fails, or writes no picture.
BrowserRun run_headless_browser(const std::filesystem::path& page, const std::string& hash,
                                const std::optional<std::filesystem::path>& png, int width_px = 1200,
                                int height_px = 800);

}  // namespace palpate::experiment
