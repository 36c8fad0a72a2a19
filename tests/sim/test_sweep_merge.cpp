// `brdfsim merge`'s join (sim/sweep_merge.cpp) on shard reports written here by hand: the merged
// figures below are worked out by hand from them, not taken from the code under test.
#include <catch2/catch.hpp>
#include <string>

#include "sim/sweep_merge.hpp"
#include "sim/sweep_report.hpp"
#include "sim/util/error.hpp"

namespace {

using brdf::InputError;
using brdf::sim::merge_shard_reports;
using brdf::sim::ShardReport;
using brdf::sim::sweep_to_json;

// A per_n entry: the fields sweep_from_json reads.
std::string per_n(int n, int count, double max_abs, int max_abs_code, const char* sum_sq,
                  int first_code, int last_code, int first_out, int last_out, int mono, int differ,
                  int max_display) {
  return "{\"n\": " + std::to_string(n) + ", \"count\": " + std::to_string(count) +
         ", \"max_abs\": " + std::to_string(max_abs) +
         ", \"max_abs_code\": " + std::to_string(max_abs_code) +
         ", \"max_abs_ref\": 0.5, \"max_rel_core\": 0.01, \"max_rel_code\": " +
         std::to_string(max_abs_code) + ", \"core_count\": " + std::to_string(count) +
         ", \"max_display\": " + std::to_string(max_display) +
         ", \"display_differ\": " + std::to_string(differ) +
         ", \"monotonic_violations\": " + std::to_string(mono) +
         ", \"not_nearest\": 1, \"sum_sq_fx\": \"" + sum_sq +
         "\", \"first_code\": " + std::to_string(first_code) +
         ", \"last_code\": " + std::to_string(last_code) +
         ", \"first_out\": " + std::to_string(first_out) +
         ", \"last_out\": " + std::to_string(last_out) + "}";
}

std::string mismatch(int cos, int n_code) {
  return "{\"cos_code\": " + std::to_string(cos) + ", \"n_code\": " + std::to_string(n_code) +
         ", \"rtl\": {\"spec\": 1, \"flags\": 0}, \"golden\": {\"spec\": 2, \"flags\": 0}}";
}

std::string report(const std::string& arch, const std::string& top, const std::string& per,
                   const std::string& mm) {
  return "{\"arch\": \"" + arch +
         "\", \"engine\": \"rtl\", \"threads\": 2, \"rtl_lanes\": 4, \"cos_frac\": 14, " + top +
         ", \"first_mismatches\": [" + mm + "], \"per_n\": [" + per + "]}";
}

// Shard 0/2 holds n codes 1 and 3, shard 1/2 n code 2, each over cos codes 0..16384. The squared
// errors are 2^55 + 2^54 + 2^54 = 2^56 units of 2^-62 over 4 codes: rms sqrt(2^-6 / 4) = 1/16.
const std::string kShard0 =
    report("paper",
           "\"vectors\": 2, \"mismatches\": 1, \"wall_s\": 3.5, \"rtl_cycles\": 100, "
           "\"cos_range\": [0, 16384], "
           "\"n_codes\": [1, 3], \"shards\": [\"0/2\"], \"provenance\": {\"host\": \"a\"}",
           per_n(1, 1, 0.25, 40, "36028797018963968", 0, 16384, 0, 32768, 0, 1, 3) + ", " +
               per_n(3, 1, 0.125, 41, "18014398509481984", 0, 16384, 0, 32768, 2, 0, 1),
           mismatch(100, 3));
const std::string kShard1 =
    report("paper",
           "\"vectors\": 2, \"mismatches\": 2, \"wall_s\": 5.0, \"rtl_cycles\": 60, \"cos_range\": "
           "[0, 16384], "
           "\"n_codes\": [2], \"shards\": [\"1/2\"], \"provenance\": {\"host\": \"b\"}",
           per_n(2, 2, 0.5, 42, "18014398509481984", 0, 16384, 0, 32768, 1, 1, 7),
           mismatch(50, 2) + ", " + mismatch(7, 2));

}  // namespace

