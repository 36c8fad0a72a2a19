// The emitted IP's texts: the header of ports, formats, latency and II (from Config and
// model/formats.hpp), and the self-checking test bench.
#include <regex>
#include <stdexcept>

#include "sim/flow/emit.hpp"
#include "sim/flow/template.hpp"

namespace brdf::sim::emit {
namespace {

struct Port {
  std::string name, dir;
  int width;
  std::string what;
};

std::string q(int int_bits, int frac) {
  return "Q" + std::to_string(int_bits) + "." + std::to_string(frac);
}

std::vector<Port> ports(const arch::Config& a) {
  const int cos_frac = a.cos_width - 2;
  const std::string one = std::to_string(1L << cos_frac);
  return {
      {"clk_i", "in", 1, "clock, rising edge"},
      {"rst_ni", "in", 1, "asynchronous reset, active low: clears the pipe"},
      {"in_valid_i", "in", 1, "input offered"},
      {"in_ready_o", "out", 1, "input taken (= !out_valid_o || out_ready_i, combinational)"},
      {"in_cos_i", "in", a.cos_width,
       "cos psi, " + q(1, cos_frac) + " two's complement, 1.0 = " + one +
           "; above 1.0 saturates (flag 1)"},
      {"in_n_i", "in", kNWidth,
       "exponent n, unsigned, legal " + std::to_string(kNMin) + ".." + std::to_string(kNMax) +
           "; others are clamped (flag 0)"},
      {"out_valid_o", "out", 1, "result offered (a register)"},
      {"out_ready_i", "in", 1, "result taken; low stalls the whole pipe"},
      {"out_spec_o", "out", kOut.width,
       "cos^n, " + q(kOut.width - kOut.frac, kOut.frac) + " unsigned, 0.." +
           std::to_string(kOutOne) + " (= 1.0); 0 if cos <= 0"},
      {"out_flags_o", "out", kFlagWidth, "bit 0: n was out of range, bit 1: cos was above 1.0"},
  };
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.resize(w, ' ');
  return s;
}

}  // namespace

std::vector<std::string> header_lines(const arch::Config& a, const std::string& top_text) {
  std::vector<std::string> s = {
      "brdf_unit, configuration " + a.name + " (family " + a.family + "):",
      a.summary + ".",
      "Emitted by `brdfsim emit --arch " + a.name +
          "`: its parameter defaults are this configuration,",
      "so an instance without parameters is it. Tables: " + std::to_string(a.table_bits) +
          " ROM bits.",
      "",
      "Ports (a valid/ready stream; a transfer is valid && ready at a rising edge):"};
  for (const Port& p : ports(a)) {
    if (!std::regex_search(top_text, std::regex("\\b" + p.name + "\\b"))) {
      throw std::logic_error("brdf_unit.sv has no port " + p.name +
                             ": the emitted header is out of date");
    }
    s.push_back("  " + pad(p.name, 12) + pad(p.dir, 4) + pad(std::to_string(p.width), 3) + p.what);
  }
  const std::string lat = std::to_string(a.latency_cycles);
  s.insert(s.end(),
           {"",
            "Latency: " + lat + " cycles: a transfer accepted at edge c leaves at edge c + " + lat +
                " while out_ready_i is high.",
            "Throughput: initiation interval " + std::to_string(a.initiation_interval) +
                " (one result per clock); out_ready_i low holds the whole pipe.",
            "No input reaches an output in the same cycle except out_ready_i -> in_ready_o."});
  return s;
}

std::string bench_text(const arch::Config& a, std::size_t count, const std::string& vector_file) {
  return fill_template("tb_brdf_unit.sv", {{"ARCH", a.name},
                                           {"FILE", vector_file},
                                           {"COSW", std::to_string(a.cos_width)},
                                           {"NW", std::to_string(kNWidth)},
                                           {"SPECW", std::to_string(kOut.width)},
                                           {"FLAGW", std::to_string(kFlagWidth)},
                                           {"LAT", std::to_string(a.latency_cycles)},
                                           {"II", std::to_string(a.initiation_interval)},
                                           {"COUNT", std::to_string(count)},
                                           {"STRESS", std::to_string(count - count / 4)}});
}

std::string readme_text(const arch::Config& a, const std::string& top_text,
                        const std::vector<std::string>& rtl, std::size_t vectors) {
  std::string s = "# brdf_unit: " + a.name + "\n\n```\n";
  for (const std::string& l : header_lines(a, top_text)) s += l + "\n";
  s += "```\n\n## Files\n\n"
       "- `brdf.f`: the RTL in compile order (packages first), paths relative to this folder:\n";
  for (const std::string& f : rtl) s += "  `" + f + "`\n";
  s += "- `waivers.vlt`: the Verilator lint waivers (read first by `verilator --lint-only -Wall`)\n"
       "- `tb_brdf_unit.sv`: the self-checking test bench; `brdf_unit_vectors.hex`: its " +
       std::to_string(vectors) +
       " vectors, one `cos n spec flags` line (hex) each, the outputs from the bit-exact golden "
       "model\n\n"
       "Vectors: " +
       vector_rule() +
       ". The first three quarters stream at full rate (the bench checks the "
       "latency and the interval), the last quarter with random input gaps and output stalls.\n\n"
       "## Commands (run in this folder; each prints PASS or FAIL, FAIL exits non-zero)\n\n```sh\n"
       "iverilog -g2012 -o tb.vvp -c brdf.f tb_brdf_unit.sv && vvp -n tb.vvp\n"
       "verilator --binary --timing --timescale 1ns/1ps -f brdf.f tb_brdf_unit.sv --top-module "
       "tb_brdf_unit -Mdir obj && obj/Vtb_brdf_unit\n"
       "verilator --lint-only -Wall waivers.vlt -f brdf.f --top-module brdf_unit\n"
       "yosys -p \"read_verilog -sv $(tr '\\n' ' ' < brdf.f); synth -top brdf_unit; check -assert; "
       "stat\"\n```\n";
  return s;
}

}  // namespace brdf::sim::emit
