// The .gtkw writer shows a bus signed exactly when the RTL says it is (declared `signed`, or a
// port whose comment gives a signed format), read from the RTL itself per module: the same name
// may be signed in one module and not in another (s1_q of exp2log2 and lyon).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "model/arch.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/wave.hpp"

namespace {

using namespace brdf;

// The format line above `path` in a .gtkw ("" when the file does not show it).
std::string radix_of(const std::string& gtkw, const std::string& path) {
  const std::size_t at = gtkw.find("\n" + path + "\n");
  if (at == std::string::npos) return "";
  const std::size_t start = gtkw.rfind('\n', at - 1);
  return gtkw.substr(start + 1, at - start - 1);
}

std::vector<sim::TraceSignal> scope(const std::string& prefix,
                                    const std::vector<std::pair<std::string, int>>& leaves) {
  std::vector<sim::TraceSignal> v;
  for (const auto& [name, width] : leaves) {
    v.push_back(
        {prefix + "." + name + (width > 1 ? "[" + std::to_string(width - 1) + ":0]" : ""), width});
  }
  return v;
}

}  // namespace

TEST_CASE("gtkw: a Verilator trace of segmented, signed where its RTL says so", "[wave]") {
  // The header of `brdfsim wave --arch segmented --n 1,1000 --cos 16380:16384 --vcd` (fst2vcd).
  std::ifstream in(std::string(BRDF_SIM_TEST_DATA) + "/segmented_header.vcd");
  std::ostringstream text;
  text << in.rdbuf();
  const auto signals = sim::vcd_signals(text.str());
  REQUIRE(signals.size() > 100);
  const auto signed_paths =
      sim::signed_signals(signals, sim::config_rtl(arch::resolve("segmented")));
  const std::string core = "TOP.brdf_unit.gen_horner.u_core";
  for (const std::string& p : std::vector<std::string>{
           core + ".s2_ax", core + ".s2_bsh", core + ".s2_h1_q", core + ".s3_f",
           "TOP.brdf_unit.gen_horner.gen_segmented.u_select.diff", "TOP.brdf_unit.in_cos_i",
           core + ".sel_a_i", core + ".s1_a_q", core + ".s1_c_q", core + ".u_h1.in_i",
           core + ".u_acos.u_round.in_i"}) {
    INFO(p);
    CHECK(signed_paths.count(p) == 1);
  }
  for (const std::string& p :
       std::vector<std::string>{core + ".u_acos.s1_diff_q", core + ".s1_x_q",
                                "TOP.brdf_unit.out_spec_o", core + ".u_acos.u_lzc.in_i"}) {
    INFO(p);
    CHECK(signed_paths.count(p) == 0);
  }
  const std::string gtkw = sim::gtkw_save_file("seg.vcd", signals, signed_paths, 10000);
  CHECK(radix_of(gtkw, core + ".s2_ax[42:0]") == "@420");
  CHECK(radix_of(gtkw, core + ".s2_bsh[42:0]") == "@420");
  CHECK(radix_of(gtkw, "TOP.brdf_unit.in_cos_i[15:0]") == "@420");
  CHECK(radix_of(gtkw, core + ".u_acos.s1_diff_q[14:0]") == "@24");
  CHECK(radix_of(gtkw, "TOP.brdf_unit.out_spec_o[15:0]") == "@24");
  CHECK(radix_of(gtkw, "TOP.brdf_unit.in_valid_i") == "@28");
}

