// util::hash_hex is FNV-1a 64: the published test vectors of the algorithm (Fowler, Noll, Vo),
// so a cache or verdict file written by one build is found by the next.
#include <catch2/catch.hpp>

#include <string>

#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"

using brdf::util::hash_hex;

TEST_CASE("hash_hex is FNV-1a 64, with the algorithm's published values", "[util]") {
  CHECK(hash_hex("") == "cbf29ce484222325");
  CHECK(hash_hex("a") == "af63dc4c8601ec8c");
  CHECK(hash_hex("foobar") == "85944171f73967e8");
  CHECK(hash_hex(std::string("\0", 1)) == "af63bd4c8601b7df");
}

TEST_CASE("self_exe_hash is the hash of this executable's bytes", "[util]") {
  const std::string& h = brdf::util::self_exe_hash();
  CHECK(h.size() == 16);
  CHECK(h == hash_hex(brdf::util::read_file("/proc/self/exe")));
}
