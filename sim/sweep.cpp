#include "sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "model/coeff_table.hpp"
#include "model/fixed.hpp"
#include "model/nearest.hpp"
#include "model/reference.hpp"
#include "sim/util/error.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/provenance.hpp"
#include "sim/util/timer.hpp"

namespace brdf::sim {
namespace {
bool by_n_then_cos(const Mismatch& a, const Mismatch& b) {
  return a.n_code != b.n_code ? a.n_code < b.n_code : a.cos_code < b.cos_code;
}
}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] {
    return std::invalid_argument("bad shard '" + text + "': expected k/N with 0 <= k < N");
  };
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad();
  auto num = [&](const std::string& s) {
    if (s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) throw bad();
    return static_cast<unsigned>(std::stoul(s));
  };
  Shard s{num(text.substr(0, slash)), num(text.substr(slash + 1))};
  if (s.count == 0 || s.index >= s.count) throw bad();
  return s;
}

std::vector<std::uint32_t> shard_codes(const std::vector<std::uint32_t>& all, const Shard& s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = s.index; i < all.size(); i += s.count) out.push_back(all[i]);
  return out;
}

SweepConfig sweep_config(const arch::Config& a) {
  SweepConfig cfg;
  for (std::uint32_t n = 0; n < kNCodes; ++n) cfg.n_codes.push_back(n);
  cfg.cos_frac = a.cos_width - 2;
  cfg.cos_lo = -static_cast<std::int32_t>(pow2(a.cos_width - 1));
  cfg.cos_hi = static_cast<std::int32_t>(pow2(a.cos_width - 1)) - 1;
  cfg.arch = &a;  // the registry's entries live as long as the program
  cfg.golden_block = a.eval_block;
  cfg.make_unit = [&a] { return make_rtl_unit(a, Model::kLanes); };
  return cfg;
}

double core_cos_threshold(int n) {
  return std::cos(b_table()[static_cast<std::size_t>(n - kNMin)]);
}

std::uint64_t SweepResult::not_nearest() const {
  std::uint64_t c = 0;
  for (const auto& [n, st] : per_n) c += st.not_nearest;
  return c;
}

void SweepResult::merge(const SweepResult& o) {
  if (o.arch != arch)
    throw std::invalid_argument("cannot merge architecture " + o.arch + " into " + arch);
  if (o.engine != engine)
    throw std::invalid_argument("cannot merge engine " + o.engine + " into " + engine);
  if (o.cos_frac != cos_frac) {
    throw std::invalid_argument("cannot merge cos format Q1." + std::to_string(o.cos_frac) +
                                " into Q1." + std::to_string(cos_frac));
  }
  for (std::uint32_t n : o.n_codes) {
    if (std::binary_search(n_codes.begin(), n_codes.end(), n) &&
        !(o.cos_hi < cos_lo || o.cos_lo > cos_hi)) {
      throw std::invalid_argument("results overlap: n code " + std::to_string(n) +
                                  " and cos codes in both");
    }
  }
  for (const auto& [n, st] : o.per_n) per_n[n].merge(st);
  std::vector<std::uint32_t> codes;
  std::set_union(n_codes.begin(), n_codes.end(), o.n_codes.begin(), o.n_codes.end(),
                 std::back_inserter(codes));
  n_codes = codes;
  cos_lo = std::min(cos_lo, o.cos_lo);
  cos_hi = std::max(cos_hi, o.cos_hi);
  vectors += o.vectors;
  mismatches += o.mismatches;
  rtl_cycles += o.rtl_cycles;
  rtl_lanes = std::max(rtl_lanes, o.rtl_lanes);
  wall_s = std::max(wall_s, o.wall_s);
  threads = std::max(threads, o.threads);
  first_mismatches.insert(first_mismatches.end(), o.first_mismatches.begin(),
                          o.first_mismatches.end());
  std::sort(first_mismatches.begin(), first_mismatches.end(), by_n_then_cos);
  if (first_mismatches.size() > kKeptMismatches) first_mismatches.resize(kKeptMismatches);
  shards.insert(shards.end(), o.shards.begin(), o.shards.end());
  if (provenance.is_null()) provenance = o.provenance;
}

namespace {

// What one thread accumulates; joined under a lock at the end.
struct ThreadResult {
  std::uint64_t vectors = 0, mismatches = 0, cycles = 0;
  std::vector<Mismatch> first;
  std::map<int, ErrorStats> per_n;

