// Metric accumulators: merging shards in any order equals one pass over all codes, exactly.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "model/metrics.hpp"

using namespace brdf;

TEST_CASE("merging code ranges forwards, backwards or pairwise equals one-pass accumulation",
          "[metrics]") {
  const unsigned seed = GENERATE(1u, 2u, 3u, 4u);
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int N = 5000;
  struct Sample {
    std::uint32_t out;
    double y, ref;
    bool core;
  };
  std::vector<Sample> s(N);
  for (auto& x : s) {
    x.out = rng() % 32769;
    x.y = x.out / 32768.0;
    x.ref = u(rng);
    x.core = u(rng) < 0.3;
  }
  ErrorStats one;
  auto nearest = [](const Sample& x) { return static_cast<std::uint32_t>(x.ref * 32768.0 + 0.5); };
  for (int c = 0; c < N; ++c) {
    one.add(c - 100, s[c].out, s[c].y, s[c].ref, s[c].core);
    one.add_nearest(s[c].out, nearest(s[c]));
  }
  // Split at random points and accumulate each piece on its own.
  std::vector<int> cuts = {0, N};
  for (int i = 0; i < 7; ++i) cuts.push_back(1 + static_cast<int>(rng() % (N - 1)));
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<ErrorStats> parts;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    ErrorStats p;
    for (int c = cuts[k]; c < cuts[k + 1]; ++c) {
      p.add(c - 100, s[c].out, s[c].y, s[c].ref, s[c].core);
      p.add_nearest(s[c].out, nearest(s[c]));
    }
    parts.push_back(p);
  }
  ErrorStats forwards, backwards;
  for (const auto& p : parts) forwards.merge(p);
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) backwards.merge(*it);
  // Pairwise, as a reduction tree over threads would join them.
  std::vector<ErrorStats> level = parts;
  while (level.size() > 1) {
    std::vector<ErrorStats> up;
    for (std::size_t k = 0; k < level.size(); k += 2) {
      if (k + 1 < level.size()) {
        ErrorStats right = level[k + 1];
        right.merge(level[k]);  // the earlier range joins the later one: order of the call is free
        up.push_back(right);
      } else {
        up.push_back(level[k]);
      }
    }
    level = up;
  }
  for (const ErrorStats* m : {&forwards, &backwards, &level[0]}) {
    CHECK(*m == one);
    CHECK(m->rms() == one.rms());
  }
  CHECK(one.monotonic_violations > 0);  // random outputs: the counter is exercised
  CHECK(one.not_nearest > 0);
}

TEST_CASE("overlapping ranges refuse to merge", "[metrics]") {
  ErrorStats a, b;
  for (int c = 0; c < 10; ++c) a.add(c, 0, 0, 0, false);
  for (int c = 5; c < 15; ++c) b.add(c, 0, 0, 0, false);
  CHECK_THROWS_AS(a.merge(b), std::invalid_argument);
}

TEST_CASE("metric definitions on hand-made samples", "[metrics]") {
  ErrorStats s;
  s.add(1, 100, 0.5, 0.5, true);  // exact
  s.add(2, 90, 0.4, 0.5, true);   // falls: a monotonicity violation; rel 0.2; display 26
  s.add(3, 95, 0.3, 0.0, false);  // ref 0: not in the core, no relative error
  s.add_nearest(100, 100);
  s.add_nearest(90, 91);  // one code off the nearest
  s.add_nearest(95, 95);
  CHECK(s.not_nearest == 1);
  CHECK(s.count == 3);
  CHECK(s.monotonic_violations == 1);
  CHECK(s.max_abs == Approx(0.3));
  CHECK(s.max_abs_code == 3);
  CHECK(s.max_rel_core == Approx(0.2));
  CHECK(s.core_count == 2);
  CHECK(s.max_display == 77);  // round(76.5) = 77 vs 0
  CHECK(s.display_differ == 2);
  CHECK(s.rms() == Approx(std::sqrt((0.01 + 0.09) / 3)).epsilon(1e-12));
  CHECK(u128_from_string(u128_to_string(s.sum_sq_fx)) == s.sum_sq_fx);
  CHECK_THROWS(u128_from_string("12x"));
}
