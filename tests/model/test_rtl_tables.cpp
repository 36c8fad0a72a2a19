// The generated RTL (package and ROMs) in rtl/ is exactly what the model generates now.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "model/rtl_gen.hpp"

TEST_CASE("committed rtl/ tables equal a fresh generation from the model", "[rtlgen]") {
  for (const auto& [name, text] : brdf::generate_rtl_sources()) {
    INFO(name << ": regenerate with `build/brdfsim gen-rtl --out rtl`");
    std::ifstream in(std::string(BRDF_RTL_DIR) + "/" + name);
    REQUIRE(in);
    std::stringstream s;
    s << in.rdbuf();
    CHECK(s.str() == text);
  }
}
