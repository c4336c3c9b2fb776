// report.html and report.pdf as a reader gets them: the HTML parsed for its charts' titles and
// axis labels and for anything it would fetch, then rendered by headless Chromium; the PDF
// rendered by poppler's pdftoppm. Both renderers are optional: without them the rendering
// checks skip with a message.
#include <doctest/doctest.h>
#include <stb/stb_image.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "armtracker/exercise_report/report.hpp"
#include "cli/cli_support.hpp"
#include "exercise/sim_support.hpp"

namespace ex = armtracker::exercise;
namespace rep = armtracker::exercise_report;
using armtracker::test::runCommand;
using armtracker::test::shellQuoted;
using armtracker::test::TempDir;

namespace {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool toolPresent(const char* name) { return runCommand(std::string("command -v ") + name).status == 0; }

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  // Pixels in rows [y0, y1) for which pred(r, g, b) holds.
  template <typename Pred>
  int count(int y0, int y1, Pred pred) const {
    int n = 0;
    for (int y = y0; y < std::min(y1, height); ++y) {
      for (int x = 0; x < width; ++x) {
        const unsigned char* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
        n += pred(p[0], p[1], p[2]) ? 1 : 0;
      }
    }
    return n;
  }
};

Image loadPng(const std::filesystem::path& file) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(file.c_str(), &image.width, &image.height, &channels, 4);
  REQUIRE_MESSAGE(data != nullptr, file.string());
  image.rgba.assign(data, data + static_cast<std::size_t>(image.width) * image.height * 4);
  stbi_image_free(data);
  return image;
}

// Dark text (and lines) on the white page: all channels below 90.
bool dark(int r, int g, int b) { return r < 90 && g < 90 && b < 90; }
bool nonWhite(int r, int g, int b) { return r < 235 || g < 235 || b < 235; }
// The abduction curve's Okabe-Ito green (0, 158, 115), anti-aliased.
bool green(int r, int g, int b) { return r < 60 && g > 120 && g < 190 && b > 80 && b < 150; }

// A tracked abduction session (abduction counted, so its chart is the first) written with a
// patient name that needs escaping in HTML.
ex::ExerciseSession abductionSession() {
  const auto run = armtracker::test::simulateMotion(armtracker::sim::Motion::kShoulderAbduction, 12.0, 3);
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kRangeOfMotion;
  config.movement = ex::RomMovement::kShoulderAbduction;
  return armtracker::test::runTracked(run.recording, config);
}

// Only the wrist matters to reach and path; the upper arm stays in the T-pose (identity).
ex::ExerciseInput wristAt(double t, const Eigen::Vector3d& wrist) {
  ex::ExerciseInput in;
  in.t_s = t;
  in.wrist_G_m = wrist;
  return in;
}

const rep::ReportInfo kInfo{"P-0042", "Anna <Müller> & Co", "2024-05-02 14:30", "abd.csv"};

}  // namespace

TEST_CASE("report html: self-contained, every chart titled with labelled axes and units, ids unique") {
  TempDir dir;
  rep::writeReport(dir / "rom", abductionSession(), kInfo);
  const std::string html = readText(dir / "rom" / "report.html");
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  // The facts of the session, the patient's name escaped.
  CHECK(html.find("Anna &lt;Müller&gt; &amp; Co (ID P-0042)") != std::string::npos);
  CHECK(html.find("2024-05-02 14:30") != std::string::npos);
  CHECK(html.find("right arm") != std::string::npos);
  CHECK(html.find("2 of 3") == std::string::npos);  // level 1
  CHECK(html.find("1 of 3") != std::string::npos);
  CHECK(html.find("of 100 points") != std::string::npos);
  CHECK(html.find("180°") != std::string::npos);  // a normal range in the table

  // Nothing fetched: no URL of any kind, no src, every href a reference inside the page.
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  const std::regex href(R"(href="([^"]*)\")");
  int hrefs = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), href); it != std::sregex_iterator(); ++it, ++hrefs) {
    CHECK_MESSAGE((*it)[1].str().rfind('#', 0) == 0, (*it)[1].str());
  }
  CHECK(hrefs > 100);  // the charts' glyphs: text is drawn, not left to the browser's fonts
  const std::regex url(R"(url\(([^)]*)\))");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), url); it != std::sregex_iterator(); ++it) {
    CHECK_MESSAGE((*it)[1].str().rfind('#', 0) == 0, (*it)[1].str());
  }
  // Five inline charts (three angle charts, two views, no reach or path chart); cairo numbers
  // each SVG's glyphs from 0, so without the per-chart prefix the ids would repeat and every
  // chart would show the first one's glyphs.
  std::set<std::string> ids;
  const std::regex id(R"( id="([^"]*)\")");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id); it != std::sregex_iterator(); ++it) {
    CHECK_MESSAGE(ids.insert((*it)[1].str()).second, "id repeated: " << (*it)[1].str());
  }
  const std::regex svg("<svg ");
  CHECK(std::distance(std::sregex_iterator(html.begin(), html.end(), svg), std::sregex_iterator()) == 5);
  for (const char* text :
       {"<title>Shoulder abduction (+) and adduction (−) over time</title>",
        "<title>Shoulder flexion (+) and extension (−) over time</title>", "<title>Elbow flexion over time</title>",
        "<title>Wrist path seen from above (frame G)</title>", "<title>Wrist path seen from the side (frame G)</title>",
        "horizontal axis: time since the exercise began (s); vertical axis: angle (°)",
        "horizontal axis: x, to the right (m); vertical axis: y, forward (m)",
        "horizontal axis: y, forward (m); vertical axis: z, up (m)"}) {
    CHECK_MESSAGE(html.find(text) != std::string::npos, text);
  }
  CHECK(html.find("Reach time per target") == std::string::npos);
  // A print style for A4.
  CHECK(html.find("@page { size: A4") != std::string::npos);
  CHECK(html.find("@media print") != std::string::npos);
}

