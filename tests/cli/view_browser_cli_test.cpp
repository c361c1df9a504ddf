// palpate view's page in a real browser: headless Chromium (scripts/bootstrap
// installs it) opens the page of a short run made by palpate explore, and the
// screenshots must show something, the page must report no error, moving the
// slider (the URL's t) must move the hand, and the browser must make no
// network request for the page. Skipped only when Chromium is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "palpate/experiment/headless_browser.hpp"
#include "support/cli_run.hpp"
#include "support/png_image.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::testing::quoted;

constexpr std::uint8_t kWhite[3] = {255, 255, 255};

class ViewBrowser : public ::testing::Test {
 protected:
  // One run and its page for the suite: a 2 s run of the demo's scene (the
  // hand enters cup4 and its fingers touch the wall).
  static void SetUpTestSuite() {
    dir_ = new fs::path(palpate::testing::fresh_dir("view_browser"));
    const fs::path run = *dir_ / "run";
    const auto explore = palpate::testing::run_palpate(
        "explore " + quoted(fs::path(PALPATE_DATA_DIR) / "scenes/exp2-cup4.yaml") + " --duration 2 --out " +
            quoted(run),
        *dir_);
    ASSERT_EQ(explore.exit_code, 0) << explore.err;
    const auto view = palpate::testing::run_palpate("view " + quoted(run) + " --out " + quoted(page()), *dir_);
    ASSERT_EQ(view.exit_code, 0) << view.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  void SetUp() override {
    if (!palpate::experiment::find_chromium()) GTEST_SKIP() << "no chromium on PATH (scripts/bootstrap installs it)";
    ASSERT_TRUE(fs::exists(page()));
  }
  static fs::path page() { return *dir_ / "view.html"; }

  /// A screenshot of the page at `hash`, 800 × 600.
  static palpate::testing::RgbImage screenshot(const std::string& hash, const std::string& name) {
    const fs::path png = *dir_ / (name + ".png");
    palpate::experiment::run_headless_browser(page(), hash, png, 800, 600);
    return palpate::testing::read_png(png);
  }

  static fs::path* dir_;
};

fs::path* ViewBrowser::dir_ = nullptr;

TEST_F(ViewBrowser, TheCanvasShowsTheRunAndThePageLogsNoError) {
  const palpate::experiment::BrowserRun run = palpate::experiment::run_headless_browser(page(), "t=1.5", std::nullopt);
  // The page counts what went to console.error, uncaught errors and blocked requests.
  EXPECT_NE(run.dom.find("data-status=\"ready\""), std::string::npos) << run.log;
  EXPECT_NE(run.dom.find("data-errors=\"0\""), std::string::npos) << run.dom.substr(0, 400);
  EXPECT_EQ(run.log.find("Uncaught"), std::string::npos) << run.log;

  const palpate::testing::RgbImage image = screenshot("t=1.5", "t1.5");
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  // The middle of the canvas (clear of the panels) holds the cup and the hand,
  // not the white background alone.
  const long long drawn = palpate::testing::pixels_unlike(image, 200, 100, 600, 500, kWhite);
  EXPECT_GT(drawn, 400 * 400 / 10) << "the canvas is (nearly) blank";
}

TEST_F(ViewBrowser, MovingTheSliderMovesTheHand) {
  // Only the hand drawn (no panels, cloud or object): what differs is the hand.
  const palpate::testing::RgbImage early = screenshot("figure=1&cloud=0&object=0&t=0.2", "early");
  const palpate::testing::RgbImage late = screenshot("figure=1&cloud=0&object=0&t=1.9", "late");
  ASSERT_GT(early.width, 0);
  ASSERT_GT(palpate::testing::pixels_unlike(early, 0, 0, early.width, early.height, kWhite), 1000)
      << "no hand drawn at t = 0.2 s";
  EXPECT_GT(palpate::testing::pixels_differing(early, late), 2000) << "the hand did not move between 0.2 s and 1.9 s";
}

TEST_F(ViewBrowser, ThePageMakesNoNetworkRequest) {
  // Static: no script, style, image or link points off the page.
  const std::string html = palpate::testing::read_text(page());
  for (const char* fetch : {"src=\"http", "href=\"http", "src='http", "href='http", "url(http", "@import"})
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);

  // In the browser: every request is in Chromium's net log; the page's own
  // carry its file:// origin, the browser's background ones none.
  const fs::path net_log = *dir_ / "net.json";
  const fs::path profile = *dir_ / "profile";
  const std::string command = "timeout 120 " + palpate::experiment::find_chromium()->string() +
                              " --headless=new --no-sandbox --disable-gpu --use-gl=swiftshader "
                              "--enable-unsafe-swiftshader --no-first-run --virtual-time-budget=5000 --user-data-dir=" +
                              quoted(profile) + " --log-net-log=" + quoted(net_log) + " --dump-dom " +
                              palpate::testing::quoted(fs::path("file://" + page().string() + "#t=1")) + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const nlohmann::json log = nlohmann::json::parse(palpate::testing::read_text(net_log));
  std::map<int, std::string> names;
  for (const auto& [name, id] : log["constants"]["logEventTypes"].items()) names[id.get<int>()] = name;
  int page_requests = 0;
  std::string urls;
  for (const nlohmann::json& event : log["events"]) {
    if (names[event["type"].get<int>()] != "URL_REQUEST_START_JOB" || !event.contains("params")) continue;
    const nlohmann::json& params = event["params"];
    if (!params.contains("url")) continue;                             // the job's end
    if (params.value("initiator", "") == "not an origin") continue;  // the browser's own
    const std::string url = params.value("url", "");
    if (url.rfind("file:", 0) == 0 || url.rfind("data:", 0) == 0) continue;
    ++page_requests;
    urls += url + "\n";
  }
  EXPECT_EQ(page_requests, 0) << urls;
}

TEST_F(ViewBrowser, FiguresForPapersAreDrawnWithoutADisplay) {
  const fs::path figures = *dir_ / "figures";
  const auto result = palpate::testing::run_palpate(
      "view " + quoted(*dir_ / "run") + " --out " + quoted(*dir_ / "figures.html") + " --figures " + quoted(figures),
      *dir_);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"cloud-iso.png", "cloud-top.png", "cloud-front.png", "cloud-side.png", "hand-iso.png"}) {
    const palpate::testing::RgbImage image = palpate::testing::read_png(figures / name);
    ASSERT_EQ(image.width, 1600) << name;
    ASSERT_EQ(image.height, 1200) << name;
    // The object fills the middle of each view.
    EXPECT_GT(palpate::testing::pixels_unlike(image, 400, 300, 1200, 900, kWhite), 800 * 600 / 10) << name;
  }
}

TEST_F(ViewBrowser, PlayRunsTheReplayOn) {
  // play=1 presses play at t = 0; the browser's virtual time drives the frames.
  const palpate::experiment::BrowserRun run =
      palpate::experiment::run_headless_browser(page(), "t=0&play=1", std::nullopt);
  EXPECT_NE(run.dom.find("data-errors=\"0\""), std::string::npos) << run.dom.substr(0, 400);
  const std::size_t label = run.dom.find("<span id=\"time-label\">t = ");
  ASSERT_NE(label, std::string::npos) << run.dom;
  const double t_s = std::stod(run.dom.substr(label + std::string("<span id=\"time-label\">t = ").size()));
  EXPECT_GT(t_s, 0.0) << "the replay did not move on";
}

}  // namespace
