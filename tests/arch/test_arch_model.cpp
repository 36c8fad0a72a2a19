// The alternative architectures' golden models: the generated RTL tables are current, the shell
// contract holds, and each is as accurate as its design says (sampled; the sweep is exhaustive).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/arch.hpp"

using namespace brdf;

TEST_CASE("rtl/arch generated tables match the model (regenerate: brdfsim gen-arch-rtl)",
          "[arch][model]") {
  for (const auto& [name, text] : arch::generated_rtl()) {
    std::ifstream f(std::string(BRDF_RTL_DIR) + "/arch/" + name);
    REQUIRE(f);
    std::ostringstream s;
    s << f.rdbuf();
    INFO(name << " differs from the generator: run `brdfsim gen-arch-rtl --dir rtl/arch`");
    CHECK(s.str() == text);
  }
}

TEST_CASE("every architecture keeps brdf_unit's contract", "[arch][model]") {
  for (const auto& a : arch::all()) {
    INFO(a.name);
    CHECK(a.eval(0, 10) == UnitResult{0, 0});
    CHECK(a.eval(-5, 10) == UnitResult{0, 0});
    CHECK(a.eval(kCosMinCode, 0) == UnitResult{0, kFlagNRange});
    CHECK(a.eval(kCosMaxCode, 5).flags == kFlagCosHigh);
    CHECK(a.eval(kCosMaxCode, 5) .spec == a.eval(kCosOne, 5).spec);
    CHECK(a.eval(1000, 1023) == UnitResult{a.eval(1000, 1000).spec, kFlagNRange});
    CHECK(a.eval(kCosOne, 1000).spec == kOutOne);  // 1^n = 1 exactly
    CHECK(a.eval(kCosOne, 1).spec == kOutOne);
  }
}

TEST_CASE("sampled accuracy of pow-exact and exp2log2", "[arch][model]") {
  double pow_max = 0, e2l_max = 0;
  for (int n = 1; n <= 1000; n += 37) {
    for (std::int32_t c = 1; c <= kCosOne; c += 7) {
      const double ref = std::pow(c / 16384.0, n);
      pow_max = std::max(pow_max, std::fabs(arch::pow_core(c, n) / 32768.0 - ref));
      e2l_max = std::max(e2l_max, std::fabs(arch::e2l_core(c, n) / 32768.0 - ref));
    }
  }
  CHECK(pow_max < 8.0 / 32768);  // a few output LSB
  CHECK(e2l_max < 2e-3);
}
