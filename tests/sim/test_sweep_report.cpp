// The sweep report's writers (sim/sweep_report.cpp): the JSON a merge and a checkpoint read back,
// and the per-n CSV. Each expected field and line is worked out by hand from the result built here.
#include <catch2/catch.hpp>
#include <string>

#include "sim/sweep_report.hpp"

namespace {

using brdf::ErrorStats;
using brdf::sim::SweepResult;

// n = 1 over 4 codes and n = 1000 over 2; one mismatch.
SweepResult hand_result() {
  SweepResult r;
  r.engine = "rtl";
  r.vectors = 6;
  r.mismatches = 1;
  r.first_mismatches = {{8191, 1, {0x1234, 1}, {0x1235, 0}}};
  r.n_codes = {1, 1000};
  r.cos_lo = 0, r.cos_hi = 16384;
  r.rtl_cycles = 77;
  r.rtl_lanes = 4;
  r.wall_s = 1.25;
  r.threads = 2;
  r.shards = {"0/1"};
  ErrorStats a;
  a.count = 4, a.max_abs = 0.0625, a.max_abs_code = 8192, a.max_abs_ref = 0.5;
  a.sum_sq_fx = brdf::u128(1) << 56;  // 2^56 units of 2^-62 over 4 codes: rms 1/16
  a.core_count = 3, a.max_rel_core = 0.125, a.max_rel_code = 8000;
  a.max_display = 2, a.display_differ = 1, a.monotonic_violations = 1, a.not_nearest = 2;
  a.first_code = 0, a.last_code = 16384, a.first_out = 0, a.last_out = 32768;
  ErrorStats b;
  b.count = 2, b.max_abs = 0x1p-15, b.max_abs_code = 0;
  b.sum_sq_fx = brdf::u128(1) << 65;  // above 2^64: the text field keeps all 128 bits
  b.first_code = 0, b.last_code = 16384, b.first_out = 0, b.last_out = 32768;
  r.per_n = {{1, a}, {1000, b}};
  return r;
}

}  // namespace

TEST_CASE("sweep JSON: the writer's fields, as worked out by hand", "[report][json]") {
  const auto j = brdf::sim::sweep_to_json(hand_result());
  CHECK(j["vectors"] == 6);
  CHECK(j["cos_range"] == nlohmann::ordered_json{0, 16384});
  CHECK(j["max_abs"] == 0.0625);
  CHECK(j["max_abs_at"]["n"] == 1);
  CHECK(j["max_abs_at"]["psi"].get<double>() == Approx(1.0471975511965976));  // acos(1/2)
  CHECK(j["first_mismatches"][0]["wave"] ==
        "brdfsim wave --n 1 --cos 8188:8194 --out mismatch_n1_cos8191.fst");
  CHECK(j["per_n"][1]["sum_sq_fx"] == "36893488147419103232");  // 2^65
  CHECK(j["per_n"][0]["rms"] == 0.0625);
  // rms over both n: sqrt((2^56 + 2^65) 2^-62 / 6) = sqrt((1/64 + 8) / 6)
  CHECK(j["rms"].get<double>() == Approx(1.1558276).epsilon(1e-7));
}

TEST_CASE("sweep JSON: what the writer writes the reader reads back, field for field",
          "[report][json]") {
  const SweepResult r = hand_result();
  const SweepResult back =
      brdf::sim::sweep_from_json(nlohmann::json::parse(brdf::sim::sweep_to_json(r).dump()));
  CHECK(back.engine == r.engine);
  CHECK(back.vectors == 6);
  CHECK(back.mismatches == 1);
  REQUIRE(back.first_mismatches.size() == 1);
  CHECK(back.first_mismatches[0].cos_code == 8191);
  CHECK(back.first_mismatches[0].rtl.spec == 0x1234);
  CHECK(back.first_mismatches[0].rtl.flags == 1);
  CHECK(back.first_mismatches[0].golden.spec == 0x1235);
  CHECK(back.n_codes == std::vector<std::uint32_t>{1, 1000});
  CHECK(back.cos_lo == 0);
  CHECK(back.cos_hi == 16384);
  CHECK(back.rtl_cycles == 77);
  CHECK(back.rtl_lanes == 4);
  CHECK(back.wall_s == 1.25);
  CHECK(back.threads == 2);
  CHECK(back.shards == std::vector<std::string>{"0/1"});
  REQUIRE(back.per_n.size() == 2);
  CHECK(back.per_n.at(1) == r.per_n.at(1));
  CHECK(back.per_n.at(1000) == r.per_n.at(1000));
  CHECK(back.per_n.at(1000).sum_sq_fx == brdf::u128(1) << 65);
}

TEST_CASE("sweep JSON: the reader names a missing or malformed field", "[report][json]") {
  auto j = nlohmann::json::parse(brdf::sim::sweep_to_json(hand_result()).dump());
  auto without = j;
  without["per_n"][0].erase("count");
  CHECK_THROWS_WITH(brdf::sim::sweep_from_json(without), "missing field 'count' in a per_n entry");
  auto bad = j;
  bad["per_n"][1]["sum_sq_fx"] = "12x";
  CHECK_THROWS_WITH(brdf::sim::sweep_from_json(bad),
                    "malformed field 'sum_sq_fx' in a per_n entry");
  auto twice = j;
  twice["per_n"][1]["n"] = 1;
  CHECK_THROWS_WITH(brdf::sim::sweep_from_json(twice), "bad or repeated n 1 in per_n");
}

TEST_CASE("per_n.csv: the header and one line per n, as worked out by hand", "[report][csv]") {
  // psi: acos(8192 / 2^14) = pi/3, acos(0) = pi/2; 2^-15 = 3.0517578125e-05.
  const std::string want =
      "n,count,max_abs,max_abs_code,max_abs_psi,rms,max_rel_core,max_rel_code,core_count,"
      "max_display,display_share,monotonic_violations,not_nearest\n"
      "1,4,0.0625,8192,1.04719755,0.0625,0.125,8000,3,2,0.25,1,2\n"
      "1000,2,3.05175781e-05,0,1.57079633,2,0,0,0,0,0,0,0\n";
  CHECK(brdf::sim::per_n_csv(hand_result()) == want);
}