  // Adds the result of a later n code, keeping the first `keep` mismatches in sweep order.
  void add(const ThreadResult& o, std::size_t keep) {
    vectors += o.vectors, mismatches += o.mismatches, cycles += o.cycles;
    for (const Mismatch& m : o.first) {
      if (first.size() < keep) first.push_back(m);
    }
    for (const auto& [n, st] : o.per_n) per_n[n].merge(st);
  }
};

// One n code's part of the sweep as a result of its own (SweepConfig::on_n_done). It names no
// shard, so that joining the parts does not repeat the run's.
SweepResult n_code_result(const ThreadResult& one, std::uint32_t n_code, const SweepConfig& cfg,
                          const RtlUnit* unit) {
  SweepResult r = empty_result(cfg);
  r.vectors = one.vectors;
  r.mismatches = one.mismatches;
  r.first_mismatches = one.first;
  r.per_n = one.per_n;
  r.n_codes = {n_code};
  r.rtl_cycles = one.cycles;
  r.rtl_lanes = unit != nullptr ? unit->lanes() : 0;
  return r;
}

// The reference t^n of every code of the sweep's range, advanced along the thread's n codes
// (which it takes in increasing order) by PowSeries steps instead of a pow per vector.
struct RefPowers {
  explicit RefPowers(const std::vector<double>& t) : t(t), p(t.size(), 1.0) {}
  // Moves every code from t^n_now to t^n, done lazily per code as its result arrives.
  double advance(std::size_t i, int from, int to) {
    double v = p[i];
    for (int k = from; k < to; ++k) v = PowSeries::step(v, t[i]);
    p[i] = v;
    return v;
  }
  const std::vector<double>& t;
  std::vector<double> p;  // t^n_now
  int n_now = 0;
};

// One n code: the golden model's and the RTL's outputs of the whole block, then compared in
// order, with the error of the RTL's against t^n (and, with edges, against the cell edges).
void sweep_one_n(std::uint32_t n_code, const SweepConfig& cfg, RefPowers& ref, RefPowers* edges,
                 RtlUnit* unit, ThreadResult& tr) {
  const std::uint64_t count = static_cast<std::uint64_t>(cfg.cos_hi - cfg.cos_lo + 1);
  const int n = clamp_n(n_code);
  const bool legal = static_cast<std::uint32_t>(n) == n_code;
  const double core_t = legal ? core_cos_threshold(n) : 2.0;
  const int from = ref.n_now;
  thread_local std::vector<UnitResult> want, rtl_out;
  want.resize(count);
  cfg.golden_block(n_code, cfg.cos_lo, count, want.data());
  // Golden only: the golden outputs stand in for the RTL's (compared with themselves).
  const std::vector<UnitResult>& got = unit != nullptr ? rtl_out : want;
  if (unit != nullptr) {
    rtl_out.resize(count);
    thread_local std::vector<Vector> in;
    in.resize(count);
    for (std::uint64_t i = 0; i < count; ++i)
      in[i] = {cfg.cos_lo + static_cast<std::int32_t>(i), n_code};
    const std::uint64_t before = unit->cycles();
    unit->run_full_rate(in.data(), count, rtl_out.data());
    tr.cycles += unit->cycles() - before;
  }
  // Cell edges (c -+ 1/2 LSB) to the power n: edge i is the lower edge of code i.
  thread_local std::vector<double> edge_pow;
  if (edges != nullptr && legal) {
    edge_pow.resize(count + 1);
    for (std::uint64_t j = 0; j <= count; ++j) edge_pow[j] = edges->advance(j, edges->n_now, n);
    edges->n_now = n;
  }
  const double out_one = static_cast<double>(kOutOne);
  const int frac = cfg.cos_frac;  // locals, so the loop need not reload them after each store
  const bool pow_mode = cfg.ref_pow_per_vector;
  ErrorStats st;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::int32_t c = cfg.cos_lo + static_cast<std::int32_t>(i);
    if (got[i] != want[i]) {
      ++tr.mismatches;
      if (tr.first.size() < cfg.keep_mismatches) tr.first.push_back({c, n_code, got[i], want[i]});
    }
    if (legal) {
      const double ti = ref.t[i];
      const double r = cfg.ref_pow_per_vector ? ref_pow(ti, n) : ref.advance(i, from, n);
      const double y = decode(got[i].spec, kOut);
      st.add(c, got[i].spec, y, r, ti >= core_t && ti > 0.0);
      // The series value carries nearest_code's error bound; pow's does not, so that mode (the
      // benchmark's) takes nearest_code's own estimate.
      st.add_nearest(got[i].spec,
                     pow_mode ? nearest_code(c, n, frac) : nearest_code(c, n, frac, r));
      if (edges != nullptr)
        st.add_cell(y, std::floor(r * out_one + 0.5) / out_one, edge_pow[i], edge_pow[i + 1]);
    }
  }
  tr.vectors += count;
  if (legal) {
    ref.n_now = n;
    tr.per_n[n].merge(st);
  }
}

// The progress line on stderr (redrawn on a terminal, every 2 s otherwise) until every n code is
// done or a thread failed.
void show_progress(const std::atomic<std::size_t>& done, std::size_t total, std::uint64_t per_n,
                   const std::atomic<bool>& failed, const util::Stopwatch& start) {
  const bool tty = ::isatty(2);
  util::Stopwatch since_print;
  while (done < total && !failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (since_print.seconds() < (tty ? 0.25 : 2.0)) continue;
    since_print.restart();
    const double el = start.seconds();
    const std::size_t d = done;
    const double mv = double(d * per_n) / 1e6;
    const double eta = d ? el * double(total - d) / double(d) : 0.0;
    std::fprintf(stderr, "%ssweep: %zu/%zu n codes, %.1f M vectors, %.1f M/s, ETA %.0f s%s",
                 tty ? "\r" : "", d, total, mv, el > 0 ? mv / el : 0.0, eta, tty ? "   " : "\n");
  }
  if (tty) std::fprintf(stderr, "\n");
}

}  // namespace

