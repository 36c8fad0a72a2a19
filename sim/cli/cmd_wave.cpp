// brdfsim wave: the waveform of a sweep slice, with a GTKWave save file next to it.
#include <iostream>
#include <memory>
#include <vector>

#include "model/arch.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/clock.hpp"
#include "sim/util/fs.hpp"
#include "sim/cli/ranges.hpp"
#include "sim/wave.hpp"

namespace brdf::cli {
namespace {

constexpr std::uint64_t kMaxVectors = 1u << 20;

}  // namespace

Runner add_wave(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "wave",
      "Waveform of a slice of the sweep: FST (default) or VCD of the unit over the chosen n and "
      "cos codes, plus a .gtkw save file grouping signals by pipeline stage "
      "(open with: gtkwave FILE.fst FILE.gtkw)");
  struct Opts {
    std::string n, cos = "16368:16384", out = "wave.fst", arch = "paper";
    bool vcd = false;
    double clock_mhz = util::kDefaultClockMhz;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--n", o->n, "n codes: a list like 1,8,30-34, 'legal' or 'all'")->required();
  sub->add_option("--cos", o->cos, "cos codes: lo:hi (signed, inclusive) or 'all'")
      ->capture_default_str();
  sub->add_option("--out", o->out, "Output file (.fst, or .vcd with --vcd)")->capture_default_str();
  sub->add_flag("--vcd", o->vcd, "Write VCD instead of FST (converted with fst2vcd)");
  add_arch_option(sub, o->arch, "Architecture (16-bit cos input)")->capture_default_str();
  sub->add_option("--clock-mhz", o->clock_mhz,
                  "The unit's clock: the trace's time base (10 ns a clock at 100 MHz; the period "
                  "is rounded to even ps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return [o] {
    const arch::Config* a = &arch_option(o->arch);
    if (a->cos_width != kCos.width) {
      throw InputError("--arch " + o->arch + " takes " + std::to_string(a->cos_width) +
                       "-bit cos codes; wave reads 16-bit Q1.14 codes");
    }
    const std::uint64_t period_ps = util::period_ps(o->clock_mhz);
    const auto ns = parse_n_codes(o->n);
    const auto [lo, hi] = parse_cos_range(o->cos);
    const std::uint64_t count = ns.size() * static_cast<std::uint64_t>(hi - lo + 1);
    if (count > kMaxVectors) {
      throw InputError("--n " + o->n + " --cos " + o->cos +
                       " is too many vectors for a waveform (" + std::to_string(count) + " > " +
                       std::to_string(kMaxVectors) + "): narrow the slice");
    }
    std::vector<sim::Vector> v;
    v.reserve(count);
    for (std::uint32_t n : ns)
      for (std::int32_t c = lo; c <= hi; ++c) v.push_back({c, n});
    util::check_writable(o->out);
    const auto signals = sim::write_wave_files(v, o->out, o->vcd, *a, period_ps);
    const std::string base = sim::path_stem(o->out);
    std::cout << "wave: " << count << " vectors, " << signals.size() << " signals -> " << o->out
              << " and " << base << ".gtkw (" << period_ps / 1000.0
              << " ns a clock)\n  view: gtkwave " << o->out << " " << base << ".gtkw\n";
    return 0;
  };
}

}  // namespace brdf::cli
