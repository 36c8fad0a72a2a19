#include "sim/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "model/fixed.hpp"
#include "model/reference.hpp"
#include "sim/report/plot.hpp"

namespace brdf::sim {
namespace {

using json = nlohmann::ordered_json;

// psi of a cos code of the sweep's input format (Q1.cos_frac).
double psi_of_code(std::int32_t code, int frac = kCos.frac) {
  return std::acos(ref_t_q(code, frac));
}

// The worst entry over all n of a per-n maximum.
template <typename Get>
std::pair<int, const ErrorStats*> worst(const SweepResult& r, Get get) {
  std::pair<int, const ErrorStats*> w{0, nullptr};
  for (const auto& [n, st] : r.per_n) {
    if (w.second == nullptr || get(st) > get(*w.second)) w = {n, &st};
  }
  return w;
}

// Sums and maxima over the per-n statistics of a range of n (per-n accumulators cover the same
// codes, so they add up rather than ErrorStats::merge).
struct RangeTotals {
  bool any = false;
  std::uint64_t count = 0, differ = 0, mono = 0, not_nearest = 0;
  u128 sq = 0;
  double max_abs = 0, max_rel = 0;
  int max_abs_n = 0;
  std::int32_t max_abs_code = 0;
  std::uint32_t max_display = 0;

  RangeTotals(const SweepResult& r, int lo, int hi) {
    for (const auto& [n, st] : r.per_n) {
      if (n < lo || n > hi) continue;
      any = true;
      count += st.count, differ += st.display_differ, mono += st.monotonic_violations;
      not_nearest += st.not_nearest;
      sq += st.sum_sq_fx;
      if (st.max_abs > max_abs) max_abs = st.max_abs, max_abs_n = n, max_abs_code = st.max_abs_code;
      max_rel = std::max(max_rel, st.max_rel_core);
      max_display = std::max(max_display, st.max_display);
    }
  }
  double rms() const {
    return count ? std::sqrt(std::ldexp(static_cast<double>(sq), -ErrorStats::kSqFrac) /
                             double(count))
                 : 0.0;
  }
  double display_share() const { return count ? double(differ) / double(count) : 0.0; }
};

json stats_json(int n, const ErrorStats& s, int cos_frac) {
  return {{"n", n},
          {"count", s.count},
          {"max_abs", s.max_abs},
          {"max_abs_code", s.max_abs_code},
          {"max_abs_psi", psi_of_code(s.max_abs_code, cos_frac)},
          {"max_abs_ref", s.max_abs_ref},
          {"rms", s.rms()},
          {"max_rel_core", s.max_rel_core},
          {"max_rel_code", s.max_rel_code},
          {"core_count", s.core_count},
          {"max_display", s.max_display},
          {"display_differ", s.display_differ},
          {"display_share", s.display_share()},
          {"monotonic_violations", s.monotonic_violations},
          {"not_nearest", s.not_nearest},
          {"sum_sq_fx", u128_to_string(s.sum_sq_fx)},
          {"first_code", s.first_code},
          {"last_code", s.last_code},
          {"first_out", s.first_out},
          {"last_out", s.last_out}};
}

template <typename T>
T field(const nlohmann::json& j, const char* key, const char* where) {
  if (!j.is_object() || !j.contains(key)) {
    throw std::invalid_argument(std::string("missing field '") + key + "' in " + where);
  }
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(std::string("malformed field '") + key + "' in " + where);
  }
}

std::string wave_command(const Mismatch& m) {
  std::ostringstream o;
  o << "brdfsim wave --n " << m.n_code << " --cos " << std::max(kCosMinCode, m.cos_code - 3) << ":"
    << std::min(kCosMaxCode, m.cos_code + 3) << " --out mismatch_n" << m.n_code << "_cos"
    << m.cos_code << ".fst";
  return o.str();
}

}  // namespace

