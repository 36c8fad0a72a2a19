#include "sim/report/docs_tables.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>
#include <map>

#include "model/arch.hpp"
#include "sim/util/error.hpp"

namespace brdf::sim::docs {
namespace {

using Json = nlohmann::json;
using Row = std::vector<std::string>;

std::string commas(long long v) {
  std::string s = std::to_string(v < 0 ? -v : v);
  for (int k = static_cast<int>(s.size()) - 3; k > 0; k -= 3)
    s.insert(static_cast<std::size_t>(k), ",");
  return (v < 0 ? "-" : "") + s;
}

// A markdown table; `align` holds one 'l' or 'r' per column.
std::string md(const Row& head, const std::string& align, const std::vector<Row>& rows) {
  auto line = [](const Row& cells) {
    std::string s = "|";
    for (const std::string& c : cells) s += " " + c + " |";
    return s + "\n";
  };
  std::string out = line(head) + "|";
  for (char a : align) out += a == 'r' ? "---:|" : "---|";
  out += "\n";
  for (const Row& r : rows) out += line(r);
  return out;
}

// Field `key` of `j`, or InputError naming the file and the field.
const Json& at(const Json& j, const std::string& key, const std::string& file) {
  if (!j.is_object() || !j.contains(key))
    throw InputError("data file '" + file + "' has no field '" + key + "'");
  return j[key];
}

std::string f(const Json& j, const std::string& key, const std::string& file,
              const std::string& fmt) {
  return format_value(at(j, key, file), fmt);
}

// The reports of sub-folder `sub` in manifest order of their "arch" ("paper" first); names the
// manifest does not hold (knob specs) after them, by file name.
std::vector<std::string> in_manifest_order(Data& d, const std::string& sub) {
  std::vector<std::string> files = d.list(sub);
  auto rank = [&](const std::string& file) {
    const Json& j = d.get(file);
    const std::string a = j.is_object() && j.contains("arch") ? j["arch"].dump() : "";
    const auto& all = arch::all();
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (a == "\"" + all[k].name + "\"") return k;
    }
    return all.size();
  };
  std::stable_sort(files.begin(), files.end(),
                   [&](const std::string& x, const std::string& y) { return rank(x) < rank(y); });
  return files;
}

// One row per sweep report of sweep/: the accuracy of every configuration, every input.
Table accuracy(Data& d) {
  Table t{in_manifest_order(d, "sweep"), ""};
  std::vector<Row> rows;
  for (const std::string& file : t.sources) {
    const Json& j = d.get(file);
    rows.push_back({f(j, "arch", file, "%s"), f(j, "vectors", file, "commas"),
                    f(j, "mismatches", file, "commas"), f(j, "max_abs", file, "%.3g"),
                    f(j, "max_rel_core", file, "pctg:3"), f(j, "max_display", file, "%d"),
                    f(j, "display_share", file, "pctg:2"),
                    f(j, "monotonic_violations", file, "commas"),
                    f(j, "not_nearest", file, "commas")});
  }
  t.markdown = md({"configuration", "vectors", "RTL mismatches", "max abs error",
                   "max rel. error in core", "max display error (8-bit levels)",
                   "display codes differing", "monotonicity violations", "results not nearest"},
                  "lrrrrrrrr", rows);
  return t;
}

// hardest.json: the n whose closest non-tie input lies nearest a rounding midpoint, hardest first.
Table hardest(Data& d) {
  const std::string file = "hardest.json";
  std::vector<std::pair<double, Row>> ranked;
  for (const Json& p : at(d.get(file), "per_n", file)) {
    const Json& h = at(p, "hardest", file);
    if (h.empty()) continue;  // every input of this n a tie, or none near a midpoint
    ranked.push_back(
        {at(h[0], "lsb", file).get<double>(),
         {f(p, "n", file, "%d"), f(h[0], "cos_code", file, "%d"), f(h[0], "lsb", file, "%.3g"),
          f(p, "bits_to_round", file, "%d"), f(p, "ties", file, "commas")}});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (ranked.size() > 10) ranked.resize(10);
  std::vector<Row> rows;
  for (auto& r : ranked) rows.push_back(std::move(r.second));
  return {{file},
          md({"n", "hardest cos code", "its distance to a midpoint (LSB)", "bits to round", "ties"},
             "rrrrr", rows)};
}

// hardest.json: the inputs a table must hold beside an approximation of each accuracy.
Table hardest_tables(Data& d) {
  const std::string file = "hardest.json";
  const Json& j = d.get(file);
  const Json& acc = at(j, "accuracies_log2", file);
  const Json& table = at(j, "table", file);
  const int lo = acc.at(0).get<int>();
  std::vector<Row> rows;
  for (std::size_t k = 0; k < table.size(); ++k) {
    rows.push_back(
        {"2^-" + std::to_string(lo + static_cast<int>(k)), format_value(table[k], "commas")});
  }
  return {{file},
          md({"absolute accuracy of the approximation", "inputs the table must hold"}, "rr", rows)};
}

// The trade-off's rows: accuracy, cost and the primary FPGA's figures.
Table tradeoff(Data& d) {
  const std::string file = "tradeoff.json";
  std::vector<Row> rows;
  for (const Json& r : d.get(file)) {
    rows.push_back({f(r, "arch", file, "%s"), f(r, "max_abs", file, "%.3g"),
                    f(r, "max_rel_core", file, "pctg:3"), f(r, "max_display", file, "%d"),
                    f(r, "latency_cycles", file, "%d"), f(r, "latency_ns", file, "%.0f"),
                    f(r, "throughput_mps", file, "%.1f"), f(r, "multipliers", file, "%d"),
                    f(r, "table_bits", file, "commas"), f(r, "yosys_cells", file, "commas"),
                    f(r, "ice40_lcs", file, "commas"), f(r, "fmax_mhz", file, "%.1f")});
  }
  return {{file},
          md({"configuration", "max abs", "max rel. in core", "max display", "latency (cycles)",
              "latency ns", "M results/s", "multipliers", "table bits", "Yosys cells", "iCE40 LCs",
              "Fmax MHz"},
             "lrrrrrrrrrrr", rows)};
}

// The trade-off's ASIC columns (OSU 0.18 um), rows that have them.
Table tradeoff_asic(Data& d) {
  const std::string file = "tradeoff.json";
  std::vector<Row> rows;
  for (const Json& r : d.get(file)) {
    if (at(r, "asic_area_um2", file).is_null()) continue;
    rows.push_back({f(r, "arch", file, "%s"),
                    format_value(r["asic_area_um2"].get<double>() / 1e6, "%.3f"),
                    f(r, "asic_cells", file, "commas"), f(r, "asic_critical_ns", file, "%.2f"),
                    f(r, "energy_pj_per_fragment", file, "%.2f")});
  }
  return {{file},
          md({"configuration", "area mm²", "cells", "critical path ns", "energy pJ/fragment"},
             "lrrrr", rows)};
}

// `brdfsim design`'s winner and its search.
Table design(Data& d) {
  const std::string file = "design.json";
  const Json& j = d.get(file);
  const Json& w = at(j, "winner", file);
  const Json& s = at(j, "search", file);
  if (w.is_null()) throw InputError("data file '" + file + "' names no winner");
  const Row row = {f(at(j, "target", file), "text", file, "%s"),
                   "`" + f(w, "arch", file, "%s") + "`",
                   f(w, "max_abs_lsb", file, "%.2f"),
                   f(w, "multipliers", file, "%d"),
                   f(w, "table_bits", file, "commas"),
                   f(w, "latency_cycles", file, "%d"),
                   f(w, "yosys_cells", file, "commas"),
                   f(s, "candidates", file, "%d"),
                   f(s, "passed_screen", file, "%d"),
                   f(s, "golden_sweeps", file, "%d"),
                   f(s, "wall_s", file, "%.1f")};
  return {{file},
          md({"target", "winner", "max abs (LSB)", "multipliers", "table bits", "latency (cycles)",
              "Yosys cells", "candidates", "passed the screen", "golden sweeps", "search s"},
             "llrrrrrrrrr", {row})};
}

// borders.json: the paper's B(n) and its output at each border of the B(n) pieces.
Table borders(Data& d) {
  const std::string file = "borders.json";
  std::vector<Row> rows;
  for (const Json& b : at(d.get(file), "borders", file)) {
    const Json& fit = at(b, "b_fit", file);
    const Json& out = at(b, "out_lsb", file);
    const std::string rise = f(out, "max_rise", file, "%d");
    rows.push_back(
        {f(b, "n_lo", file, "%d") + "/" + f(b, "n_hi", file, "%d"),
         f(fit, "lo", file, "%.3f") + " → " + f(fit, "hi", file, "%.3f"),
         f(fit, "jump", file, "%+.3f"), f(fit, "step_inside", file, "%+.3f"),
         f(at(b, "b_exact", file), "jump", file, "%+.4f"), f(fit, "jump_q16", file, "%d"),
         rise == "0" ? rise : rise + " (cos " + f(out, "rise_cos_code", file, "%d") + ")",
         f(out, "max_fall", file, "%d") + " (" + f(out, "inside_max_fall", file, "%d") + ")"});
  }
  return {{file},
          md({"border", "B fit n-1 → n", "jump", "the piece's own step", "exact eq. 3.5 jump",
              "RTL jump (Q.16 LSB)", "output rise (LSB)", "output fall (inside the pieces)"},
             "llrrrrrr", rows)};
}

// borders.json: every internal value of the paper's datapath, its range over all inputs
// against its declared width.
Table widths(Data& d) {
  const std::string file = "borders.json";
  std::vector<Row> rows;
  for (const Json& w : at(d.get(file), "widths", file)) {
    const Json& lo_at = at(w, "min_at", file);
    const Json& hi_at = at(w, "max_at", file);
    rows.push_back(
        {f(w, "name", file, "%s"), f(w, "declared", file, "%d"), f(w, "needed", file, "%d"),
         f(w, "min", file, "%.4g") + " .. " + f(w, "max", file, "%.4g"),
         f(w, "bound", file, "%.4g"),
         "(" + format_value(lo_at.at(0), "%d") + ", " + format_value(lo_at.at(1), "%d") + ") / (" +
             format_value(hi_at.at(0), "%d") + ", " + format_value(hi_at.at(1), "%d") + ")"});
  }
  return {{file},
          md({"value", "declared bits", "needed bits", "observed range", "analytic bound",
              "min / max at (cos, n)"},
             "lrrlrl", rows)};
}

// scene-speed/: the large scenes' render times, the ray casting and lighting stage apart (its
// wall time on the machine of the stamp, and the CPU time that a shared machine does not inflate).
Table scene_speed(Data& d) {
  Table t{d.list("scene-speed"), ""};
  std::vector<Row> rows;
  for (const std::string& file : t.sources) {
    const Json& j = d.get(file);
    const std::string scene = f(j, "scene", file, "%s");
    const Json& fr = at(j, "fragments", file);
    const Json& im = at(j, "image", file);
    const Json& wall = at(j, "wall_time_s", file);
    rows.push_back({"`" + scene.substr(scene.find_last_of('/') + 1) + "`",
                    f(im, "width", file, "%d") + "x" + f(im, "height", file, "%d"),
                    f(fr, "total", file, "commas"), f(fr, "sent", file, "commas"),
                    f(wall, "ray_cast_lighting", file, "%.2f"),
                    f(at(j, "cpu_time_s", file), "ray_cast_lighting", file, "%.2f"),
                    f(wall, "total", file, "%.1f")});
  }
  t.markdown = md({"scene", "image", "fragments", "sent to the unit",
                   "ray casting + lighting, wall s", "its CPU s (every thread)", "render, wall s"},
                  "lrrrrrr", rows);
  return t;
}

// `brdfsim bench`: the figures of one run, those it measured.
Table bench(Data& d) {
  const std::string file = "bench.json";
  const Json& j = d.get(file);
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> lines = {
      {"golden model only, full sweep (s)", {"golden_s", "%.2f"}},
      {"co-simulation on the lanes model, full sweep (s)", {"cosim_s", "%.2f"}},
      {"co-simulation on the single-unit model, full sweep (s)", {"cosim_single_model_s", "%.2f"}},
      {"co-simulation against golden (ratio)", {"ratio_cosim_golden", "%.2f"}},
      {"co-simulation, M vectors/s", {"cosim_mvps", "%.1f"}},
      {"co-simulation, 1 thread, M vectors/s", {"cosim_1thread_mvps", "%.1f"}},
      {"thread scaling", {"thread_scaling", "%.2f"}},
      {"Icarus Verilog, M vectors/s", {"icarus_mvps", "%.3f"}},
      {"co-simulation against Icarus (ratio)", {"ratio_icarus", "%.0f"}},
      {"SystemC pipeline, M vectors/s", {"systemc_mvps", "%.2f"}},
      {"co-simulation against SystemC (ratio)", {"ratio_cosim_systemc", "%.1f"}}};
  std::vector<Row> rows = {{"configuration", f(j, "arch", file, "%s")},
                           {"vectors", f(j, "vectors", file, "commas")},
                           {"mismatches", f(j, "mismatches", file, "commas")}};
  for (const auto& [what, key] : lines) {
    if (j.contains(key.first)) rows.push_back({what, format_value(j[key.first], key.second)});
  }
  return {{file}, md({"measurement", "value"}, "lr", rows)};
}

// `brdfsim bench --gates`: each configuration on both engines, the RTL side per vector on one
// thread and the full sweep against golden-only.
Table bench_engines(Data& d) {
  const std::string file = "bench.json";
  std::vector<Row> rows;
  for (const Json& e : at(d.get(file), "engines", file)) {
    rows.push_back({f(e, "arch", file, "%s"), f(e, "engine", file, "%s"),
                    e.value("isa", std::string()).empty() ? "-" : f(e, "isa", file, "%s"),
                    f(e, "rtl_ns_per_vector_1thread", file, "%.2f"),
                    f(e, "full_sweep_s", file, "%.2f"), f(e, "ratio_cosim_golden", file, "%.2f"),
                    f(e, "mismatches", file, "commas")});
  }
  return {{file},
          md({"configuration", "engine", "word", "RTL side, ns per vector (1 thread)",
              "full sweep, s", "against golden-only", "mismatches"},
             "lllrrrr", rows)};
}

// One row per scene run of scene/: the fragments and the image's difference from cos^n.
Table scene(Data& d) {
  Table t{d.list("scene"), ""};
  std::vector<Row> rows;
  for (const std::string& file : t.sources) {
    const Json& j = d.get(file);
    const Json& fr = at(j, "fragments", file);
    const Json& diff = at(at(j, "difference", file), "hardware_vs_reference", file);
    const Json& im = at(j, "image", file);
    rows.push_back({"`" + f(j, "scene", file, "%s") + "`",
                    f(j, "arch", file, "%s") + " (" + f(j, "engine", file, "%s") + ")",
                    f(im, "width", file, "%d") + "x" + f(im, "height", file, "%d"),
                    f(fr, "total", file, "commas"), f(fr, "sent", file, "commas"),
                    f(fr, "distinct_inputs", file, "commas"), f(diff, "max_8bit", file, "%d"),
                    f(diff, "mean_8bit", file, "%.2f"), f(diff, "psnr_db", file, "%.1f"),
                    f(diff, "share_pixels_differing", file, "pct:1")});
  }
  t.markdown = md({"scene", "configuration (engine)", "image", "fragments", "sent to the unit",
                   "distinct inputs", "max error (levels)", "mean error (levels)", "PSNR dB",
                   "pixels differing"},
                  "llrrrrrrrr", rows);
  return t;
}

std::string check(const Json& c, const std::string& mode, const std::string& file) {
  const Json& k = at(c, mode, file);
  return (at(k, "passed", file).get<bool>() ? "passed, " : "FAILED, ") +
         f(k, "seconds", file, "%.1f") + " s";
}

// formal.json: every configuration's stream contract.
Table formal(Data& d) {
  const std::string file = "formal.json";
  const Json& j = d.get(file);
  std::vector<Row> rows;
  for (const Json& c : at(j, "configs", file)) {
    rows.push_back({f(c, "arch", file, "%s"), f(c, "latency_cycles", file, "%d"),
                    f(c, "depth", file, "%d"), check(c, "bmc", file), check(c, "induction", file),
                    check(c, "cover", file), at(c, "proven", file).get<bool>() ? "yes" : "**no**"});
  }
  return {{file},
          md({"configuration", "latency (cycles)", "depth", "BMC", "induction", "cover", "proven"},
             "lrrllll", rows)};
}

// One row per mutation report of mutation/.
Table mutation(Data& d) {
  Table t{in_manifest_order(d, "mutation"), ""};
  std::vector<Row> rows;
  for (const std::string& file : t.sources) {
    const Json& j = d.get(file);
    rows.push_back(
        {f(j, "arch", file, "%s"), f(j, "mutants", file, "%d"), f(j, "killed", file, "%d"),
         f(j, "survived", file, "%d"), f(j, "equivalent", file, "%d"),
         f(j, "test_gaps", file, "%d"), f(j, "score", file, "%.4g"),
         at(j, "classified", file).get<bool>() ? f(j, "score_exhaustive", file, "%.4g") : "-",
         f(j, "seed", file, "%d")});
  }
  t.markdown = md({"configuration", "mutants", "killed by the quick suite", "survived",
                   "equivalent", "test gaps", "score", "exhaustive score", "seed"},
                  "lrrrrrrrr", rows);
  return t;
}

const std::map<std::string, std::function<Table(Data&)>>& tables() {
  static const std::map<std::string, std::function<Table(Data&)>> t = {
      {"accuracy", accuracy},
      {"borders", borders},
      {"widths", widths},
      {"hardest", hardest},
      {"hardest-tables", hardest_tables},
      {"tradeoff", tradeoff},
      {"tradeoff-asic", tradeoff_asic},
      {"design", design},
      {"bench", bench},
      {"bench-engines", bench_engines},
      {"scene", scene},
      {"scene-speed", scene_speed},
      {"formal", formal},
      {"mutation", mutation}};
  return t;
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& x : items) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Where a report was measured: its commit and machine (the date apart).
std::string describe(const Json& p) {
  auto s = [&](const char* k) {
    return p.contains(k) ? p[k].get<std::string>() : std::string("?");
  };
  std::string threads = p.contains("threads") ? ", " + p["threads"].dump() + " threads" : "";
  return "commit `" + s("commit") + "` on " + s("host") + " (" + s("cpu") + threads + ")";
}

}  // namespace

Table build_table(const std::string& name, Data& data) {
  const auto& t = tables();
  const auto it = t.find(name);
  if (it == t.end()) {
    std::string known;
    for (const auto& [n, fn] : t) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown table '" + name + "' (known: " + known + ")");
  }
  return it->second(data);
}

std::string stamp(const std::vector<std::string>& sources, Data& data) {
  struct Run {
    std::string where, first, last;  // one commit and machine, the dates of its files
  };
  std::vector<Run> runs;
  std::vector<std::string> unrecorded;
  for (const std::string& file : sources) {
    const Json& j = data.get(file);
    // tradeoff.json is an array of rows, each carrying the run's provenance.
    const Json& holder = j.is_array() && !j.empty() ? j[0] : j;
    if (!holder.is_object() || !holder.contains("provenance")) {
      unrecorded.push_back(file);
      continue;
    }
    const Json& p = holder["provenance"];
    const std::string where = describe(p);
    const std::string date = p.value("date", "?");
    auto it =
        std::find_if(runs.begin(), runs.end(), [&](const Run& r) { return r.where == where; });
    if (it == runs.end()) {
      runs.push_back({where, date, date});
    } else {
      it->first = std::min(it->first, date), it->last = std::max(it->last, date);
    }
  }
  std::string out;
  for (const Run& r : runs) {
    out += (out.empty() ? "Measured at " : "; ") + r.where + ", " + r.first +
           (r.first == r.last ? "" : " to " + r.last);
  }
  if (!unrecorded.empty()) {
    out += out.empty() ? "Commit and machine not recorded" : "; commit and machine not recorded";
    out += unrecorded.size() <= 3 ? " in " + join(unrecorded)
                                  : " in " + std::to_string(unrecorded.size()) + " of " +
                                        std::to_string(sources.size()) + " files";
  }
  const std::string dir = sources[0].substr(0, sources[0].rfind('/') + 1);
  const std::string files =
      sources.size() <= 3 ? join(sources) : dir + " (" + std::to_string(sources.size()) + " files)";
  return "<sub>" + out + ". Data: " + files + ".</sub>\n";
}

namespace {

// snprintf into a string as long as the text needs: a note can be longer than any fixed buffer
// (a 128-byte one cut a trade-off note in correct-rounding.md short).
template <class... Args>
std::string printed(const char* fmt, Args... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  if (n <= 0) return "";
  std::string s(static_cast<std::size_t>(n), '\0');
  std::snprintf(s.data(), s.size() + 1, fmt, args...);
  return s;
}

}  // namespace

std::string format_value(const Json& v, const std::string& fmt) {
  if (v.is_null()) return "-";
  if (fmt == "commas") {
    if (!v.is_number_integer())
      throw InputError("format 'commas' needs an integer, not " + v.dump());
    return commas(v.get<long long>());
  }
  // A scaled number: a share as a percentage (D decimals, S digits) or an error in output LSBs
  // of Q1.15 (S digits).
  struct Scaled {
    const char* prefix;
    double scale;
    const char* printf;
  };
  static const Scaled kScaled[] = {
      {"pct:", 100.0, "%.*f %%"}, {"pctg:", 100.0, "%.*g %%"}, {"lsb:", 32768.0, "%.*g"}};
  for (const Scaled& sc : kScaled) {
    if (fmt.rfind(sc.prefix, 0) != 0) continue;
    if (!v.is_number()) throw InputError("format '" + fmt + "' needs a number, not " + v.dump());
    const std::string digits = fmt.substr(fmt.find(':') + 1);
    if (digits.size() != 1 || !std::isdigit(static_cast<unsigned char>(digits[0]))) {
      throw InputError("bad format '" + fmt + "': pct:D, pctg:S or lsb:S, D and S one digit");
    }
    return printed(sc.printf, digits[0] - '0', sc.scale * v.get<double>());
  }
  if (fmt.size() < 2 || fmt[0] != '%' || fmt.find('%', 1) != std::string::npos) {
    throw InputError("bad format '" + fmt +
                     "': a printf conversion, 'commas', 'pct:D', 'pctg:S' or 'lsb:S'");
  }
  const char conv = fmt.back();
  if (conv == 's') {
    const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
    return printed(fmt.c_str(), text.c_str());
  }
  if (conv == 'd') {
    if (!v.is_number_integer())
      throw InputError("format '" + fmt + "' needs an integer, not " + v.dump());
    return printed((fmt.substr(0, fmt.size() - 1) + "lld").c_str(), v.get<long long>());
  }
  if (std::string("fgeFGE").find(conv) != std::string::npos) {
    if (!v.is_number()) throw InputError("format '" + fmt + "' needs a number, not " + v.dump());
    return printed(fmt.c_str(), v.get<double>());
  }
  throw InputError("bad format '" + fmt +
                   "': a printf conversion, 'commas', 'pct:D', 'pctg:S' or 'lsb:S'");
}

}  // namespace brdf::sim::docs