SweepResult empty_result(const SweepConfig& cfg) {
  SweepResult r;
  r.arch = cfg.arch->name;
  r.engine = cfg.rtl ? "rtl" : "golden";
  r.cos_lo = cfg.cos_lo;
  r.cos_hi = cfg.cos_hi;
  r.cos_frac = cfg.cos_frac;
  return r;
}

SweepResult run_sweep(const SweepConfig& cfg) {
  const auto cos_min = -static_cast<std::int32_t>(pow2(cfg.cos_frac + 1));
  if (cfg.cos_frac < 1 || cfg.cos_frac > 24 || cfg.cos_lo > cfg.cos_hi || cfg.cos_lo < cos_min ||
      cfg.cos_hi > -cos_min - 1) {
    throw std::invalid_argument("bad cos range " + std::to_string(cfg.cos_lo) + ":" +
                                std::to_string(cfg.cos_hi));
  }
  for (std::uint32_t n : cfg.n_codes) {
    if (n >= kNCodes) throw std::invalid_argument("bad n code " + std::to_string(n));
  }
  if (cfg.arch == nullptr || !cfg.golden_block || (cfg.rtl && !cfg.make_unit)) {
    throw std::invalid_argument("sweep: no architecture configured (see sweep_config())");
  }
  // A model never built is built on first use (Verilator and C++, seconds): here, before the
  // clock starts, so wall_s is the sweep's alone.
  if (cfg.rtl) cfg.make_unit();
  const util::Stopwatch start;
  std::vector<double> t(static_cast<std::size_t>(cfg.cos_hi - cfg.cos_lo + 1));
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = ref_t_q(cfg.cos_lo + static_cast<double>(i), cfg.cos_frac);
  }
  std::vector<double> t_edges;
  if (cfg.cell_error) {
    t_edges.resize(t.size() + 1);
    for (std::size_t j = 0; j < t_edges.size(); ++j) {
      t_edges[j] = ref_t_q(cfg.cos_lo + static_cast<double>(j) - 0.5, cfg.cos_frac);
    }
  }

  const unsigned threads = util::thread_count(cfg.threads, cfg.n_codes.size());
  std::vector<std::uint32_t> sorted_codes = cfg.n_codes;
  std::sort(sorted_codes.begin(), sorted_codes.end());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex mu;
  SweepResult res = empty_result(cfg);
  std::exception_ptr error;  // the first thread's failure
  auto work = [&] {
    try {
      std::unique_ptr<RtlUnit> unit;
      if (cfg.rtl) unit = cfg.make_unit();
      ThreadResult tr;
      RefPowers ref(t);
      std::unique_ptr<RefPowers> edges;
      if (cfg.cell_error) edges = std::make_unique<RefPowers>(t_edges);
      // The shared counter hands each thread increasing n codes, as RefPowers needs.
      for (std::size_t i = next++; i < cfg.n_codes.size(); i = next++) {
        ThreadResult one;
        sweep_one_n(sorted_codes[i], cfg, ref, edges.get(), unit.get(), one);
        if (cfg.on_n_done) cfg.on_n_done(n_code_result(one, sorted_codes[i], cfg, unit.get()));
        tr.add(one, cfg.keep_mismatches);
        ++done;
      }
      std::lock_guard<std::mutex> lock(mu);
      res.vectors += tr.vectors;
      res.mismatches += tr.mismatches;
      res.rtl_cycles += tr.cycles;
      if (unit) res.rtl_lanes = unit->lanes();
      res.first_mismatches.insert(res.first_mismatches.end(), tr.first.begin(), tr.first.end());
      for (const auto& [n, st] : tr.per_n) res.per_n[n].merge(st);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      next = cfg.n_codes.size();
      failed = true;
    }
  };
  util::run_workers(threads, work, [&] {
    if (cfg.progress) show_progress(done, cfg.n_codes.size(), t.size(), failed, start);
  });
  if (error) {
    try {
      std::rethrow_exception(error);
    } catch (const InputError&) {
      throw;  // bad input, such as a missing toolchain: exit code 2
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("sweep failed: ") + e.what());
    }
  }
  std::sort(res.first_mismatches.begin(), res.first_mismatches.end(), by_n_then_cos);
  if (res.first_mismatches.size() > cfg.keep_mismatches)
    res.first_mismatches.resize(cfg.keep_mismatches);
  res.n_codes = sorted_codes;
  res.threads = threads;
  res.shards = {cfg.shard.str()};
  res.wall_s = start.seconds();
  res.provenance = util::provenance();
  return res;
}

}  // namespace brdf::sim
