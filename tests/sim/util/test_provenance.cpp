// Every report's provenance: the fields the results pages stamp, a UTC date, and the source
// tree's commit (this test runs inside the tree, so git names it).
#include <catch2/catch.hpp>
#include <regex>

#include "sim/util/provenance.hpp"

TEST_CASE("provenance: commit, host, CPU, threads and a UTC date", "[util]") {
  const nlohmann::ordered_json p = brdf::util::provenance();
  for (const char* key : {"commit", "host", "cpu", "date"}) {
    INFO(key);
    REQUIRE(p.contains(key));
    CHECK_FALSE(p[key].get<std::string>().empty());
  }
  CHECK(std::regex_match(p["commit"].get<std::string>(),
                         std::regex("[0-9a-f]{7,}(-dirty)?|v?[0-9].*")));
  CHECK(p["threads"].get<unsigned>() >= 1);
  CHECK(std::regex_match(
      p["date"].get<std::string>(),
      std::regex("20[0-9]{2}-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-6][0-9]Z")));
}