TEST_CASE("gtkw: each core's signed signals, one name signed in one core and not another",
          "[wave]") {
  const auto rtl = sim::config_rtl(arch::resolve("paper"));  // every module of rtl/brdf.f
  const std::vector<std::pair<std::string, int>> ports = {
      {"clk_i", 1}, {"rst_ni", 1}, {"en_i", 1}, {"t_i", 14}, {"n_i", 10}, {"spec_o", 16}};
  auto with = [&](std::vector<std::pair<std::string, int>> extra) {
    extra.insert(extra.end(), ports.begin(), ports.end());
    return extra;
  };
  std::vector<sim::TraceSignal> all;
  for (auto part :
       {scope("TOP.brdf_unit.gen_e2l.u_core",
              with({{"s1_l", 27}, {"s1_q", 27}, {"s2_y", 37}, {"s2_q", 37}})),
        scope("TOP.brdf_unit.gen_faithful.u_core",
              with({{"s2_xgr", 30}, {"s2_q", 27}, {"s3_big_l", 37}, {"s3_q", 37}})),
        scope("TOP.brdf_unit.gen_lyon.u_core", with({{"s1_v", 27}, {"s1_q", 16}, {"s2_q", 16}}))}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  const auto s = sim::signed_signals(all, rtl);
  const std::set<std::string> want = {
      "TOP.brdf_unit.gen_e2l.u_core.s1_l",        "TOP.brdf_unit.gen_e2l.u_core.s1_q",
      "TOP.brdf_unit.gen_e2l.u_core.s2_y",        "TOP.brdf_unit.gen_e2l.u_core.s2_q",
      "TOP.brdf_unit.gen_faithful.u_core.s2_xgr", "TOP.brdf_unit.gen_faithful.u_core.s3_big_l",
      "TOP.brdf_unit.gen_faithful.u_core.s3_q",   "TOP.brdf_unit.gen_lyon.u_core.s1_v"};
  CHECK(s == want);
}

TEST_CASE("gtkw: the whole save file of a small trace, groups in data-flow order", "[wave]") {
  // Given out of order, with signals the groups leave out (a _d copy, an unused flop, a wire).
  const std::string core = "TOP.brdf_unit.gen_horner.u_core";
  const std::vector<sim::TraceSignal> signals = {{"TOP.brdf_unit.out_spec_o[15:0]", 16},
                                                 {core + ".s2_ax[42:0]", 43},
                                                 {core + ".valid_q", 1},
                                                 {"TOP.brdf_unit.clk_i", 1},
                                                 {core + ".s1_x_d[13:0]", 14},
                                                 {core + ".unused_q", 1},
                                                 {core + ".s1_x_q[13:0]", 14},
                                                 {core + ".tmp[3:0]", 4},
                                                 {"TOP.brdf_unit.in_cos_i[15:0]", 16},
                                                 {"TOP.brdf_unit.u_acos.s1_diff_q[14:0]", 15},
                                                 {"TOP.brdf_unit.out_flags_o[1:0]", 2}};
  const std::set<std::string> signed_paths = {"TOP.brdf_unit.in_cos_i", core + ".s2_ax"};
  // 10 ns a clock: zoom -log2(1.6 * 10000) = -13.965784.
  const std::string want =
      "[dumpfile] \"u.fst\"\n[timestart] 0\n[size] 1600 900\n[pos] -1 -1\n*-13.965784 0 -1\n"
      "[sst_width] 260\n[signals_width] 360\n[sst_expanded] 1\n[sst_vpaned_height] 250\n"
      "@200\n-Inputs\n@28\nTOP.brdf_unit.clk_i\n@420\nTOP.brdf_unit.in_cos_i[15:0]\n"
      "@200\n-u_acos stage 1\n@24\nTOP.brdf_unit.u_acos.s1_diff_q[14:0]\n"
      "@200\n-u_core stage 1\n@24\n" +
      core +
      ".s1_x_q[13:0]\n"
      "@200\n-u_core stage 2\n@420\n" +
      core +
      ".s2_ax[42:0]\n"
      "@200\n-Pipeline control\n@28\n" +
      core +
      ".valid_q\n"
      "@200\n-Outputs\n@24\nTOP.brdf_unit.out_spec_o[15:0]\n@28\nTOP.brdf_unit.out_flags_o[1:0]\n";
  CHECK(sim::gtkw_save_file("u.fst", signals, signed_paths, 10000) == want);
  // 10 ps a clock: 2^-4 ps a pixel, GTKWave's zoom -4.
  const std::string fast = sim::gtkw_save_file("u.fst", signals, signed_paths, 10);
  CHECK(fast.find("\n*-4.000000 0 -1\n") != std::string::npos);
}
