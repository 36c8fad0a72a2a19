// brdfsim wave: the waveform of a sweep slice, with a GTKWave save file next to it.
#include <cstdio>
#include <iostream>
#include <memory>

#include "model/arch.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/io.hpp"
#include "sim/cli/ranges.hpp"
#include "sim/wave.hpp"

namespace brdf::cli {
namespace {

constexpr std::uint64_t kMaxVectors = 1u << 20;

std::string stem(const std::string& path) {
  const auto dot = path.rfind('.');
  const auto slash = path.rfind('/');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path
                                                                                 : path.substr(0, dot);
}

// Runs a shell command and returns its standard output.
std::string capture(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  std::string out;
  char buf[4096];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, p.get())) > 0;) out.append(buf, k);
  return out;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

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
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--n", o->n, "n codes: a list like 1,8,30-34, 'legal' or 'all'")->required();
  sub->add_option("--cos", o->cos, "cos codes: lo:hi (signed, inclusive) or 'all'")->capture_default_str();
  sub->add_option("--out", o->out, "Output file (.fst, or .vcd with --vcd)")->capture_default_str();
  sub->add_flag("--vcd", o->vcd, "Write VCD instead of FST (converted with fst2vcd)");
  sub->add_option("--arch", o->arch, "Architecture (16-bit cos input): " + arch::names())->capture_default_str();
  return [o] {
    const arch::ArchInfo* a = arch::find(o->arch);
    if (a == nullptr) {
      throw InputError("--arch: unknown architecture '" + o->arch + "' (known: " + arch::names() + ")");
    }
    if (a->cos_width != kCos.width) {
      throw InputError("--arch " + o->arch + " takes " + std::to_string(a->cos_width) +
                       "-bit cos codes; wave reads 16-bit Q1.14 codes");
    }
    const auto ns = parse_n_codes(o->n);
    const auto [lo, hi] = parse_cos_range(o->cos);
    const std::uint64_t count = ns.size() * static_cast<std::uint64_t>(hi - lo + 1);
    if (count > kMaxVectors) {
      throw InputError("--n " + o->n + " --cos " + o->cos + " is too many vectors for a waveform (" +
                       std::to_string(count) + " > " + std::to_string(kMaxVectors) + "): narrow the slice");
    }
    std::vector<sim::Vector> v;
    v.reserve(count);
    for (std::uint32_t n : ns)
      for (std::int32_t c = lo; c <= hi; ++c) v.push_back({c, n});
    check_writable(o->out);
    const std::string base = stem(o->out);
    const std::string fst = o->vcd ? base + ".fst.tmp" : o->out + ".tmp";
    sim::write_wave(v, fst, o->arch);
    const std::string header = capture("fst2vcd " + quoted(fst) + " 2>/dev/null | sed '/enddefinitions/q'");
    const auto signals = sim::vcd_signals(header);
    if (signals.empty()) {
      std::remove(fst.c_str());
      throw std::runtime_error("fst2vcd could not read back " + fst + " (is gtkwave installed?)");
    }
    if (o->vcd) {
      const int rc = std::system(("fst2vcd " + quoted(fst) + " > " + quoted(o->out + ".tmp")).c_str());
      std::remove(fst.c_str());
      if (rc != 0 || std::rename((o->out + ".tmp").c_str(), o->out.c_str()) != 0) {
        std::remove((o->out + ".tmp").c_str());
        throw std::runtime_error("fst2vcd failed writing " + o->out);
      }
    } else if (std::rename(fst.c_str(), o->out.c_str()) != 0) {
      throw InputError("cannot write '" + o->out + "'");
    }
    const std::string dumpname = o->out.substr(o->out.rfind('/') + 1);
    write_file_atomic(base + ".gtkw", sim::gtkw_save_file(dumpname, signals));
    std::cout << "wave: " << count << " vectors, " << signals.size() << " signals -> " << o->out
              << " and " << base << ".gtkw\n  view: gtkwave " << o->out << " " << base << ".gtkw\n";
    return 0;
  };
}

}  // namespace brdf::cli
