// The model cache's key: one entry per recipe, and any change to what decides a model's bits
// (a source text, an argument, the top) moves it to another entry.
#include <catch2/catch.hpp>

#include "model/arch.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/models/model_cache.hpp"

using namespace brdf;

namespace {
sim::ModelRecipe paper_recipe() {
  sim::ModelRecipe r;
  r.label = "paper";
  r.top = "brdf_unit";
  r.prefix = "Vbrdf_unit";
  r.sources = sim::config_rtl(arch::resolve("paper"));
  r.args = {"-GArch=0"};
  return r;
}
}  // namespace

TEST_CASE("the model cache keys an entry by everything that decides its bits", "[models]") {
  const sim::ModelRecipe r = paper_recipe();
  const std::string entry = sim::model_entry(r);
  CHECK(entry.rfind(sim::model_cache_dir() + "/Vbrdf_unit-", 0) == 0);
  CHECK(sim::model_entry(paper_recipe()) == entry);
  sim::ModelRecipe text = r;
  text.sources.back().text += "\n// one more line\n";
  CHECK(sim::model_entry(text) != entry);
  sim::ModelRecipe arg = r;
  arg.args = {"-GArch=1"};
  CHECK(sim::model_entry(arg) != entry);
  sim::ModelRecipe trace = r;
  trace.trace = false;
  CHECK(sim::model_entry(trace) != entry);
}

TEST_CASE("a configuration's RTL holds its own tables and declares the others' names", "[models]") {
  auto pkg = [](const std::string& spec) {
    for (const sim::SourceFile& f : sim::config_rtl(arch::resolve(spec))) {
      if (f.path == "common/brdf_rom_pkg.sv") return f.text;
    }
    return std::string();
  };
  const std::string e2l = pkg("exp2log2:w=17,l=9,e=6,f=19");
  CHECK_THAT(e2l, Catch::Contains("TabE2lLogL9F19 = ") && Catch::Contains("TabE2lExpE6F19 = ") &&
                      Catch::Contains("localparam int TabCheb = -1;") &&
                      !Catch::Contains("TabE2lLogL8F18"));
  CHECK_THAT(pkg("cheb-rom"),
             Catch::Contains("TabCheb = 1;") && Catch::Contains("TabMinimax = -1;"));
}
