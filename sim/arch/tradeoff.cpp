#include "sim/arch/tradeoff.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "model/arch.hpp"
#include "sim/arch/arch_units.hpp"
#include "sim/cli/io.hpp"
#include "sim/report/plot.hpp"
#include "sim/sweep.hpp"

namespace brdf::sim::tradeoff {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// FNV-1a 64 over the RTL text and the command: the cache key.
std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command, returns its combined output; throws on a non-zero exit.
std::string run_cmd(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) out += buf.data();
  const int rc = ::pclose(p);
  if (rc != 0) throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + cmd + "\n" + out);
  return out;
}

// Output of `cmd`, from OUT/cache/<tag>-<hash>.log when the RTL and the command are unchanged.
std::string cached(const std::string& dir, const std::string& tag, const std::string& key,
                   const std::string& cmd) {
  const std::string path = dir + "/cache/" + tag + "-" + hash_hex(key + "\n" + cmd) + ".log";
  // A failure is cached too (a design that does not fit stays not fitting until its RTL changes).
  static const std::string kFailed = "FAILED\n";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    const std::string text = read_all(path);
    if (text.compare(0, kFailed.size(), kFailed) == 0) throw std::runtime_error(text.substr(kFailed.size()));
    return text;
  }
  std::string out;
  try {
    out = run_cmd(cmd);
  } catch (const std::runtime_error& e) {
    cli::write_file_atomic(path, kFailed + e.what());
    throw;
  }
  cli::write_file_atomic(path, out);
  return out;
}

std::string files_joined(const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += f + " ";  // inside a quoted yosys script: no quotes
  return s;
}

long last_number_after(const std::string& text, const std::string& label) {
  const std::regex re(label + R"(\s*(\d+))");
  long v = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    v = std::stol((*it)[1]);
  }
  return v;
}

std::vector<std::uint32_t> quick_n_codes() { return {0, 1, 2, 8, 31, 64, 255, 256, 700, 1000, 1023}; }

}  // namespace

std::vector<Row> run(const Options& opts) {
  std::vector<std::string> names = opts.archs;
  if (names.empty()) {
    for (const auto& a : arch::all()) names.push_back(a.name);
  }
  cli::ensure_dir(opts.out);
  cli::ensure_dir(opts.out + "/cache");
  std::vector<Row> rows;
  for (const std::string& name : names) {
    const arch::ArchInfo* a = arch::find(name);
    if (a == nullptr) {
      throw std::invalid_argument("unknown architecture '" + name + "' (known: " + arch::names() + ")");
    }
    Row r;
    r.arch = a->name;
    r.config = a->config;
    r.top = a->top;
    r.latency_cycles = a->latency_cycles;
    r.initiation_interval = a->initiation_interval;
    r.multipliers = arch::multiplier_count(*a);
    for (const auto& m : a->mults) {
      r.multiplier_widths += (r.multiplier_widths.empty() ? "" : ", ") + std::to_string(m.count) + "x " +
                             std::to_string(m.a_bits) + "x" + std::to_string(m.b_bits);
    }
    r.table_bits = a->table_bits;

    SweepConfig cfg;
    if (opts.quick) {
      cfg.n_codes = quick_n_codes();
    } else {
      for (std::uint32_t n = 0; n < kNCodes; ++n) cfg.n_codes.push_back(n);
    }
    cfg.threads = opts.threads;
    cfg.progress = opts.progress;
    arch_rtl::configure_sweep(name, cfg);
    if (opts.progress) std::cerr << "tradeoff: sweeping " << name << "\n";
    const SweepResult s = run_sweep(cfg);
    r.vectors = s.vectors;
    r.mismatches = s.mismatches;
    r.sweep_s = s.wall_s;
    std::uint64_t count = 0, differ = 0;
    long double sum_sq = 0;
    for (const auto& [n, st] : s.per_n) {
      if (st.max_abs > r.max_abs) r.max_abs = st.max_abs, r.max_abs_n = n;
      r.max_rel_core = std::max(r.max_rel_core, st.max_rel_core);
      r.max_display = std::max(r.max_display, st.max_display);
      r.monotonic_violations += st.monotonic_violations;
      count += st.count;
      differ += st.display_differ;
      sum_sq += static_cast<long double>(st.sum_sq_fx) / 0x1p62L;
    }
    r.rms = count ? static_cast<double>(std::sqrt(sum_sq / count)) : 0.0;
    r.display_share = count ? double(differ) / double(count) : 0.0;

    if (!opts.skip_synth) {
      const auto files = arch_rtl::rtl_files(name);
      std::string key;
      for (const auto& f : files) key += read_all(f);
      if (opts.progress) std::cerr << "tradeoff: yosys synth " << a->top << "\n";
      const std::string ys = "yosys -q -p " +
                             shell_quote("read_verilog -sv " + files_joined(files) + "; synth -flatten -top " +
                                         a->top + "; tee -o /dev/stdout stat");
      const long cells = last_number_after(cached(opts.out, a->top + "-synth", key, ys), "Number of cells:");
      if (cells >= 0) r.yosys_cells = cells;
      if (!opts.skip_pnr) {
        if (opts.progress) std::cerr << "tradeoff: synth_ice40 + nextpnr-ice40 " << a->top << "\n";
        const std::string json = opts.out + "/cache/" + a->top + "-" + hash_hex(key) + ".json";
        const std::string pnr = "yosys -q -p " +
                                shell_quote("read_verilog -sv " + files_joined(files) + "; synth_ice40 -top " +
                                            a->top + " -json " + json) +
                                " && nextpnr-ice40 --hx8k --package ct256 --json " + shell_quote(json) +
                                " --freq 12 --seed 1 --timing-allow-fail";
        std::string log;
        try {
          log = cached(opts.out, a->top + "-pnr", key, pnr);
        } catch (const std::exception& e) {
          // Typically: the design does not fit the device. Recorded, not fatal.
          const std::string msg = e.what();
          r.pnr_note = msg.find("Unable to place") != std::string::npos ||
                               msg.find("more than available") != std::string::npos
                           ? "does not fit iCE40 HX8K"
                           : "place and route failed";
          if (opts.progress) std::cerr << "tradeoff: " << a->top << ": " << r.pnr_note << "\n";
        }
        const long luts = last_number_after(log, R"(ICESTORM_LC:)");
        if (luts >= 0) r.ice40_luts = luts;
        const std::regex fre(R"(Max frequency for clock[^:]*:\s*([0-9.]+) MHz)");
        for (auto it = std::sregex_iterator(log.begin(), log.end(), fre); it != std::sregex_iterator(); ++it) {
          r.fmax_mhz = std::stod((*it)[1]);
        }
      }
    }
    rows.push_back(r);
  }
  return rows;
}