TEST_CASE("report html: a reach session has the reach-time chart, a path session the deviation chart") {
  TempDir dir;
  ex::ExerciseConfig config;
  config.kind = ex::ExerciseKind::kReach;
  ex::ExerciseSession reach(config);
  reach.update(wristAt(0.0, Eigen::Vector3d(0, 0, -0.55)));
  rep::writeReport(dir / "reach", reach, {});
  const std::string r = readText(dir / "reach" / "report.html");
  CHECK(r.find("<title>Reach time per target</title>") != std::string::npos);
  CHECK(r.find("vertical axis: reach time (s)") != std::string::npos);
  CHECK(r.find("of 800 points") != std::string::npos);
  CHECK(r.find("not given") != std::string::npos);  // no patient, no date

  config.kind = ex::ExerciseKind::kPathFollowing;
  ex::ExerciseSession path(config);
  path.update(wristAt(0.0, Eigen::Vector3d(0, 0.3, -0.1)));
  rep::writeReport(dir / "path", path, {});
  const std::string p = readText(dir / "path" / "report.html");
  CHECK(p.find("<title>Wrist deviation from the path over time</title>") != std::string::npos);
  CHECK(p.find("vertical axis: deviation (mm)") != std::string::npos);
  CHECK(p.find("Reach time per target") == std::string::npos);
}

TEST_CASE("report html: headless Chromium renders the title and the first chart") {
  if (!toolPresent("chromium")) {
    MESSAGE("skipped: chromium is absent (apt-get install chromium)");
    return;
  }
  TempDir dir;
  rep::writeReport(dir / "rom", abductionSession(), kInfo);
  const std::filesystem::path shot = dir / "report.png";
  const auto r = runCommand("timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --screenshot=" +
                            shellQuoted(shot.string()) + " --window-size=1200,1600 " +
                            shellQuoted("file://" + (dir / "rom" / "report.html").string()));
  CAPTURE(r.output);
  REQUIRE(std::filesystem::exists(shot));
  const Image image = loadPng(shot);
  REQUIRE(image.width == 1200);
  REQUIRE(image.height == 1600);
  MESSAGE("report screenshot: " << image.count(0, 1600, nonWhite) << " non-white pixels, "
                                << image.count(0, 60, dark) << " dark in the top 60 rows");
  // Not blank: text, table rules and charts cover several percent of the page.
  CHECK(image.count(0, 1600, nonWhite) > 1200 * 1600 / 50);
  // The 17 pt bold title in the top rows (an unstyled or empty page has none there).
  CHECK(image.count(0, 60, dark) > 800);
  // The inline SVG drawn: the abduction curve (the first chart, within the first 1600 rows).
  CHECK(image.count(0, 1600, green) > 300);
}

TEST_CASE("report pdf: pdftoppm renders A4 pages with the title and the charts") {
  if (!toolPresent("pdftoppm")) {
    MESSAGE("skipped: pdftoppm is absent (apt-get install poppler-utils)");
    return;
  }
  TempDir dir;
  rep::writeReport(dir / "rom", abductionSession(), kInfo);
  const std::string pdf = readText(dir / "rom" / "report.pdf");
  CHECK(pdf.rfind("%PDF-", 0) == 0);
  const auto r = runCommand("pdftoppm -png -r 50 " + shellQuoted((dir / "rom" / "report.pdf").string()) + " " +
                            shellQuoted((dir / "page").string()));
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  std::vector<Image> pages;
  for (int i = 1; std::filesystem::exists(dir / ("page-" + std::to_string(i) + ".png")); ++i) {
    pages.push_back(loadPng(dir / ("page-" + std::to_string(i) + ".png")));
  }
  REQUIRE(!pages.empty());
  MESSAGE(pages.size() << " pages");
  // A4 at 50 dpi: 413.4 × 584.6 px, which pdftoppm rounds up.
  CHECK(pages[0].width == 414);
  CHECK(pages[0].height == 585);
  // The title in the top 60 of 585 rows, below the 15 mm margin (30 rows).
  CHECK(pages[0].count(0, 60, dark) > 150);
  int green_pixels = 0;
  for (const Image& page : pages) {
    CHECK(page.count(0, page.height, nonWhite) > page.width * page.height / 50);  // no blank page
    green_pixels += page.count(0, page.height, green);
  }
  CHECK(green_pixels > 100);  // the abduction curve
}
