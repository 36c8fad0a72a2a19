// The results pages' filling (sim/report/docs_pages.hpp) against a hand-written data folder and
// the markdown expected from it, written by hand too; and --check's first differing line.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sim/report/docs_pages.hpp"
#include "sim/report/docs_tables.hpp"
#include "sim/util/error.hpp"

namespace fs = std::filesystem;
using namespace brdf::sim::docs;

namespace {

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Two sweep reports, one stamped, one from before reports carried provenance; and a figure.
fs::path fixture() {
  // Per process: two checkouts' tests may run at once.
  const fs::path d = fs::temp_directory_path() / ("brdf_test_docs-" + std::to_string(::getpid()));
  fs::remove_all(d);
  put(d / "data/sweep/alpha.json",
      R"({"arch": "alpha", "vectors": 67108864, "mismatches": 0, "max_abs": 0.23983506,
          "max_rel_core": 0.61693918, "max_display": 61, "display_share": 0.0082836,
          "monotonic_violations": 0, "not_nearest": 887134, "max_abs_at": {"n": 974},
          "provenance": {"commit": "abc1234", "host": "box", "cpu": "Some CPU", "threads": 2,
                         "date": "2026-12-20T18:00:00Z"}})");
  put(d / "data/sweep/beta.json",
      R"({"arch": "beta", "vectors": 1024, "mismatches": 3, "max_abs": 2.0e-5,
          "max_rel_core": 0.00004, "max_display": 1, "display_share": 0.5,
          "monotonic_violations": 12345, "not_nearest": 0})");
  put(d / "data/img/p.png", "not really a PNG");
  for (const char* date : {"18", "19"}) {
    put(d / ("data/run/at" + std::string(date) + ".json"),
        R"({"provenance": {"commit": "abc1234", "host": "box", "cpu": "Some CPU", "threads": 2,
                           "date": "2026-12-20T)" +
            std::string(date) + R"(:00:00Z"}})");
  }
  return d;
}

const char* kTemplate =
    "# Accuracy\n"
    "\n"
    "{{table accuracy}}\n"
    "\n"
    "Worst: {{value sweep/alpha.json /max_abs %.4f}} at n = {{value sweep/alpha.json /max_abs_at/n "
    "%d}}.\n"
    "{{figure img/p.png A plot}}\n";

const char* kExpected =
    "<!-- Written by `brdfsim docs` from templates/results-x.md and the JSON of data/: edit those, "
    "not this page. -->\n"
    "# Accuracy\n"
    "\n"
    "<sub>Measured at commit `abc1234` on box (Some CPU, 2 threads), 2026-12-20T18:00:00Z; commit "
    "and "
    "machine not recorded in sweep/beta.json. Data: sweep/alpha.json, sweep/beta.json.</sub>\n"
    "\n"
    "| configuration | vectors | RTL mismatches | max abs error | max rel. error in core | max "
    "display error "
    "(8-bit levels) | display codes differing | monotonicity violations | results not nearest |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
    "| alpha | 67,108,864 | 0 | 0.24 | 61.7 % | 61 | 0.83 % | 0 | 887,134 |\n"
    "| beta | 1,024 | 3 | 2e-05 | 0.004 % | 1 | 50 % | 12,345 | 0 |\n"
    "\n"
    "Worst: 0.2398 at n = 974.\n"
    "![A plot](../data/img/p.png)\n";

}  // namespace

TEST_CASE("docs: a template filled from hand-written JSON gives the hand-written page", "[docs]") {
  const fs::path d = fixture();
  Data data((d / "data").string());
  const Page p = render("results-x.md", kTemplate, data, "../data");
  CHECK(p.text == kExpected);
  REQUIRE(p.origin.size() == 12);
  CHECK(p.origin[3] == "table accuracy");
  CHECK(p.origin[10] == "value sweep/alpha.json /max_abs");
  CHECK(p.origin[11] == "figure img/p.png");
}

TEST_CASE("docs: the first differing line names its table", "[docs]") {
  const fs::path d = fixture();
  Data data((d / "data").string());
  const Page p = render("results-x.md", kTemplate, data, "../data");
  CHECK_FALSE(first_difference(p, kExpected));
  std::string edited = kExpected;
  edited.replace(edited.find("887,134"), 7, "887,135");
  const auto diff = first_difference(p, edited);
  REQUIRE(diff);
  CHECK(diff->line == 8);
  CHECK(diff->origin == "table accuracy");
  CHECK(diff->have.find("887,135") != std::string::npos);
  CHECK(diff->want.find("887,134") != std::string::npos);
  const auto cut = first_difference(p, std::string(kExpected).substr(0, 40) + "\n");
  REQUIRE(cut);
  CHECK(cut->line == 1);
}