nlohmann::ordered_json to_json(const std::vector<Row>& rows, const Options& opts) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const Row& r : rows) {
    nlohmann::ordered_json e;
    e["arch"] = r.arch;
    e["config"] = r.config;
    e["top"] = r.top;
    e["quick"] = opts.quick;
    e["vectors"] = r.vectors;
    e["mismatches"] = r.mismatches;
    e["max_abs"] = r.max_abs;
    e["max_abs_n"] = r.max_abs_n;
    e["max_rel_core"] = r.max_rel_core;
    e["rms"] = r.rms;
    e["max_display"] = r.max_display;
    e["display_share"] = r.display_share;
    e["monotonic_violations"] = r.monotonic_violations;
    e["latency_cycles"] = r.latency_cycles;
    e["initiation_interval"] = r.initiation_interval;
    e["multipliers"] = r.multipliers;
    e["multiplier_widths"] = r.multiplier_widths;
    e["table_bits"] = r.table_bits;
    e["yosys_cells"] = r.yosys_cells ? nlohmann::ordered_json(*r.yosys_cells) : nlohmann::ordered_json();
    e["ice40_luts"] = r.ice40_luts ? nlohmann::ordered_json(*r.ice40_luts) : nlohmann::ordered_json();
    e["fmax_mhz"] = r.fmax_mhz ? nlohmann::ordered_json(*r.fmax_mhz) : nlohmann::ordered_json();
    e["pnr_note"] = r.pnr_note;
    e["sweep_s"] = r.sweep_s;
    j.push_back(e);
  }
  return j;
}

