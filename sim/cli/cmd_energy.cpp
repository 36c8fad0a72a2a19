// brdfsim energy: pJ per fragment of a configuration's OSU 0.18 um netlist over a fragment
// stream, from toggles the gate engine counts (sim/gates/energy.hpp); optionally beside
// OpenSTA's report_power at the same average activity.
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/cli/eval_parse.hpp"
#include "sim/flow/asic.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/gates/energy.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {
namespace {

// The stream a --fragments value names: every code in the sweep's order, uniform random codes,
// or a file of "cos_code n_code" lines (`brdfsim scene --dump-fragments`).
std::vector<sim::Vector> fragments(const std::string& f, const arch::Config& a, std::uint64_t count,
                                   std::uint64_t seed) {
  std::vector<sim::Vector> v;
  const std::int32_t lo = -static_cast<std::int32_t>(1u << (a.cos_width - 1)), hi = -lo - 1;
  if (f == "exhaustive") {
    for (std::uint32_t n = 0; n < kNCodes; ++n) {
      for (std::int32_t c = lo; c <= hi; ++c) v.push_back({c, n});
    }
  } else if (f == "random") {
    v = sim::gates::random_fragments(a.cos_width, count, seed);
  } else {
    if (a.cos_width != kCos.width) {
      throw InputError("--fragments " + f + ": a fragment file holds 16-bit cos codes; " + a.name +
                       " takes " + std::to_string(a.cos_width));
    }
    try {
      v = parse_eval_input(util::read_file(f));
    } catch (const std::invalid_argument& e) {
      throw InputError(f + ": " + e.what());
    }
    if (v.empty()) throw InputError("--fragments " + f + ": no fragment in the file");
  }
  return v;
}

}  // namespace

Runner add_energy(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "energy",
      "Energy per fragment (pJ) of a configuration's OSU 0.18 um netlist over a fragment stream: "
      "toggles per "
      "cell output counted by the gate engine, weighed by the Liberty internal energy and 1/2 C "
      "V^2 of each "
      "cell's load, plus clock pins and leakage. Zero-delay toggles miss glitches: a lower bound.");
  struct Opts {
    std::string arch = "paper", fragments = "random", json;
    std::uint64_t count = 1000000, seed = 1;
    double clock_mhz = 100;
    bool sta = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--arch", o->arch, "Architecture: " + arch::names())->capture_default_str();
  sub->add_option("--fragments", o->fragments,
                  "exhaustive (every code, the sweep's order), random (uniform codes) or a file of "
                  "'cos_code "
                  "n_code' lines (brdfsim scene --dump-fragments)")
      ->capture_default_str();
  sub->add_option("--count", o->count, "Fragments of the random stream")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the random stream")->capture_default_str();
  sub->add_option("--clock-mhz", o->clock_mhz, "Clock for the leakage share and the power figure")
      ->check(CLI::Range(1.0, 2000.0))
      ->capture_default_str();
  sub->add_option("--json", o->json, "Also write the figures here as JSON");
  sub->add_flag("--sta-check", o->sta,
                "Also OpenSTA's report_power at the measured average activity");
  return [o] {
    const arch::Config& a = arch_option(o->arch);
    if (!o->json.empty()) util::check_writable(o->json);
    const std::vector<sim::Vector> in = fragments(o->fragments, a, o->count, o->seed);
    auto say = [](const std::string& m) { std::cerr << "energy: " << m << "\n"; };
    const auto e =
        sim::gates::gate_engine(a, sim::gates::NetlistKind::kOsu018, true, util::cache_root(), say);
    std::cerr << "energy: " << in.size() << " fragments, " << e->isa.name << " (" << e->isa.lanes
              << " lanes)\n";
    sim::gates::EnergyOptions eo;
    eo.clock_mhz = o->clock_mhz;
    const sim::gates::EnergyResult r = sim::gates::estimate_energy(*e, a, o->fragments, in, eo);
    nlohmann::ordered_json j = sim::gates::energy_json(r, eo);
    std::cout << sim::gates::energy_table({r}, eo);
    if (o->sta) {
      const auto s =
          sim::gates::synthesise(a, sim::gates::NetlistKind::kOsu018, util::cache_root());
      const double mw = sim::tradeoff::sta_power_mw(s.verilog_path, r.activity, o->clock_mhz);
      j["sta_power_mw"] = mw;
      j["sta_pj_per_fragment"] = mw / o->clock_mhz * 1e3;
      std::printf(
          "OpenSTA report_power, every net at activity %.4f: %.3f mW = %.2f pJ a fragment (toggle "
          "count: %.3f mW)\n",
          r.activity, mw, mw / o->clock_mhz * 1e3, r.power_mw(o->clock_mhz));
    }
    if (!o->json.empty()) util::write_file_atomic(o->json, j.dump(1) + "\n");
    return 0;
  };
}

}  // namespace brdf::cli