json sweep_to_json(const SweepResult& r) {
  json j;
  j["engine"] = r.engine;
  j["vectors"] = r.vectors;
  j["mismatches"] = r.mismatches;
  j["wall_s"] = r.wall_s;
  j["threads"] = r.threads;
  j["rtl_cycles"] = r.rtl_cycles;
  j["rtl_lanes"] = r.rtl_lanes;
  j["cos_range"] = {r.cos_lo, r.cos_hi};
  j["cos_frac"] = r.cos_frac;
  j["n_codes"] = r.n_codes;
  j["shards"] = r.shards;
  const auto wa = worst(r, [](const ErrorStats& s) { return s.max_abs; });
  const auto wr = worst(r, [](const ErrorStats& s) { return s.max_rel_core; });
  const auto wd = worst(r, [](const ErrorStats& s) { return static_cast<double>(s.max_display); });
  const RangeTotals all(r, kNMin, kNMax);
  j["max_abs"] = wa.second ? wa.second->max_abs : 0.0;
  if (wa.second) {
    j["max_abs_at"] = {{"n", wa.first},
                       {"cos_code", wa.second->max_abs_code},
                       {"psi", psi_of_code(wa.second->max_abs_code, r.cos_frac)},
                       {"ref", wa.second->max_abs_ref}};
  }
  j["max_rel_core"] = wr.second ? wr.second->max_rel_core : 0.0;
  if (wr.second) j["max_rel_core_at"] = {{"n", wr.first}, {"cos_code", wr.second->max_rel_code}};
  j["rms"] = all.rms();
  j["max_display"] = wd.second ? wd.second->max_display : 0u;
  j["display_share"] = all.display_share();
  j["monotonic_violations"] = all.mono;
  j["not_nearest"] = all.not_nearest;  // against round(t^n) to Q1.15, ties up
  json mm = json::array();
  for (const auto& m : r.first_mismatches) {
    mm.push_back({{"cos_code", m.cos_code},
                  {"n_code", m.n_code},
                  {"rtl", {{"spec", m.rtl.spec}, {"flags", m.rtl.flags}}},
                  {"golden", {{"spec", m.golden.spec}, {"flags", m.golden.flags}}},
                  {"wave", wave_command(m)}});
  }
  j["first_mismatches"] = mm;
  json per = json::array();
  for (const auto& [n, s] : r.per_n) per.push_back(stats_json(n, s, r.cos_frac));
  j["per_n"] = per;
  j["arch"] = r.arch;  // last, after the statistics, as reports have always had them
  if (!r.provenance.is_null()) j["provenance"] = r.provenance;
  return j;
}

