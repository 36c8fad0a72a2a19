// brdfsim tradeoff: the alternative-architecture command; the flow it drives (sweeps,
// Yosys, nextpnr, plots) is in sim/flow/.
#include <iostream>

#include "model/arch.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/knob_report.hpp"
#include "sim/flow/tradeoff.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/cli/command.hpp"
#include "sim/gates/energy.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_tradeoff(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "tradeoff",
      "Every architecture swept exhaustively against its golden model and cos^n, with its cost "
      "(latency, multipliers, tables, Yosys cells; iCE40 logic cells, DSPs and Fmax per device "
      "from "
      "synth_ice40 + nextpnr-ice40 on a generated harness with one flop stage on every port; "
      "latency "
      "in ns and throughput from the primary device's Fmax): OUT/tradeoff.json, tradeoff.md, "
      "pareto_latency.png (ns, or cycles without place and route), pareto_latency_cycles.png, "
      "pareto_area.png, and for the knobs knobs.png and input_width.png (error against the "
      "continuous input per width, exp2log2 and faithful). The recommended row is the cheapest "
      "that "
      "meets max abs <= 1/1024 with <= 3 multipliers at 1 result per clock; the recommended "
      "faithful "
      "row the cheapest with max abs < 2^-15, <= 4 multipliers and <= 64 kbit of tables. A design "
      "that does not fit a device gets a note, not a failure. Tool runs go on in parallel (--jobs) "
      "and with "
      "the sweeps; tool results and sweeps are kept in a cache shared by every --out (--cache), so "
      "a second "
      "run costs only reading it. Exits 1 on any mismatch.");
  auto o = std::make_shared<sim::tradeoff::Options>();
  auto archs = std::make_shared<std::string>();
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  o->cache_dir = util::cache_root();
  sub->add_option("--cache", o->cache_dir,
                  "Cache of tool runs and sweeps, shared by every --out: keyed by the RTL text, "
                  "the Yosys and "
                  "nextpnr versions and the scripts (sweeps: by this executable's bytes); default "
                  "$XDG_CACHE_HOME/brdfsim, or the build tree's cache/ without XDG_CACHE_HOME")
      ->capture_default_str();
  add_arch_option(sub, *archs,
                  "Comma-separated configurations (default: every one of the manifest)");
  sub->add_flag("--quick", o->quick,
                "A slice of 11 n codes instead of all 1024; implies --skip-pnr");
  sub->add_flag("--skip-synth", o->skip_synth, "No Yosys at all (implies --skip-pnr)");
  sub->add_flag("--skip-pnr", o->skip_pnr, "No synth_ice40 / nextpnr-ice40");
  auto devices = std::make_shared<std::string>("hx8k,up5k");
  sub->add_option(
         "--devices", *devices,
         "Comma-separated iCE40 devices to place on (" + sim::pnr::device_names() +
             "); the first is the primary one, whose Fmax gives latency ns and throughput. "
             "hx8k: ct256, registered ports; up5k: sg48, 8 DSPs (synth_ice40 -dsp), a "
             "shift-register harness (50 ports do not fit its 39 IOs)")
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "Sweep threads (0: all cores)")->capture_default_str();
  sub->add_option("--jobs", o->jobs, "Yosys / nextpnr processes at once (0: one per core)")
      ->capture_default_str();
  sub->add_flag(
      "--quiet", [o](std::int64_t) { o->progress = false; }, "No progress on stderr");
  auto energy = std::make_shared<bool>(false);
  sub->add_flag(
      "--energy", *energy,
      "Also pJ per fragment of each OSU 0.18 um netlist over 1 M uniform random fragments (brdfsim "
      "energy; a counting plug-in compiled at -O0 per configuration the first time)");
  auto no_plots = std::make_shared<bool>(false);
  sub->add_flag("--no-plots", *no_plots, "Do not draw the PNG plots");
  return [o, archs, devices, no_plots, energy] {
    if (*energy) {
      // The ASIC step's OSU netlist, in this run's --cache.
      o->energy = [dir = o->cache_dir](const arch::Config& a) {
        const auto e =
            sim::gates::gate_engine(a, sim::gates::NetlistKind::kOsu018, true, dir, nullptr);
        return sim::gates::estimate_energy(
                   *e, a, "random", sim::gates::random_fragments(a.cos_width, 1000000, 1), {})
            .total_pj();
      };
    }
    o->devices.clear();
    for (const std::string& dev : comma_list(*devices)) {
      if (sim::pnr::find_device(dev) == nullptr) {
        throw InputError("--devices: unknown iCE40 device '" + dev +
                         "' (known: " + sim::pnr::device_names() + ")");
      }
      o->devices.push_back(dev);
    }
    if (o->devices.empty()) throw InputError("--devices '" + *devices + "' names no device");
    o->archs.clear();
    for (const std::string& name : arch_list(*archs)) {
      o->archs.push_back(arch_option(name).name);  // refuses an unknown name before any sweep
    }
    if (o->quick || o->skip_synth) o->skip_pnr = true;
    if (o->cache_dir.empty()) throw InputError("--cache: empty folder name");
    util::ensure_dir(o->cache_dir);  // an unusable --cache fails here (exit 2), before any sweep
    o->plots = !*no_plots;
    const auto rows = sim::tradeoff::run(*o);
    util::write_file_atomic(o->out + "/tradeoff.json",
                            sim::tradeoff::to_json(rows, *o).dump(1) + "\n");
    const std::string knob_md = sim::tradeoff::knob_markdown(rows);
    const std::string md = sim::tradeoff::to_markdown(rows, *o) +
                           (knob_md.empty() ? "" : "\n## exp2log2 knobs\n" + knob_md);
    util::write_file_atomic(o->out + "/tradeoff.md", md);
    if (o->plots) {
      sim::tradeoff::write_plots(rows, o->out);
      sim::tradeoff::write_knob_plots(rows, o->out);
    }
    std::cout << md << "\nreport: " << o->out << "/tradeoff.json, tradeoff.md"
              << (o->plots ? ", pareto_*.png, knobs.png, input_width.png" : "") << "\n";
    for (const auto& r : rows) {
      if (r.mismatches != 0) return 1;
    }
    return 0;
  };
}

}  // namespace brdf::cli
