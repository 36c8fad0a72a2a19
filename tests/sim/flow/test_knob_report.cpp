// The trade-off's knob figures (sim/flow/knob_report.cpp) group the registry's exp2log2
// configurations into one series per knob, each varying that knob alone.
#include <catch2/catch.hpp>
#include <set>

#include "model/arch.hpp"
#include "sim/flow/knob_report.hpp"

using namespace brdf;

TEST_CASE("the knob figures find one series per exp2log2 knob in the registry", "[arch][model]") {
  std::vector<sim::tradeoff::Row> rows;
  for (const auto& a : arch::all()) {
    sim::tradeoff::Row r;
    r.arch = a.name;
    r.family = a.family;
    r.knobs = a.knobs;
    rows.push_back(r);
  }
  // Along a series only its knob changes, in increasing order; every other knob stays put.
  std::set<std::string> seen;
  for (const auto& s : sim::tradeoff::knob_series(rows)) {
    INFO("series " << s.knob);
    seen.insert(s.knob);
    REQUIRE(s.rows.size() >= 2);
    for (std::size_t i = 1; i < s.rows.size(); ++i) {
      const auto& prev = s.rows[i - 1]->knobs;
      const auto& cur = s.rows[i]->knobs;
      REQUIRE(prev.size() == cur.size());
      for (std::size_t k = 0; k < cur.size(); ++k) {
        if (cur[k].first == s.knob) {
          CHECK(cur[k].second > prev[k].second);
        } else {
          CHECK(cur[k].second == prev[k].second);
        }
      }
    }
  }
  // Every knob exp2log2 has gets a series.
  std::set<std::string> knobs;
  for (const auto& [k, v] : arch::find("exp2log2")->knobs) knobs.insert(k);
  CHECK(seen == knobs);
}