SweepResult sweep_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("sweep report is not a JSON object");
  SweepResult r;
  const char* top = "the report";
  // Older reports: without "arch" (from before the field was always written) they are the paper's.
  if (j.contains("arch")) r.arch = field<std::string>(j, "arch", top);
  if (j.contains("provenance"))
    r.provenance = nlohmann::ordered_json::parse(j["provenance"].dump());
  r.engine = field<std::string>(j, "engine", top);
  r.vectors = field<std::uint64_t>(j, "vectors", top);
  r.mismatches = field<std::uint64_t>(j, "mismatches", top);
  r.wall_s = field<double>(j, "wall_s", top);
  r.threads = field<unsigned>(j, "threads", top);
  r.rtl_cycles = field<std::uint64_t>(j, "rtl_cycles", top);
  r.rtl_lanes = j.contains("rtl_lanes") ? field<int>(j, "rtl_lanes", top) : 1;  // older reports
  const auto range = field<std::vector<std::int32_t>>(j, "cos_range", top);
  if (range.size() != 2) throw std::invalid_argument("malformed field 'cos_range' in the report");
  r.cos_lo = range[0], r.cos_hi = range[1];
  r.cos_frac =
      j.contains("cos_frac") ? field<int>(j, "cos_frac", top) : kCos.frac;  // older reports
  r.n_codes = field<std::vector<std::uint32_t>>(j, "n_codes", top);
  r.shards = field<std::vector<std::string>>(j, "shards", top);
  for (const auto& m : field<nlohmann::json>(j, "first_mismatches", top)) {
    const char* w = "a first_mismatches entry";
    const auto rtl = field<nlohmann::json>(m, "rtl", w),
               gold = field<nlohmann::json>(m, "golden", w);
    r.first_mismatches.push_back(
        {field<std::int32_t>(m, "cos_code", w),
         field<std::uint32_t>(m, "n_code", w),
         {field<std::uint32_t>(rtl, "spec", w), field<std::uint32_t>(rtl, "flags", w)},
         {field<std::uint32_t>(gold, "spec", w), field<std::uint32_t>(gold, "flags", w)}});
  }
  for (const auto& e : field<nlohmann::json>(j, "per_n", top)) {
    const char* w = "a per_n entry";
    ErrorStats s;
    const int n = field<int>(e, "n", w);
    s.count = field<std::uint64_t>(e, "count", w);
    s.max_abs = field<double>(e, "max_abs", w);
    s.max_abs_code = field<std::int32_t>(e, "max_abs_code", w);
    s.max_abs_ref = field<double>(e, "max_abs_ref", w);
    s.max_rel_core = field<double>(e, "max_rel_core", w);
    s.max_rel_code = field<std::int32_t>(e, "max_rel_code", w);
    s.core_count = field<std::uint64_t>(e, "core_count", w);
    s.max_display = field<std::uint32_t>(e, "max_display", w);
    s.display_differ = field<std::uint64_t>(e, "display_differ", w);
    s.monotonic_violations = field<std::uint64_t>(e, "monotonic_violations", w);
    s.not_nearest = field<std::uint64_t>(e, "not_nearest", w);
    try {
      s.sum_sq_fx = u128_from_string(field<std::string>(e, "sum_sq_fx", w));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("malformed field 'sum_sq_fx' in a per_n entry");
    }
    s.first_code = field<std::int32_t>(e, "first_code", w);
    s.last_code = field<std::int32_t>(e, "last_code", w);
    s.first_out = field<std::uint32_t>(e, "first_out", w);
    s.last_out = field<std::uint32_t>(e, "last_out", w);
    if (n < kNMin || n > kNMax || r.per_n.count(n)) {
      throw std::invalid_argument("bad or repeated n " + std::to_string(n) + " in per_n");
    }
    r.per_n[n] = s;
  }
  return r;
}

std::string per_n_csv(const SweepResult& r) {
  std::ostringstream o;
  o << "n,count,max_abs,max_abs_code,max_abs_psi,rms,max_rel_core,max_rel_code,core_count,"
       "max_display,display_share,monotonic_violations,not_nearest\n";
  char buf[512];
  for (const auto& [n, s] : r.per_n) {
    std::snprintf(buf, sizeof buf, "%d,%llu,%.9g,%d,%.9g,%.9g,%.9g,%d,%llu,%u,%.9g,%llu,%llu\n", n,
                  static_cast<unsigned long long>(s.count), s.max_abs, s.max_abs_code,
                  psi_of_code(s.max_abs_code, r.cos_frac), s.rms(), s.max_rel_core, s.max_rel_code,
                  static_cast<unsigned long long>(s.core_count), s.max_display, s.display_share(),
                  static_cast<unsigned long long>(s.monotonic_violations),
                  static_cast<unsigned long long>(s.not_nearest));
    o << buf;
  }
  return o.str();
}

