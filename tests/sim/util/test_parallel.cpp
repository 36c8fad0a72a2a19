// util::parallel_for, the one thread pool (sweep, render, formal, mutate): every index exactly
// once, each thread's indices increasing, the first exception rethrown after the join.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sim/util/parallel.hpp"

using namespace brdf;

TEST_CASE("parallel_for hands out every index once, in increasing order on each thread", "[util]") {
  for (unsigned threads : {0u, 1u, 3u, 64u}) {
    std::vector<int> hits(1000, 0);
    std::map<std::thread::id, std::vector<std::size_t>> seen;
    std::mutex mu;
    util::parallel_for(hits.size(), threads, [&](std::size_t k) {
      const std::lock_guard<std::mutex> lock(mu);
      ++hits[k];
      seen[std::this_thread::get_id()].push_back(k);
    });
    INFO(threads << " threads");
    CHECK(std::count(hits.begin(), hits.end(), 1) == 1000);
    for (const auto& [id, ks] : seen) CHECK(std::is_sorted(ks.begin(), ks.end()));
    CHECK(seen.size() <= util::thread_count(threads, hits.size()));
  }
}

TEST_CASE("parallel_for rethrows the first exception and stops handing out work", "[util]") {
  std::atomic<int> ran{0};
  CHECK_THROWS_WITH(util::parallel_for(100000, 2,
                                       [&](std::size_t k) {
                                         ++ran;
                                         if (k == 10) throw std::runtime_error("task 10 failed");
                                       }),
                    "task 10 failed");
  CHECK(ran < 100000);
  util::parallel_for(0, 2, [](std::size_t) { FAIL("no task to run"); });
}

TEST_CASE("thread_count: 0 means every core, never more than the tasks, at least 1", "[util]") {
  CHECK(util::thread_count(0, 1000) == std::max(1u, std::thread::hardware_concurrency()));
  CHECK(util::thread_count(8, 3) == 3);
  CHECK(util::thread_count(2, 0) == 1);
  CHECK(util::thread_count(5) == 5);
}