TEST_CASE("merge: two shards give the totals, the worst n and the mismatches in order", "[merge]") {
  const auto m = merge_shard_reports({{"s0.json", kShard0}, {"s1.json", kShard1}});
  CHECK(m.arch == "paper");
  CHECK(m.provenance == nlohmann::ordered_json{{"host", "a"}});  // where the first shard ran
  const auto j = sweep_to_json(m);
  CHECK(j["arch"] == "paper");
  CHECK(j["vectors"] == 4);
  CHECK(j["mismatches"] == 3);
  CHECK(j["rtl_cycles"] == 160);
  CHECK(j["wall_s"] == 5.0);  // the slowest shard
  CHECK(j["n_codes"] == nlohmann::ordered_json{1, 2, 3});
  CHECK(j["shards"] == nlohmann::ordered_json{"0/2", "1/2"});
  CHECK(j["max_abs"] == 0.5);
  CHECK(j["max_abs_at"]["n"] == 2);
  CHECK(j["max_abs_at"]["cos_code"] == 42);
  CHECK(j["rms"].get<double>() == Approx(0.0625).epsilon(1e-12));
  CHECK(j["max_display"] == 7);
  CHECK(j["monotonic_violations"] == 3);
  CHECK(j["not_nearest"] == 3);
  CHECK(j["display_share"].get<double>() == Approx(0.5));  // 2 of 4 codes
  const auto& mm = j["first_mismatches"];
  REQUIRE(mm.size() == 3);
  CHECK(mm[0]["n_code"] == 2);
  CHECK(mm[0]["cos_code"] == 7);
  CHECK(mm[1]["cos_code"] == 50);
  CHECK(mm[2]["n_code"] == 3);
}

TEST_CASE("merge: one n split at a cos code joins its statistics, a drop at the seam counted",
          "[merge]") {
  auto half = [](const char* range, int lo, int hi, int first_out, int last_out, int shard) {
    return report(
        "paper",
        std::string("\"vectors\": 100, \"mismatches\": 0, \"wall_s\": 1, \"rtl_cycles\": 0, "
                    "\"cos_range\": ") +
            range + ", \"n_codes\": [5], \"shards\": [\"" + std::to_string(shard) + "/2\"]",
        per_n(5, 100, 0.01 * (shard + 1), lo + 1, "0", lo, hi, first_out, last_out, 0, 0, 0), "");
  };
  // Output rising with cos: 10 at code 99, 12 at code 100: no violation at the seam.
  auto up = merge_shard_reports(
      {{"lo", half("[0, 99]", 0, 99, 0, 10, 0)}, {"hi", half("[100, 199]", 100, 199, 12, 30, 1)}});
  CHECK(sweep_to_json(up)["monotonic_violations"] == 0);
  CHECK(sweep_to_json(up)["cos_range"] == nlohmann::ordered_json{0, 199});
  CHECK(sweep_to_json(up)["per_n"][0]["count"] == 200);
  CHECK(sweep_to_json(up)["max_abs_at"]["cos_code"] == 101);
  // 8 at code 100 after 10 at code 99: one, in whichever order the shards come.
  auto down = merge_shard_reports(
      {{"hi", half("[100, 199]", 100, 199, 8, 30, 1)}, {"lo", half("[0, 99]", 0, 99, 0, 10, 0)}});
  CHECK(sweep_to_json(down)["monotonic_violations"] == 1);
}

TEST_CASE("merge: bad shards are refused naming the file", "[merge]") {
  std::string other = kShard1;
  other.replace(other.find("\"paper\""), 7, "\"schlick\"");
  CHECK_THROWS_WITH(merge_shard_reports({{"s0.json", kShard0}, {"s1.json", other}}),
                    Catch::Contains("'s0.json' is arch 'paper', 's1.json' is arch 'schlick'"));
  CHECK_THROWS_WITH(merge_shard_reports({{"s0.json", kShard0}, {"again.json", kShard0}}),
                    Catch::Contains("cannot merge 'again.json': results overlap: n code 1"));
  CHECK_THROWS_AS(merge_shard_reports({{"cut.json", kShard0.substr(0, 80)}}), InputError);
  CHECK_THROWS_WITH(merge_shard_reports({{"cut.json", kShard0.substr(0, 80)}}),
                    Catch::Contains("'cut.json' is not valid JSON"));
  std::string no_vectors = kShard1;
  no_vectors.replace(no_vectors.find("\"vectors\""), 9, "\"vector\"");
  CHECK_THROWS_WITH(merge_shard_reports({{"s1.json", no_vectors}}),
                    Catch::Contains("'s1.json': missing field 'vectors'"));
}