std::string summary_table(const SweepResult& r) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%llu vectors (%s engine), %llu mismatches, %.2f s wall on %u threads\n\n",
                static_cast<unsigned long long>(r.vectors), r.engine.c_str(),
                static_cast<unsigned long long>(r.mismatches), r.wall_s, r.threads);
  o << buf;
  const int edges[][2] = {{1, 1},   {2, 2},    {3, 10},     {11, 31},
                          {32, 63}, {64, 255}, {256, 1000}, {1, 1000}};
  std::snprintf(buf, sizeof buf, "%-10s %10s %12s %10s %12s %9s %10s %9s %11s\n", "n", "max abs",
                "(at n, psi)", "rms", "max rel core", "max disp", "disp share", "monotone",
                "not nearest");
  o << buf;
  for (const auto& e : edges) {
    const RangeTotals t(r, e[0], e[1]);
    if (!t.any) continue;
    char range[32];
    std::snprintf(range, sizeof range, e[0] == e[1] ? "%d" : "%d..%d", e[0], e[1]);
    std::snprintf(
        buf, sizeof buf, "%-10s %10.5f %5d, %5.3f %10.2e %11.2f%% %9u %9.2f%% %9llu %11llu\n",
        range, t.max_abs, t.max_abs_n, psi_of_code(t.max_abs_code, r.cos_frac), t.rms(),
        100 * t.max_rel, t.max_display, 100.0 * t.display_share(),
        static_cast<unsigned long long>(t.mono), static_cast<unsigned long long>(t.not_nearest));
    o << buf;
  }
  return o.str();
}

std::string mismatch_listing(const SweepResult& r) {
  std::ostringstream o;
  if (r.mismatches == 0) return "";
  o << r.mismatches << " mismatches; the first " << r.first_mismatches.size() << ":\n";
  char buf[256];
  for (const auto& m : r.first_mismatches) {
    std::snprintf(
        buf, sizeof buf,
        "  cos %6d n %4u: rtl spec 0x%04x (%.6f) flags %u, golden spec 0x%04x (%.6f) flags %u\n"
        "    reproduce: ",
        m.cos_code, m.n_code, m.rtl.spec, decode(m.rtl.spec, kOut), m.rtl.flags, m.golden.spec,
        decode(m.golden.spec, kOut), m.golden.flags);
    o << buf << wave_command(m) << "\n";
  }
  return o.str();
}

void write_sweep_plots(const SweepResult& r, const std::vector<int>& psi_ns, const std::string& dir,
                       arch::VectorEval eval) {
  using namespace brdf::report;
  if (r.per_n.empty()) return;
  Series abs_s{"max |y - cos^n|", {}, {}, Style::kLines, "#1f77b4"};
  Series rel_s{"max relative error in the core (psi <= b(n))", {}, {}, Style::kLines, "#d62728"};
  Series rms_s{"RMS error", {}, {}, Style::kLines, "#2ca02c"};
  for (const auto& [n, s] : r.per_n) {
    abs_s.x.push_back(n), abs_s.y.push_back(s.max_abs);
    rel_s.x.push_back(n), rel_s.y.push_back(s.max_rel_core);
    rms_s.x.push_back(n), rms_s.y.push_back(s.rms());
  }
  Plot p;
  p.title = "Unit (RTL = golden) against cos^n, per n";
  p.xlabel = "specular exponent n";
  p.ylabel = "error";
  p.logx = true;
  p.logy = true;
  p.key = "bottom right";
  p.series = {abs_s, rel_s, rms_s};
  p.hlines = {{0.02, "2 % (the paper's claim)"}, {1.0 / 255, "1 display level"}};
  render_png(p, dir + "/error_vs_n.png");

  Plot q;
  q.title = "Unit output error against the angle, cos in (0, 1]";
  q.xlabel = "psi (rad)";
  q.ylabel = "y - cos^n(psi)";
  q.key = "bottom right";
  for (int n : psi_ns) {
    if (!r.per_n.count(n)) continue;
    Series s{"n = " + std::to_string(n), {}, {}, Style::kLines, ""};
    const auto one = static_cast<std::int32_t>(pow2(r.cos_frac));
    for (std::int32_t c = one; c >= 1; --c) {
      const double t = ref_t_q(c, r.cos_frac), psi = std::acos(t);
      if (psi > 1.6) break;
      const double y = decode(eval(c, static_cast<std::uint32_t>(n)).spec, kOut);
      s.x.push_back(psi), s.y.push_back(y - ref_pow(t, n));
    }
    q.series.push_back(std::move(s));
  }
  q.logx = true;
  q.xrange = Range{0.01, 1.6};
  if (!q.series.empty()) render_png(q, dir + "/error_vs_psi.png");
}

}  // namespace brdf::sim
