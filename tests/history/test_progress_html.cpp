// progress.html: the charts' titles, axes with units, legends, one dot per value, gaps where a
// session has none, and nothing fetched from outside the page.
#include <doctest/doctest.h>

#include "armtracker/history/progress_html.hpp"
#include "cli/cli_support.hpp"
#include "history/history_support.hpp"

using armtracker::test::reachSession;
using armtracker::test::TempDir;
namespace history = armtracker::history;
namespace exercise = armtracker::exercise;

namespace {

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The text of the svg element whose <title> is `title`.
std::string chart(const std::string& html, const std::string& title) {
  const std::size_t at = html.find("<title>" + title + "</title>");
  REQUIRE(at != std::string::npos);
  const std::size_t begin = html.rfind("<svg", at);
  return html.substr(begin, html.find("</svg>", at) - begin);
}

std::vector<history::SessionRecord> sessions() {
  std::vector<history::SessionRecord> s;
  s.push_back(reachSession("P-1", "2024-01-01T09:00:00Z", 3));  // flexion 103, reach mean 0.75 s
  history::SessionRecord old = reachSession("P-1", "2024-01-02T09:00:00Z", 0);
  old.kind = exercise::ExerciseKind::kRangeOfMotion;
  old.score = 12;
  old.details.reset();  // recorded by schema version 1: a gap in the angle and reach charts
  s.push_back(old);
  s.push_back(reachSession("P-1", "2024-01-03T09:00:00Z", 5));  // flexion 105, reach mean 1.5 s, slowest 2.5 s
  history::SessionRecord rom = reachSession("P-1", "2024-01-04T09:00:00Z", 0);
  rom.kind = exercise::ExerciseKind::kRangeOfMotion;
  rom.score = 30;
  rom.details->flexion_max_deg = 172.0;
  s.push_back(rom);
  return s;
}

}  // namespace

TEST_CASE("progress page: three charts with titles, units, legends and one dot per value") {
  const std::string html = history::progressHtml("P-1", sessions());
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(occurrences(html, "<svg") == 3);
  CHECK(occurrences(html, "http") == 0);   // no external URL, no xmlns needed inline in HTML5
  CHECK(occurrences(html, "src=") == 0);
  CHECK(occurrences(html, "<script") == 0);
  CHECK(occurrences(html, "<link") == 0);

  const std::string rom = chart(html, "Range of motion maxima");
  CHECK(occurrences(rom, ">angle (deg)</text>") == 1);
  CHECK(occurrences(rom, ">session (date, oldest to newest)</text>") == 1);
  for (const char* name : {"shoulder flexion", "shoulder extension", "shoulder abduction", "elbow flexion"}) {
    CAPTURE(name);
    CHECK(occurrences(rom, std::string(">") + name + "</text>") == 1);  // the legend
    CHECK(occurrences(rom, std::string("<title>") + name + ": ") == 3);  // the version 1 session has none
  }
  CHECK(occurrences(rom, "<title>shoulder flexion: 172.0</title>") == 1);
  // Four series, each broken by the version 1 session into a one-point and a two-point line.
  CHECK(occurrences(rom, "<polyline") == 8);
  // The top tick covers the largest value: 172 deg on a 50-deg step ends at 200.
  CHECK(occurrences(rom, ">200.0</text>") == 1);
  CHECK(occurrences(rom, ">2024-01-04</text>") == 1);

  const std::string reach = chart(html, "Reach times");
  CHECK(occurrences(reach, ">reach time (s)</text>") == 1);
  CHECK(occurrences(reach, "<title>mean reach time: 0.8</title>") == 1);  // (0.5 + 1.0) / 2
  CHECK(occurrences(reach, "<title>slowest reach time: 2.5</title>") == 1);  // target 5 of the second reach session
  CHECK(occurrences(reach, "<circle") == 4);  // two reach sessions, two series

  const std::string scores = chart(html, "Scores");
  CHECK(occurrences(scores, ">score (points)</text>") == 1);
  CHECK(occurrences(scores, "<title>rom: 12.0</title>") == 1);
  CHECK(occurrences(scores, "<title>rom: 30.0</title>") == 1);
  CHECK(occurrences(scores, "<title>reach: ") == 2);
  CHECK(occurrences(scores, "<title>path: ") == 0);
  // Every session's line below the charts.
  for (const auto& r : sessions()) CHECK(occurrences(html, history::sessionLine(r)) == 1);
}

TEST_CASE("progress page: a chart without values says so, and the file is written whole") {
  TempDir dir;
  history::SessionRecord rom = reachSession("P-1", "2024-01-04T09:00:00Z", 0);
  rom.kind = exercise::ExerciseKind::kRangeOfMotion;
  const auto file = dir / "progress.html";
  history::writeProgressHtml(file, "P-1", {rom});
  const std::string html = armtracker::test::fileBytes(file);
  CHECK(html == history::progressHtml("P-1", {rom}));
  CHECK(occurrences(chart(html, "Reach times"), "no sessions with these values") == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "progress.html.tmp"));
  CHECK_THROWS_WITH_AS(history::writeProgressHtml(dir / "no-such-dir" / "progress.html", "P-1", {rom}),
                       ((dir / "no-such-dir" / "progress.html").string() +
                        ": cannot write the progress page, expected a writable directory").c_str(),
                       history::HistoryError);
}
