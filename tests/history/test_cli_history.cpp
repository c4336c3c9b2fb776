// `armtracker exercise --patient` records sessions and `armtracker history` lists them and
// writes progress.html, end to end; bad databases stop with the file named and exit 2.
#include <doctest/doctest.h>

#include <sstream>

#include "cli/cli_support.hpp"
#include "history/history_support.hpp"

using armtracker::test::fileBytes;
using armtracker::test::RawDb;
using armtracker::test::run;
using armtracker::test::TempDir;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("cli history: exercise --patient records sessions that history lists and charts") {
  TempDir dir;
  const std::string rec = (dir / "abd.csv").string();
  REQUIRE(run("simulate --motion shoulder_abduction --seconds 14 --seed 2 --out " + rec).status == 0);
  const std::string db = (dir / "db" / "h.sqlite").string();
  const auto rom = run("exercise rom --movement shoulder_abduction --replay " + rec + " --report " + (dir / "r1").string() +
                       " --patient P-9 --db " + db);
  CAPTURE(rom.output);
  REQUIRE(rom.status == 0);
  CHECK(contains(rom.output, "session 1 of patient P-9 recorded in " + db));
  const auto reach = run("exercise reach --level 2 --replay " + rec + " --report " + (dir / "r2").string() +
                         " --patient P-9 --db " + db);
  REQUIRE(reach.status == 0);
  // Another patient's session stays out of P-9's history.
  REQUIRE(run("exercise path --replay " + rec + " --report " + (dir / "r3").string() + " --patient Q-1 --db " + db).status == 0);

  const auto h = run("history --patient P-9 --db " + db + " --out " + (dir / "progress").string());
  CAPTURE(h.output);
  REQUIRE(h.status == 0);
  const auto lines = linesStartingWith(h.output, "20");  // the sessions' UTC times
  REQUIRE(lines.size() == 2);
  CHECK(contains(lines[0], "  rom    level 1"));  // oldest first
  CHECK(contains(lines[0], "repetitions of shoulder_abduction"));
  CHECK(contains(lines[1], "  reach  level 2"));
  CHECK(contains(lines[1], "touched"));
  CHECK(contains(h.output, "patient P-9: 2 sessions in " + db));
  // The rom line's abduction maximum is the one the report's summary.json holds.
  RawDb raw(db);
  char abduction[32];
  std::snprintf(abduction, sizeof abduction, "abduction %5.1f deg",
                std::stod(raw.text("SELECT abduction_max_deg FROM sessions WHERE exercise = 'rom'")));
  CHECK(contains(lines[0], abduction));
  CHECK(std::stod(raw.text("SELECT abduction_max_deg FROM sessions WHERE exercise = 'rom'")) > 155.0);  // as test_cli_exercise
  CHECK(raw.text("SELECT report_dir FROM sessions WHERE exercise = 'reach'") == (dir / "r2").string());
  CHECK(raw.integer("SELECT count(*) FROM reach_targets") > 0);

  const std::string html = fileBytes(dir / "progress" / "progress.html");
  CHECK(contains(html, "<title>Range of motion maxima</title>"));
  CHECK(contains(html, "<title>Reach times</title>"));
  CHECK(contains(html, "<title>Scores</title>"));
  CHECK(contains(html, "Progress of patient P-9"));
  CHECK_FALSE(contains(html, "http"));
  for (const auto& line : lines) CHECK(contains(html, line));
}

TEST_CASE("cli history: without --db the database is under XDG_DATA_HOME") {
  TempDir dir;
  const std::string rec = (dir / "rec.csv").string();
  REQUIRE(run("simulate --motion reach_forward --seconds 8 --out " + rec).status == 0);
  const std::string env = "env XDG_DATA_HOME=" + (dir / "data").string() + " ";
  const auto r = armtracker::test::runCommand(env + ARMTRACKER_EXE " exercise rom --replay " + rec + " --report " +
                                              (dir / "r").string() + " --patient P-1");
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(std::filesystem::exists(dir / "data" / "armtracker" / "history.sqlite"));
  const auto h = armtracker::test::runCommand(env + ARMTRACKER_EXE " history --patient P-1");
  CHECK(h.status == 0);
  CHECK(linesStartingWith(h.output, "20").size() == 1);
}

TEST_CASE("cli history: bad databases and options give a clear message, exit 2, and nothing written") {
  TempDir dir;
  const std::string rec = (dir / "rec.csv").string();
  REQUIRE(run("simulate --motion reach_forward --seconds 4 --out " + rec).status == 0);
  const std::string report = " --report " + (dir / "out").string();
  const auto blocker = dir.write("plain-file", "x");
  const auto garbage = dir.write("garbage.sqlite", std::string(2048, 'g'));
  const auto newer = dir / "newer.sqlite";
  { RawDb(newer).exec("CREATE TABLE sessions (id INTEGER PRIMARY KEY); PRAGMA user_version = 9;"); }
  const std::string newer_bytes = fileBytes(newer);
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"exercise rom --replay " + rec + report + " --patient P --db " + (blocker / "d" / "h.sqlite").string(),
       (blocker / "d" / "h.sqlite").string() + ": cannot create the directory"},
      {"exercise rom --replay " + rec + report + " --patient P --db " + garbage.string(),
       garbage.string() + ": "},
      {"exercise rom --replay " + rec + report + " --patient P --db " + newer.string(),
       newer.string() + ": schema version 9 is newer than this armtracker knows, expected version 2 or older"},
      {"exercise rom --replay " + rec + report + " --db " + (dir / "h.sqlite").string(), "--db goes with --patient"},
      {"exercise rom --replay " + rec + report + " --patient 'a b'", "patient ID 'a b': expected 1 to 64 of"},
      {"history --patient P --db " + (dir / "missing.sqlite").string(), (dir / "missing.sqlite").string() + ": no such history database"},
      {"history --patient P --db " + garbage.string(), "expected an armtracker history database"},
      {"history --patient P --db " + newer.string(), "schema version 9 is newer"},
      {"history --db " + newer.string(), "history needs --patient ID"},
  };
  for (const Case& c : cases) {
    const auto r = run(c.args);
    CAPTURE(c.args);
    CAPTURE(r.output);
    CHECK(r.status == 2);
    CHECK(contains(r.output, c.message));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "out"));  // no report without its session row
  CHECK_FALSE(std::filesystem::exists(blocker.string() + "/d"));
  CHECK_FALSE(std::filesystem::exists(dir / "h.sqlite"));
  CHECK_FALSE(std::filesystem::exists(dir / "missing.sqlite"));
  CHECK(fileBytes(garbage) == std::string(2048, 'g'));
  CHECK(fileBytes(newer) == newer_bytes);
  const auto help = run("history --help");
  CHECK(help.status == 0);
  for (const char* option : {"Usage: armtracker history", "--patient ID", "--db FILE", "--out DIR"}) {
    CAPTURE(option);
    CHECK(contains(help.output, option));
  }
  CHECK(contains(run("exercise --help").output, "--db FILE"));
}