TEST_CASE("docs: bad templates and data are input errors naming the culprit", "[docs]") {
  const fs::path d = fixture();
  Data data((d / "data").string());
  CHECK_THROWS_WITH(render("r.md", "{{table nope}}\n", data, "."),
                    Catch::Contains("unknown table 'nope'"));
  CHECK_THROWS_WITH(render("r.md", "a\n{{value sweep/alpha.json /nothing %d}}\n", data, "."),
                    Catch::Contains("line 2") && Catch::Contains("no field /nothing"));
  CHECK_THROWS_WITH(render("r.md", "{{value gone.json /x %d}}\n", data, "."),
                    Catch::Contains("gone.json"));
  CHECK_THROWS_WITH(render("r.md", "{{figure img/none.png x}}\n", data, "."),
                    Catch::Contains("img/none.png"));
  CHECK_THROWS_WITH(render("r.md", "{{table hardest}}\n", data, "."),
                    Catch::Contains("hardest.json"));
  CHECK_THROWS_AS(Data((d / "nowhere").string()), brdf::InputError);
}

TEST_CASE("docs: one machine's files stamped once, with their dates' range", "[docs]") {
  const fs::path d = fixture();
  Data data((d / "data").string());
  CHECK(stamp(data.list("run"), data) ==
        "<sub>Measured at commit `abc1234` on box (Some CPU, 2 threads), 2026-12-20T18:00:00Z to "
        "2026-12-20T19:00:00Z. Data: run/at18.json, run/at19.json.</sub>\n");
}

TEST_CASE("docs: number formats", "[docs]") {
  using nlohmann::json;
  CHECK(format_value(json(1234567), "commas") == "1,234,567");
  CHECK(format_value(json(-1000), "commas") == "-1,000");
  CHECK(format_value(json(999), "commas") == "999");
  const std::string note(300, 'x');  // longer than any line buffer: printed whole
  CHECK(format_value(json(note), "%s") == note);
  CHECK(format_value(json("ab"), "%4s") == "  ab");
  CHECK(format_value(json(0.0512), "pct:1") == "5.1 %");
  CHECK(format_value(json(0.00004), "pctg:2") == "0.004 %");
  CHECK(format_value(json(0.61693918), "pctg:3") == "61.7 %");
  CHECK(format_value(json(0.23983506459363396), "lsb:4") == "7859");  // 0.2398... x 2^15
  CHECK(format_value(json(2.004e-5), "lsb:3") == "0.657");
  CHECK_THROWS_AS(format_value(json(0.5), "pct:x"), brdf::InputError);
  CHECK_THROWS_AS(format_value(json("a"), "lsb:3"), brdf::InputError);
  CHECK(format_value(json(8.76e-4), "%.3g") == "0.000876");
  CHECK(format_value(json(42), "%d") == "42");
  CHECK(format_value(json("hx8k"), "%s") == "hx8k");
  CHECK(format_value(json(nullptr), "%.1f") == "-");
  CHECK_THROWS_AS(format_value(json(1.5), "%d"), brdf::InputError);
  CHECK_THROWS_AS(format_value(json(1.5), "%n"), brdf::InputError);
  CHECK_THROWS_AS(format_value(json(1), "%d%d"), brdf::InputError);
}

TEST_CASE("docs: a list element picked by its arch, not by its place", "[docs]") {
  const fs::path d = fixture();
  put(d / "data/rows.json", R"([{"arch": "a", "cells": 10}, {"arch": "b", "cells": 20}])");
  Data data((d / "data").string());
  CHECK(render("r.md", "{{value rows.json /arch=b/cells %d}}\n", data, ".").text.find("\n20\n") !=
        std::string::npos);
  CHECK(render("r.md", "{{value rows.json /1/cells %d}}\n", data, ".").text.find("\n20\n") !=
        std::string::npos);
  CHECK_THROWS_WITH(render("r.md", "{{value rows.json /arch=c/cells %d}}\n", data, "."),
                    Catch::Contains("no field /arch=c/cells"));
  CHECK_THROWS_WITH(render("r.md", "{{value rows.json /arch=a/area %d}}\n", data, "."),
                    Catch::Contains("no field /arch=a/area"));
}

TEST_CASE("docs: front-page.md is the repository's README, one folder above the pages", "[docs]") {
  const fs::path d = fixture();
  put(d / "docs/templates/results-x.md", kTemplate);
  put(d / "docs/templates/front-page.md",
      "# Top\nWorst {{value sweep/alpha.json /max_abs %.2f}}.\n{{figure img/p.png P}}\n");
  fs::rename(d / "data", d / "docs/data");
  Options o{(d / "docs/data").string(), (d / "docs").string(), ""};
  const std::vector<std::string> written = write_all(o);
  REQUIRE(written.size() == 2);
  CHECK(written[1] == (d / "README.md").string());
  std::ifstream in(d / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(readme ==
        "<!-- Written by `brdfsim docs` from docs/templates/front-page.md and the JSON of "
        "docs/data/: edit those, not this page. -->\n"
        "# Top\nWorst 0.24.\n![P](docs/data/img/p.png)\n");
  CHECK(check_all(o).empty());
  put(d / "README.md", "# Top\n");
  const std::vector<std::string> problems = check_all(o);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].find("README.md") != std::string::npos);
}
