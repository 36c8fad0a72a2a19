// brdfsim eval: "cos_code n_code" lines in, "cos_code n_code spec_code flags" lines out, through
// the RTL or the golden model; for scripts and for test benches written elsewhere.
#include <iostream>
#include <sstream>

#include "model/arch.hpp"
#include "model/golden.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/eval_parse.hpp"
#include "sim/cli/gate_option.hpp"
#include "sim/util/fs.hpp"
#include "sim/harness.hpp"

namespace brdf::cli {

Runner add_eval(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "eval",
      "Evaluate vectors: lines 'cos_code n_code' (decimal, cos signed -32768..32767, n 0..1023; "
      "'#' starts a comment) from --input or stdin; writes 'cos_code n_code spec_code flags'. "
      "All input is checked before anything is written.");
  struct Opts {
    std::string engine = "golden", input, output, arch = "paper", netlist = "generic";
  };
  auto o = std::make_shared<Opts>();
  sub->add_option(
         "--engine", o->engine,
         "rtl (the Verilated unit), gates (the synthesised netlist, bit-sliced; full rate only: "
         "no waveforms, back-pressure or X) or golden (the C++ model)")
      ->check(CLI::IsMember({"rtl", "gates", "golden"}))
      ->capture_default_str();
  sub->add_option("--netlist", o->netlist, "With --engine gates: " + std::string(kNetlistHelp))
      ->check(CLI::IsMember({"generic", "osu018"}))
      ->capture_default_str();
  sub->add_option("--input,-i", o->input, "Input file (default: stdin)");
  sub->add_option("--output,-o", o->output, "Output file (default: stdout)");
  add_arch_option(sub, o->arch, "Architecture")->capture_default_str();
  return [o] {
    const arch::Config* a = &arch_option(o->arch);
    if (a->cos_width != kCos.width) {
      // Eval files carry Q1.14 codes; this configuration's port is another width.
      throw InputError("--arch " + o->arch + " takes " + std::to_string(a->cos_width) +
                       "-bit cos codes; eval reads 16-bit Q1.14 codes (sweep it instead)");
    }
    std::string text;
    if (o->input.empty()) {
      std::ostringstream s;
      s << std::cin.rdbuf();
      text = s.str();
    } else {
      text = util::read_file(o->input);
    }
    if (!o->output.empty()) util::check_writable(o->output);
    std::vector<sim::Vector> in;
    try {
      in = parse_eval_input(text);
    } catch (const std::invalid_argument& e) {
      throw InputError((o->input.empty() ? std::string("stdin") : o->input) + ": " + e.what());
    }
    std::vector<UnitResult> res;
    if (o->engine == "gates") {
      const auto make = gate_factory({"gates", o->netlist}, *a, false);  // holds the plug-in
      const auto unit = make();
      res = sim::run_in_order(*unit, in);
    } else {
      res = sim::evaluate(*a, in, o->engine == "rtl");
    }
    const std::string out = format_results(in, res);
    if (o->output.empty()) {
      std::cout << out;
    } else {
      util::write_file_atomic(o->output, out);
    }
    return 0;
  };
}

}  // namespace brdf::cli