std::string to_markdown(const std::vector<Row>& rows, const Options& opts) {
  std::ostringstream s;
  char buf[512];
  s << "| arch | mismatches | max abs | max rel (core) | rms | max display | display share | "
       "monotonic viol. | latency | mults | table bits | Yosys cells | iCE40 LC | Fmax MHz |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %llu | %.3g | %.3g | %.3g | %u | %.2f %% | %llu | %d | %d | %lld | ",
                  r.arch.c_str(), static_cast<unsigned long long>(r.mismatches), r.max_abs, r.max_rel_core,
                  r.rms, r.max_display, 100.0 * r.display_share,
                  static_cast<unsigned long long>(r.monotonic_violations), r.latency_cycles, r.multipliers,
                  static_cast<long long>(r.table_bits));
    s << buf << (r.yosys_cells ? std::to_string(*r.yosys_cells) : "-") << " | "
      << (r.ice40_luts ? std::to_string(*r.ice40_luts) : "-") << " | ";
    if (r.fmax_mhz) {
      std::snprintf(buf, sizeof buf, "%.1f", *r.fmax_mhz);
      s << buf;
    } else {
      s << (r.pnr_note.empty() ? "-" : r.pnr_note);
    }
    s << " |\n";
  }
  s << "\n" << (opts.quick ? "Quick run: n codes 0,1,2,8,31,64,255,256,700,1000,1023 only.\n"
                           : "Exhaustive: all 65536 cos codes x 1024 n codes per architecture.\n");
  s << "Errors against cos^n of the decoded input code; relative error inside psi <= b(n).\n";
  return s.str();
}

void write_plots(const std::vector<Row>& rows, const std::string& dir) {
  // One point per architecture (its own key entry and colour) on a log error axis; left max
  // abs, right rms (which separates paper and cheb-rom, equal in max abs: both cut the tail);
  // a staircase through the Pareto points.
  auto panel = [&](const std::string& xlabel, auto xof, bool logx, bool rms) {
    report::Plot p;
    p.xlabel = xlabel;
    p.ylabel = rms ? "rms error against cos^n" : "max abs error against cos^n";
    p.title = rms ? "rms error" : "max abs error";
    p.logy = true;
    p.logx = logx;
    // The key sits in the max-abs panel's bottom left, kept empty by a y range down to 1e-5
    // (nothing small is that accurate); the rms panel uses the same colours.
    p.key = rms ? "off" : "bottom left";
    if (!rms) p.yrange = report::Range{1e-5, 1.0};
    std::vector<std::pair<double, double>> pts;
    for (const Row& r : rows) {
      const double x = xof(r);
      if (!(x > 0)) continue;
      const double y = std::max(rms ? r.rms : r.max_abs, 1e-7);
      char name[160];
      std::snprintf(name, sizeof name, "%s (%d mult.)", r.arch.c_str(), r.multipliers);
      report::Series s;
      s.name = name;
      s.x = {x};
      s.y = {y};
      s.style = report::Style::kPoints;
      s.width = 3.0;
      p.series.push_back(s);
      pts.push_back({x, y});
    }
    std::sort(pts.begin(), pts.end());
    report::Series f;
    f.name = "Pareto frontier";
    f.style = report::Style::kDashed;
    f.color = "gray50";
    f.width = 1.5;
    double best = INFINITY;
    for (const auto& [x, y] : pts) {
      if (y < best) {
        if (!f.x.empty()) f.x.push_back(x), f.y.push_back(best);  // the step down happens at x
        f.x.push_back(x);
        f.y.push_back(y);
        best = y;
      }
    }
    if (f.x.size() > 1) p.series.push_back(f);
    return p;
  };
  auto figure = [&](const std::string& title, const std::string& xlabel, auto xof, bool logx,
                    std::optional<report::Range> xr, const std::string& png) {
    report::Figure fig;
    fig.title = title;
    fig.cols = 2;
    fig.width_px = 1500;
    fig.height_px = 650;
    fig.panels = {panel(xlabel, xof, logx, false), panel(xlabel, xof, logx, true)};
    for (auto& p : fig.panels) p.xrange = xr;
    report::render_png(fig, dir + "/" + png);
  };
  figure("Accuracy vs latency (every architecture fully pipelined, 1 result per clock)",
         "latency (cycles)", [](const Row& r) { return double(r.latency_cycles); }, false,
         report::Range{0, 12}, "pareto_latency.png");
  bool have_cells = false;
  for (const Row& r : rows) have_cells |= r.yosys_cells.has_value();
  if (have_cells) {
    figure("Accuracy vs area (Yosys generic cells after synth -flatten)", "Yosys generic cells",
           [](const Row& r) { return r.yosys_cells ? double(*r.yosys_cells) : 0.0; }, true,
           std::nullopt, "pareto_area.png");
  }
}

}  // namespace brdf::sim::tradeoff
