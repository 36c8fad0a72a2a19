// The hardest-to-round inputs: figures from an independent brute force (Python integers over
// every code, k^n mod 2^(14n-15) against 2^(14n-16)), so that a wrong pruning or bound shows.
#include <catch2/catch.hpp>

#include "model/analysis/hardest.hpp"

using namespace brdf;

namespace {
std::uint64_t table_at(const HardestN& h, int a) {
  return h.table.at(static_cast<std::size_t>(a - kTableAccLo));
}
}  // namespace

TEST_CASE("hardest_for_n: the brute-force figures at n = 2, 5, 100, 1000", "[hardest]") {
  const HardestN h2 = hardest_for_n(2, 14, 3);
  CHECK(h2.ties == 128);
  REQUIRE(h2.hardest.size() == 3);
  CHECK(h2.hardest[0].cos_code == 2047);
  CHECK(h2.hardest[1].cos_code == 2049);
  CHECK(h2.hardest[2].cos_code == 6143);
  CHECK(h2.hardest[0].lsb == 1.0 / 8192);
  CHECK(table_at(h2, 20) == 1216);
  CHECK(table_at(h2, 25) == 160);
  CHECK(table_at(h2, 30) == 128);  // the ties only
  CHECK(table_at(h2, 40) == 128);

  const HardestN h5 = hardest_for_n(5, 14, 3);
  CHECK(h5.ties == 0);
  REQUIRE(h5.hardest.size() == 3);
  CHECK(h5.hardest[0].cos_code == 12642);
  CHECK(h5.hardest[0].lsb == Approx(4.872442004533184e-06).epsilon(1e-12));
  CHECK(h5.hardest[1].cos_code == 2221);
  CHECK(h5.hardest[2].cos_code == 3394);
  CHECK(h5.bits_to_round == 33);
  CHECK(table_at(h5, 20) == 931);
  CHECK(table_at(h5, 25) == 29);
  CHECK(table_at(h5, 30) == 3);
  CHECK(table_at(h5, 40) == 0);

  const HardestN h100 = hardest_for_n(100, 14, 3);
  CHECK(h100.hardest.at(0).cos_code == 16170);
  CHECK(h100.hardest.at(0).lsb == Approx(8.101997116544315e-06).epsilon(1e-12));
  CHECK(h100.hardest.at(1).cos_code == 14902);
  CHECK(table_at(h100, 20) == 128);
  CHECK(table_at(h100, 25) == 8);
  CHECK(table_at(h100, 30) == 1);

  const HardestN h1000 = hardest_for_n(1000, 14, 3);
  CHECK(h1000.hardest.at(0).cos_code == 16299);
  CHECK(h1000.hardest.at(0).lsb == Approx(0.0028318378314333313).epsilon(1e-12));
  CHECK(h1000.hardest.at(2).cos_code == 16203);
  CHECK(table_at(h1000, 20) == 10);
  CHECK(table_at(h1000, 25) == 0);
}

TEST_CASE("hardest_for_n: n = 1 sits on the grid, n = 16 has its one tie", "[hardest]") {
  const HardestN h1 = hardest_for_n(1, 14, 3);
  CHECK(h1.ties == 0);
  CHECK(table_at(h1, 20) == 0);
  const HardestN h16 = hardest_for_n(16, 14, 3);
  CHECK(h16.ties == 1);
  CHECK(h16.hardest.at(0).cos_code == 14874);
  CHECK(h16.hardest.at(1).cos_code == 12349);
  CHECK(table_at(h16, 30) == 1);
}
