// util::parallel_for (sim/util/parallel.hpp) is the one worker pool: every index must run
// exactly once whatever the thread count, and an exception must reach the caller.
#include <catch2/catch.hpp>
#include <atomic>
#include <stdexcept>
#include <vector>

#include "sim/util/parallel.hpp"

TEST_CASE("parallel_for runs every index once on any thread count", "[arch][parallel]") {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    std::vector<std::atomic<int>> hits(100);
    brdf::util::parallel_for(hits.size(), threads, [&](std::size_t k) { ++hits[k]; });
    for (const auto& h : hits) REQUIRE(h == 1);
  }
  int calls = 0;
  brdf::util::parallel_for(0, 4, [&](std::size_t) { ++calls; });
  CHECK(calls == 0);
}

TEST_CASE("parallel_for rethrows the first exception after the threads end", "[arch][parallel]") {
  std::atomic<int> ran{0};
  auto f = [&](std::size_t k) {
    ++ran;
    if (k == 3) throw std::runtime_error("item 3");
  };
  CHECK_THROWS_WITH(brdf::util::parallel_for(1000, 2, f), "item 3");
  CHECK(ran < 1000);  // no new index after the failure (the other thread finishes its own)
  CHECK_THROWS_WITH(brdf::util::parallel_for(10, 1, f), "item 3");
}
