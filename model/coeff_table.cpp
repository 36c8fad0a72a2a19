#include "coeff_table.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include "chebyshev.hpp"
#include "formats.hpp"

namespace brdf {

std::vector<CoeffRow> coeff_table(const std::vector<int>& ns, double target, unsigned threads) {
  std::vector<CoeffRow> rows(ns.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < ns.size(); i = next++) {
      const int n = ns[i];
      const BSolve s = solve_b(n, target);
      CoeffRow r{};
      r.n = n;
      r.b = s.b;
      r.evaluations = s.evaluations;
      r.cheb = cheb_eq35(n, s.b);
      r.cheb_max_rel = max_rel_error(r.cheb, n, s.b);
      // The fit is defined on the unit's legal n only; past 1000 it extends the last piece.
      r.paper = paper_coeffs(n <= kNMax ? n : kNMax);
      if (n > kNMax) r.paper = {kPaperA.at(n), kPaperB[kBIntervals - 1].at(n), kPaperC};
      r.paper_max_rel = max_rel_error(r.paper, n, s.b);
      rows[i] = r;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return rows;
}

const std::vector<double>& b_table() {
  static const std::vector<double> table = [] {
    std::vector<int> ns;
    for (int n = kNMin; n <= kNMax; ++n) ns.push_back(n);
    std::vector<double> b;
    for (const CoeffRow& r : coeff_table(ns)) b.push_back(r.b);
    return b;
  }();
  return table;
}

}  // namespace brdf
