// brdfsim hardest: per n, the inputs whose exact t^n lies closest to a rounding midpoint, the
// exact ties, the accuracy that rounds all others without a table, and the table sizes.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "model/analysis/hardest.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/ranges.hpp"
#include "sim/report/plot.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/provenance.hpp"
#include "sim/util/timer.hpp"

namespace brdf::cli {
namespace {

using json = nlohmann::ordered_json;

// The figures over every n: ties, checks and table sizes add up; the hardest is the closest.
struct Totals {
  std::uint64_t ties = 0, checks = 0;
  int bits = 0;
  std::vector<std::uint64_t> table = std::vector<std::uint64_t>(kTableAccHi - kTableAccLo + 1, 0);
  const HardestN* worst = nullptr;

  explicit Totals(const std::vector<HardestN>& per_n) {
    for (const HardestN& h : per_n) {
      ties += h.ties, checks += h.exact_checks, bits = std::max(bits, h.bits_to_round);
      for (std::size_t i = 0; i < table.size(); ++i) table[i] += h.table[i];
      if (!h.hardest.empty() && (worst == nullptr || h.hardest[0].lsb < worst->hardest[0].lsb))
        worst = &h;
    }
  }
};

json hardest_json(const std::vector<HardestN>& per_n, int frac) {
  json j;
  j["provenance"] = util::provenance();
  j["cos_frac"] = frac;
  j["rounding"] = "Q1.15, nearest, ties up";
  j["accuracies_log2"] = {kTableAccLo, kTableAccHi};
  const Totals tot(per_n);
  j["ties"] = tot.ties;
  j["bits_to_round"] = tot.bits;
  if (tot.worst != nullptr) {
    const HardestN& w = *tot.worst;
    j["hardest"] = {{"n", w.n},
                    {"cos_code", w.hardest[0].cos_code},
                    {"lsb", w.hardest[0].lsb},
                    {"bits_to_round", w.bits_to_round}};
  }
  // table[i]: inputs an approximation within 2^-(20+i) absolute cannot round alone (ties included)
  j["table"] = tot.table;
  j["exact_checks"] = tot.checks;
  json per = json::array();
  for (const HardestN& h : per_n) {
    json hc = json::array();
    for (const HardCase& c : h.hardest) {
      hc.push_back({{"cos_code", c.cos_code}, {"lsb", c.lsb}, {"bits_to_round", c.bits_to_round}});
    }
    per.push_back({{"n", h.n},
                   {"ties", h.ties},
                   {"bits_to_round", h.bits_to_round},
                   {"hardest", hc},
                   {"table", h.table},
                   {"exact_checks", h.exact_checks}});
  }
  j["per_n"] = per;
  return j;
}

void print_table(const std::vector<HardestN>& per_n) {
  // The 20 hardest n by their closest non-tie, then the table sizes over all n.
  std::vector<const HardestN*> order;
  for (const HardestN& h : per_n) {
    if (!h.hardest.empty()) order.push_back(&h);
  }
  std::sort(order.begin(), order.end(), [](const HardestN* a, const HardestN* b) {
    return a->hardest[0].lsb < b->hardest[0].lsb;
  });
  if (order.size() > 20) order.resize(20);
  std::printf("%6s %9s %13s %6s %6s\n", "n", "cos code", "distance LSB", "bits", "ties");
  for (const HardestN* h : order) {
    std::printf("%6d %9lld %13.4e %6d %6llu\n", h->n,
                static_cast<long long>(h->hardest[0].cos_code), h->hardest[0].lsb, h->bits_to_round,
                static_cast<unsigned long long>(h->ties));
  }
  const Totals tot(per_n);
  std::printf(
      "\nover %zu n: %llu exact ties; an approximation within 2^-%d absolute rounds every "
      "other input correctly\n\n%-22s %14s\n",
      per_n.size(), static_cast<unsigned long long>(tot.ties), tot.bits, "accuracy (absolute)",
      "table entries");
  for (int a = kTableAccLo; a <= kTableAccHi; ++a) {
    std::printf("2^-%-19d %14llu\n", a,
                static_cast<unsigned long long>(tot.table[a - kTableAccLo]));
  }
}

void plot_hardest(const std::vector<HardestN>& per_n, const std::string& png) {
  report::Series s{"closest non-tie to a midpoint", {}, {}, report::Style::kPoints, "#d62728"};
  for (const HardestN& h : per_n) {
    if (h.hardest.empty()) continue;
    s.x.push_back(h.n), s.y.push_back(h.hardest[0].lsb);
  }
  report::Plot p;
  p.title = "Hardest input to round per n (exact t^n against the Q1.15 midpoints)";
  p.xlabel = "specular exponent n";
  p.ylabel = "distance to the midpoint (output LSB)";
  p.logx = true;
  p.logy = true;
  p.key = "bottom right";
  p.series = {s};
  render_png(p, png);
}

}  // namespace

Runner add_hardest(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "hardest",
      "The inputs hardest to round correctly: per n, the cos codes whose exact t^n lies closest "
      "to a midpoint of the Q1.15 output (distance in LSB), the exact ties, the accuracy that "
      "rounds every other input without a table, and the table sizes at 2^-20..2^-40 absolute. "
      "Writes OUT/hardest.json and OUT/hardest_vs_n.png");
  struct Opts {
    std::string n = "legal", out = "hardest-out";
    int cos_width = kCos.width, keep = 3;
    unsigned threads = 0;
    bool no_plots = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--n", o->n, "n values: 'legal' (1..1000) or a list like 1,8,30-34")
      ->capture_default_str();
  sub->add_option("--out", o->out, "Directory for hardest.json and the plot")
      ->capture_default_str();
  sub->add_option("--cos-width", o->cos_width, "Input width in bits (Q1.width-2)")
      ->check(CLI::Range(8, 20))
      ->capture_default_str();
  sub->add_option("--keep", o->keep, "Hardest inputs listed per n")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256));
  sub->add_flag("--no-plots", o->no_plots, "Do not draw the PNG");
  return [o] {
    std::vector<int> ns;
    for (std::uint32_t n : parse_n_codes(o->n)) {
      if (n < static_cast<std::uint32_t>(kNMin) || n > static_cast<std::uint32_t>(kNMax)) {
        throw InputError("--n " + o->n + ": n " + std::to_string(n) +
                         " is not a legal exponent (1..1000)");
      }
      ns.push_back(static_cast<int>(n));
    }
    const std::string json_path = o->out + "/hardest.json";
    util::ensure_dir(o->out);
    util::check_writable(json_path);
    const int frac = o->cos_width - 2;
    std::vector<HardestN> per_n(ns.size());
    std::mutex mu;
    std::size_t done = 0;
    const util::Stopwatch sw;
    util::parallel_for(ns.size(), o->threads, [&](std::size_t i) {
      per_n[i] = hardest_for_n(ns[i], frac, o->keep);
      const std::lock_guard<std::mutex> lock(mu);
      if (++done % 50 == 0 || done == ns.size()) {
        std::fprintf(stderr, "hardest: %zu/%zu n, %.1f s\n", done, ns.size(), sw.seconds());
      }
    });
    json j = hardest_json(per_n, frac);
    j["wall_s"] = sw.seconds();
    util::write_file_atomic(json_path, j.dump(1) + "\n");
    if (!o->no_plots) plot_hardest(per_n, o->out + "/hardest_vs_n.png");
    print_table(per_n);
    std::cout << "\nreport: " << json_path
              << (o->no_plots ? "" : ", " + o->out + "/hardest_vs_n.png") << "\n";
    return 0;
  };
}

}  // namespace brdf::cli
