#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/cli_support.hpp"

using armtracker::test::run;
using armtracker::test::TempDir;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("cli exercise: scores a simulated recording end to end") {
  TempDir dir;
  const std::string rec = (dir / "abd.csv").string();
  REQUIRE(run("simulate --motion shoulder_abduction --seconds 14 --seed 2 --out " + rec).status == 0);
  const auto r = run("exercise rom --movement shoulder_abduction --patient P-17 --patient-name 'Jo Bloggs' --replay " + rec +
                     " --report " + (dir / "rom").string());
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(contains(r.output, "exercise rom, level 1"));
  CHECK(contains(r.output, "of 100"));
  CHECK(contains(r.output, "shoulder abduction"));
  std::ifstream in(dir / "rom" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  // Seed 2's abduction peaks near 162° (via-poses, test_range_of_motion); 3° tolerance.
  CHECK(j["range_of_motion"]["shoulder_abduction"]["max_deg"].get<double>() > 155.0);
  CHECK(j["repetitions"].get<int>() >= 3);
  CHECK(contains(r.output, std::to_string(j["repetitions"].get<int>()) + " repetitions"));
  CHECK(std::filesystem::file_size(dir / "rom" / "plot.png") > 1000);
  CHECK(j["patient"]["id"] == "P-17");
  CHECK(j["patient"]["name"] == "Jo Bloggs");
  CHECK(j["score_max"] == 100);
  CHECK(std::regex_match(j["date"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d)")));
  std::ifstream html_in(dir / "rom" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  CHECK(contains(html, "Jo Bloggs (ID P-17)"));
  CHECK(contains(html, "abd.csv"));
  CHECK(std::filesystem::file_size(dir / "rom" / "report.pdf") > 1000);

  for (const std::string name : {"reach --level 3 --seed 9", "path --shape figure_eight --level 2"}) {
    const auto e = run("exercise " + name + " --replay " + rec + " --report " + (dir / "other").string());
    CAPTURE(e.output);
    CHECK(e.status == 0);
    CHECK(std::filesystem::exists(dir / "other" / "samples.csv"));
  }
}

TEST_CASE("cli exercise: bad input gives a clear message and exit 2") {
  TempDir dir;
  const std::string rec = (dir / "rec.csv").string();
  REQUIRE(run("simulate --motion reach_forward --seconds 4 --out " + rec).status == 0);
  const std::string report = " --report " + (dir / "out").string();
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"exercise jump --replay " + rec + report, "exercise 'jump' is unknown, expected reach, rom or path"},
      {"exercise rom --replay " + (dir / "missing.csv").string() + report, "missing.csv"},
      {"exercise rom --replay " + rec + " --report " + dir.write("file.txt", "x").string() + "/sub",
       "cannot create the report directory"},
      {"exercise rom --level 4 --replay " + rec + report, "--level: expected a whole number in [1, 3]"},
      {"exercise path --shape square --replay " + rec + report, "path shape 'square' is unknown"},
      {"exercise reach --movement elbow_flexion --replay " + rec + report, "--movement goes with the rom exercise"},
      {"exercise rom --movement knee --replay " + rec + report, "movement 'knee' is unknown"},
      {"exercise rom --replay " + rec, "--report"},
      {"exercise --replay " + rec + report, "exercise is required"},
      {"exercise rom --replay " + dir.write("bad.csv", "t,gyr_x\n0,abc\n").string() + report, "bad.csv"},
      {"exercise rom --patient ' ' --replay " + rec + report, "--patient: patient ID ' ': expected 1 to 64 of A-Z a-z 0-9 . _ -"},
      {"exercise rom --patient-name '' --replay " + rec + report, "--patient-name: expected a non-blank value, got ''"},
  };
  for (const Case& c : cases) {
    const auto r = run(c.args);
    CAPTURE(c.args);
    CAPTURE(r.output);
    CHECK(r.status == 2);
    CHECK(contains(r.output, c.message));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
  const auto help = run("exercise --help");
  CHECK(help.status == 0);
  CHECK(contains(help.output, "Usage: armtracker exercise"));
  for (const char* option : {"reach|rom|path", "--replay REC.csv", "--report DIR", "--level 1|2|3", "--patient ID", "--db FILE",
                             "--patient-name NAME", "--lever-arm on|off"}) {
    CAPTURE(option);
    CHECK(contains(help.output, option));
  }
}
