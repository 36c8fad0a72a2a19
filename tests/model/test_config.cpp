// arch::resolve(): an --arch value becomes one Config (names, parameters, its family's traits),
// the same object each time; bad values get one message each. Expectations written by hand.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/arch.hpp"

using namespace brdf;
using Params = std::vector<std::pair<std::string, int>>;

namespace {

// The message resolve() throws for `spec`, or "" when it resolves.
std::string refusal(const std::string& spec) {
  try {
    arch::resolve(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a manifest name resolves to its line: names, parameters, traits", "[config][model]") {
  const arch::Config& c = arch::resolve("exp2log2-w16-l8-e6-f18");
  CHECK(c.name == "exp2log2-w16-l8-e6-f18");
  CHECK(c.family == "exp2log2");
  CHECK(c.family_id == arch::Family::kE2l);
  CHECK(static_cast<int>(c.family_id) == 2);  // brdf_pkg::ArchE2l
  CHECK(c.in_manifest);
  CHECK(c.rtl_name == "brdf_unit_exp2log2_w16_l8_e6_f18");
  CHECK(c.top == "brdf_unit");
  CHECK(c.cos_width == 16);
  CHECK(c.e2l.log_bits == 8);
  CHECK(c.e2l.exp_bits == 6);
  CHECK(c.e2l.frac == 18);
  CHECK(c.params ==
        Params{{"Arch", 2}, {"CosWidth", 16}, {"LogBits", 8}, {"ExpBits", 6}, {"Frac", 18}});
  CHECK(c.knobs == Params{{"cos_width", 16}, {"log_bits", 8}, {"exp_bits", 6}, {"frac", 18}});
  CHECK(c.latency_cycles == 3);  // brdf_pkg::latency_cycles(ArchE2l)
  CHECK(c.config == "input 16 bits, 256/64-entry log2/exp2 tables, Q.18");
  REQUIRE(c.traits != nullptr);
  CHECK(std::string(c.traits->sv_name) == "E2l");
  CHECK(c.traits->table_knobs);
  CHECK(&arch::resolve("exp2log2-w16-l8-e6-f18") == &c);  // resolved once, the same entry
}

TEST_CASE("a family without knobs: the paper's unit and its cost from the formats",
          "[config][model]") {
  const arch::Config& p = arch::resolve("paper");
  CHECK(p.family == "paper");
  CHECK(p.rtl_name == "brdf_unit");
  CHECK(p.params == Params{{"Arch", 0}, {"CosWidth", 16}});
  CHECK(p.knobs.empty());
  CHECK(p.latency_cycles == 5);
  CHECK(std::string(p.traits->sv_name) == "Paper");
  CHECK_FALSE(p.traits->table_knobs);
  // acos diff x frac, A1 x n, slope x n, A x psi, h1 x psi; 448 x (21 + 15) arccos ROM bits and
  // B(n)'s 4 x 2 x 22: the widths the literals of the registry used to spell out.
  REQUIRE(p.mults.size() == 5);
  const int want[5][2] = {{15, 8}, {26, 10}, {22, 10}, {26, 19}, {30, 19}};
  for (int i = 0; i < 5; ++i) {
    CHECK(p.mults[static_cast<std::size_t>(i)].a_bits == want[i][0]);
    CHECK(p.mults[static_cast<std::size_t>(i)].b_bits == want[i][1]);
  }
  CHECK(p.table_bits == 448 * 36 + 176);
  CHECK(arch::multiplier_count(arch::resolve("pow-exact")) == 19);
  CHECK(arch::resolve("pow-exact").mults[0].a_bits == 21);
  CHECK(&arch::resolve("paper:w=16") == &p);
}

TEST_CASE("a knob string: equal to a line gives the line, otherwise a new stable entry",
          "[config][model]") {
  CHECK(&arch::resolve("exp2log2:w=16,l=8,e=6,f=18") == &arch::resolve("exp2log2-w16-l8-e6-f18"));
  const arch::Config& k = arch::resolve("exp2log2:w=17,l=9,e=6,f=19");
  CHECK(k.name == "exp2log2:w=17,l=9,e=6,f=19");
  CHECK(k.family == "exp2log2");
  CHECK_FALSE(k.in_manifest);
  CHECK(k.cos_width == 17);
  CHECK(k.rtl_name == "brdf_unit_exp2log2_w_17_l_9_e_6_f_19");
  CHECK(k.params ==
        Params{{"Arch", 2}, {"CosWidth", 17}, {"LogBits", 9}, {"ExpBits", 6}, {"Frac", 19}});
  CHECK(k.config == "input 17 bits, 512/64-entry log2/exp2 tables, Q.19");
  CHECK(&arch::resolve("exp2log2:f=19,e=6,l=9,w=17") ==
        &k);  // the order of the keys does not matter
}

TEST_CASE("a knob left out takes the family default, its first manifest line", "[config][model]") {
  // exp2log2's default is w16 l6 e6 f20, faithful's w16 l6 e7 f20.
  CHECK(arch::resolve("exp2log2:l=8").name == "exp2log2-w16-l8-e6-f20");
  CHECK(arch::resolve("faithful:w=18").name == "faithful-w18-l6-e7-f20");
  CHECK(arch::resolve("exp2log2:").name == "exp2log2");
  CHECK(arch::resolve("correct:w=16").name == "correct");
}

TEST_CASE("an out-of-range knob names the knob, its family and its range", "[config][model]") {
  CHECK(refusal("exp2log2:l=20") ==
        "'exp2log2:l=20': knob l (index bits of the log2 (faithful: g) table) of exp2log2 must be "
        "1..13, not 20");
  CHECK(refusal("correct:f=40") ==
        "'correct:f=40': knob f (fraction bits of the log and exp intermediates) of correct must "
        "be 24..38, not 40");
  CHECK(refusal("faithful:w=25") ==
        "'faithful:w=25': knob w (input width in bits) of faithful must be 12..24, not 25");
  CHECK(refusal("lyon:w=17") ==
        "'lyon:w=17': knob w (input width in bits) of lyon must be 16..16, not 17");
  CHECK(refusal("lyon:l=3") == "'lyon:l=3': lyon has no knob 'l' (its knobs: w)");
  CHECK(refusal("exp2log2:l=x") == "'exp2log2:l=x': knob l needs a whole number");
  CHECK(refusal("exp2log2:l=7,l=8") == "'exp2log2:l=7,l=8': knob l given twice");
}

TEST_CASE("an unknown name gets the one message: the value, the configurations, the knob form",
          "[config][model]") {
  const std::string families =
      "; or FAMILY:KEY=VALUE,... with a family of exp2log2, faithful, correct, paper, pow-exact, "
      "cheb-rom, "
      "schlick, lyon, minimax, segmented)";
  for (const std::string bad : {"nope", "exp3log3:w=16", "", "Paper"}) {
    INFO(bad);
    const std::string msg = refusal(bad);
    CHECK(msg.rfind(
              "unknown architecture '" + bad + "' (known: paper, pow-exact, exp2log2, cheb-rom, ",
              0) == 0);
    CHECK(msg.find("faithful-w20-l6-e7-f20, correct" + families) != std::string::npos);
    CHECK(msg == arch::unknown_architecture(bad).what());
  }
  CHECK(arch::find("nope") == nullptr);
  CHECK(arch::find("lyon") == &arch::resolve("lyon"));
}

TEST_CASE("every family has traits, in brdf_pkg's order", "[config][model]") {
  const std::vector<arch::Family> f = arch::families();
  REQUIRE(f.size() == 10);
  const char* sv[10] = {"Paper",   "Pow",     "E2l",       "Lyon",     "Cheb",
                        "Schlick", "Minimax", "Segmented", "Faithful", "Correct"};
  const int latency[10] = {5, 10, 3, 4, 5, 2, 5, 5, 4, 4};
  for (std::size_t i = 0; i < f.size(); ++i) {
    CHECK(static_cast<int>(f[i]) == static_cast<int>(i));
    CHECK(std::string(arch::traits(f[i]).sv_name) == sv[i]);
    CHECK(arch::traits(f[i]).latency_cycles == latency[i]);
  }
}
