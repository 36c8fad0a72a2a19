// brdfsim tradeoff and gen-arch-rtl: the alternative-architecture commands (issue 5).
#include <iostream>

#include "model/arch.hpp"
#include "sim/arch/tradeoff.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/io.hpp"

namespace brdf::cli {

Runner add_tradeoff(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "tradeoff",
      "Every architecture swept exhaustively against its golden model and cos^n, with its cost "
      "(latency, multipliers, tables, Yosys cells, iCE40 LUTs/Fmax): OUT/tradeoff.json, "
      "tradeoff.md, pareto_latency.png, pareto_area.png. Exits 1 on any mismatch.");
  auto o = std::make_shared<sim::tradeoff::Options>();
  auto archs = std::make_shared<std::string>();
  sub->add_option("--out", o->out, "Output directory (synthesis cache in OUT/cache)")->capture_default_str();
  sub->add_option("--arch", *archs, "Comma-separated architectures (default all: " + arch::names() + ")");
  sub->add_flag("--quick", o->quick, "A slice of 11 n codes instead of all 1024; implies --skip-pnr");
  sub->add_flag("--skip-synth", o->skip_synth, "No Yosys at all (implies --skip-pnr)");
  sub->add_flag("--skip-pnr", o->skip_pnr, "No synth_ice40 / nextpnr-ice40");
  sub->add_option("--threads", o->threads, "Sweep threads (0: all cores)")->capture_default_str();
  sub->add_flag("--quiet", [o](std::int64_t) { o->progress = false; }, "No progress on stderr");
  auto no_plots = std::make_shared<bool>(false);
  sub->add_flag("--no-plots", *no_plots, "Do not draw the PNG plots");
  return [o, archs, no_plots] {
    o->archs.clear();
    std::string cur;
    for (char c : *archs + ",") {
      if (c != ',') {
        cur += c;
        continue;
      }
      if (cur.empty()) continue;
      if (arch::find(cur) == nullptr) {
        throw InputError("--arch: unknown architecture '" + cur + "' (known: " + arch::names() + ")");
      }
      o->archs.push_back(cur);
      cur.clear();
    }
    if (o->quick || o->skip_synth) o->skip_pnr = true;
    o->plots = !*no_plots;
    const auto rows = sim::tradeoff::run(*o);
    write_file_atomic(o->out + "/tradeoff.json", sim::tradeoff::to_json(rows, *o).dump(1) + "\n");
    const std::string md = sim::tradeoff::to_markdown(rows, *o);
    write_file_atomic(o->out + "/tradeoff.md", md);
    if (o->plots) sim::tradeoff::write_plots(rows, o->out);
    std::cout << md << "\nreport: " << o->out << "/tradeoff.json, tradeoff.md"
              << (o->plots ? ", pareto_*.png" : "") << "\n";
    for (const auto& r : rows) {
      if (r.mismatches != 0) return 1;
    }
    return 0;
  };
}

Runner add_gen_arch_rtl(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-arch-rtl", "Write the generated RTL tables of the alternative architectures into DIR "
                      "(rtl/arch); tests/arch checks the checked-in files against the model.");
  auto dir = std::make_shared<std::string>("rtl/arch");
  sub->add_option("--dir", *dir, "Output directory")->capture_default_str();
  return [dir] {
    ensure_dir(*dir);
    for (const auto& [name, text] : arch::generated_rtl()) {
      write_file_atomic(*dir + "/" + name, text);
      std::cout << "wrote " << *dir << "/" << name << "\n";
    }
    return 0;
  };
}

}  // namespace brdf::cli
