// The flow scripts filled from sim/flow/templates/ are byte for byte what the C++ generators
// wrote before there were templates: the tool caches (trade-off, gates, ASIC, the mutant model)
// are keyed by these texts. data/old_scripts/ was captured from main's brdfsim at 6eba76a (a
// PATH shim recording each tool's arguments during formal, mutate --mutants 12, tradeoff, emit
// and sweep --engine gates runs of paper and schlick, and formal of an off-manifest exp2log2).
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "model/arch.hpp"
#include "sim/flow/emit.hpp"
#include "sim/flow/formal.hpp"
#include "sim/flow/asic.hpp"
#include "sim/flow/mutate.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/template.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/flow/synthesis.hpp"

namespace {

using namespace brdf;

std::string old_script(const std::string& name) {
  std::ifstream in(std::string(BRDF_FLOW_TEST_DATA) + "/old_scripts/" + name, std::ios::binary);
  if (!in) throw std::runtime_error("no test data old_scripts/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The RTL paths a captured script read (every .sv path with a folder: a harness is read by
// its bare name). They are the run's input, as the folder it ran in.
std::vector<std::string> files_of(const std::string& script) {
  std::vector<std::string> files;
  const std::regex sv(R"((\S+/\S+\.sv)\b)");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), sv);
       it != std::sregex_iterator(); ++it) {
    files.push_back((*it)[1]);
  }
  return files;
}

std::string first_match(const std::string& text, const std::string& re) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(re)))
    throw std::runtime_error("no " + re + " in the captured script");
  return m[1];
}

const std::vector<std::string> kArchs = {"paper", "schlick"};

}  // namespace

TEST_CASE("templates: formal's Yosys script as before, on and off the manifest", "[templates]") {
  for (const std::string name : {"paper", "schlick", "exp2log2:w=17,l=9,e=6,f=19"}) {
    std::string tag =
        std::regex_replace(std::regex_replace(name, std::regex("[:,]"), "-"), std::regex("="), "");
    const std::string old = old_script("formal-" + tag + ".ys");
    INFO(name);
    CHECK(sim::formal::yosys_script(files_of(old), arch::resolve(name),
                                    "/tmp/f28cap/formal/" + name + "/model.smt2") == old);
  }
}

TEST_CASE("templates: mutate's scripts and wrapper as before", "[templates]") {
  for (const std::string& name : kArchs) {
    INFO(name);
    const arch::Config& a = arch::resolve(name);
    const std::string dir = "/tmp/f28cap/mut-" + name + "/work";
    const std::string list = old_script("mutate-list-" + name + ".ys");
    CHECK(sim::mutate::list_script(files_of(list), a, 12, 1, dir + "/list.ys") == list);
    const std::string apply = old_script("mutate-apply-" + name + ".ys");
    CHECK(sim::mutate::apply_script(files_of(apply), a, dir + "/apply.ys", dir + "/mutant.v") ==
          apply);
    // 12 mutants and none: a 4-bit mutsel.
    CHECK(sim::mutate::wrapper_text(a, 4) == old_script("mutant_top-" + name + ".v"));
  }
}

TEST_CASE("templates: the trade-off's Yosys scripts and harnesses as before", "[templates]") {
  for (const std::string& name : kArchs) {
    INFO(name);
    const arch::Config& a = arch::resolve(name);
    const std::string generic = old_script("synth-generic-" + name + ".ys");
    CHECK(sim::tradeoff::generic_synth_script(files_of(generic), a) == generic);
    const std::string reg = a.rtl_name + "_pnr_reg", shift = a.rtl_name + "_pnr_shift";
    const std::string ice40 = old_script("synth-ice40-" + name + ".ys");
    CHECK(sim::tradeoff::ice40_script(files_of(ice40), reg, reg + "-hx8k", -1) == ice40);
    const std::string dsp = old_script("synth-ice40-dsp-" + name + ".ys");
    CHECK(sim::tradeoff::ice40_script(files_of(dsp), shift, shift + "-up5k-dsp", 8) == dsp);
    const sim::pnr::Unit u{a.rtl_name, a.top, a.params, a.cos_width};
    CHECK(sim::pnr::make_wrapper(u, sim::pnr::Harness::kRegistered).text ==
          old_script("harness-" + name + "-" + reg + ".sv"));
    CHECK(sim::pnr::make_wrapper(u, sim::pnr::Harness::kShift).text ==
          old_script("harness-" + name + "-" + shift + ".sv"));
  }
}

TEST_CASE("templates: the ASIC and gate-engine scripts as before", "[templates]") {
  for (const std::string& name : kArchs) {
    INFO(name);
    const arch::Config& a = arch::resolve(name);
    const std::string asic = old_script("asic-" + name + ".ys");
    CHECK(sim::tradeoff::osu_script(files_of(asic), a,
                                    first_match(asic, R"(-constr (\S+)\.constr)")) == asic);
    const std::string gates = old_script("gates-generic-" + name + ".ys");
    CHECK(sim::tradeoff::netlist_script(files_of(gates), a, sim::tradeoff::NetlistKind::kGeneric,
                                        first_match(gates, R"(-o (\S+)\.stat)")) == gates);
  }
}

TEST_CASE("templates: emit's hierarchy script and test bench as before", "[templates]") {
  for (const std::string& name : kArchs) {
    INFO(name);
    const arch::Config& a = arch::resolve(name);
    const std::string hier = old_script("emit-hierarchy-" + name + ".ys");
    CHECK(sim::emit::hierarchy_script(files_of(hier), a,
                                      first_match(hier, R"(tee -q -o (\S+) ls)")) == hier);
    // brdfsim emit's 65,536 vectors.
    CHECK(sim::emit::bench_text(a, 65536, "brdf_unit_vectors.hex") ==
          old_script("tb_brdf_unit-" + name + ".sv"));
  }
}

TEST_CASE("templates: fill replaces every field once and refuses a missing, unused or doubled one",
          "[templates]") {
  using brdf::sim::fill;
  CHECK(fill("a @X@ b @X@ @(posedge clk) x@y.z @Y_2@", {{"X", "@Y_2@"}, {"Y_2", "2"}}) ==
        "a @Y_2@ b @Y_2@ @(posedge clk) x@y.z 2");
  CHECK_THROWS_WITH(fill("@X@ @Z@", {{"X", "1"}}), Catch::Contains("@Z@ has no value"));
  CHECK_THROWS_WITH(fill("@X@", {{"X", "1"}, {"W", "2"}}),
                    Catch::Contains("@W@ is not in the template"));
  CHECK_THROWS_WITH(fill("@X@", {{"X", "1"}, {"X", "2"}}), Catch::Contains("@X@ given twice"));
  CHECK_THROWS_WITH(brdf::sim::fill_template("formal.ys", {}),
                    Catch::Contains("sim/flow/templates/formal.ys"));
  CHECK_THROWS_WITH(brdf::sim::template_text("none.ys"),
                    Catch::Contains("no flow template 'none.ys'"));
}

TEST_CASE("templates: a .ys is one command line, its file's final newline dropped", "[templates]") {
  const std::string& t = brdf::sim::template_text("synth_generic.ys");
  CHECK(t.find('\n') == std::string::npos);
  CHECK(brdf::sim::template_text("pnr_reg.sv").back() == '\n');
}
