#include "sim/gates/codegen.hpp"

#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "model/formats.hpp"

namespace brdf::sim::gates {
namespace {

// A resolved node: a constant or the name of a Word expression already written.
struct Val {
  int k = -1;        ///< 0 or 1: constant; -1: `name`
  std::string name;  ///< a local (t123), q[i] or in[i]
  bool operator==(const Val& o) const { return k == o.k && name == o.name; }
};

// Resolves nodes with the inputs' constants folded in, writing one `const W tN = ...;` line per
// gate that survives, each at most once, after its operands (so the source is in order).
class Folder {
 public:
  Folder(const Netlist& n, std::unordered_map<int, int> input_const,
         std::unordered_map<int, int> input_slot, std::ostream& out)
      : n_(n), konst_(std::move(input_const)), slot_(std::move(input_slot)), out_(out) {}

  Val at(int id) {
    const auto it = memo_.find(id);
    if (it != memo_.end()) return it->second;
    if (on_path_.count(id))
      throw std::runtime_error("combinational loop through node " + std::to_string(id));
    on_path_.insert({id, 1});
    const Val v = compute(n_.nodes[static_cast<std::size_t>(id)]);
    on_path_.erase(id);
    return memo_[id] = v;
  }

 private:
  Val emit(const std::string& expr) {
    const std::string name = "t" + std::to_string(next_++);
    out_ << "  const W " << name << " = " << expr << ";\n";
    return {-1, name};
  }
  Val inv(const Val& a) { return a.k >= 0 ? Val{1 - a.k, ""} : emit("~" + a.name); }
  Val compute(const Node& x) {
    switch (x.op) {
      case Op::kZero:
        return {0, ""};
      case Op::kOne:
        return {1, ""};
      case Op::kInput: {
        if (konst_.count(x.a)) return {konst_.at(x.a), ""};
        if (slot_.count(x.a)) return {-1, "in[" + std::to_string(slot_.at(x.a)) + "]"};
        return {0, ""};  // an input the full-rate run does not drive (clk_i): low
      }
      case Op::kQ:
        return {-1, "q[" + std::to_string(x.a) + "]"};
      case Op::kBuf:
        return at(x.a);
      case Op::kNot:
        return inv(at(x.a));
      case Op::kAnd:
        return and_(at(x.a), at(x.b));
      case Op::kOr:
        return inv(and_(inv(at(x.a)), inv(at(x.b))));
      case Op::kXor: {
        const Val a = at(x.a), b = at(x.b);
        if (a.k >= 0 && b.k >= 0) return {a.k ^ b.k, ""};
        if (a.k >= 0) return a.k ? inv(b) : b;
        if (b.k >= 0) return b.k ? inv(a) : a;
        if (a == b) return {0, ""};
        return emit(a.name + " ^ " + b.name);
      }
      case Op::kMux: {
        const Val s = at(x.a), b = at(x.b), c = at(x.c);
        if (s.k >= 0) return s.k ? c : b;
        if (b == c) return b;
        if (b.k == 0 && c.k == 1) return s;
        if (b.k == 1 && c.k == 0) return inv(s);
        if (b.k == 0) return and_(s, c);
        if (c.k == 0) return and_(inv(s), b);
        if (b.k == 1) return inv(and_(s, inv(c)));       // ~s | c
        if (c.k == 1) return inv(and_(inv(s), inv(b)));  // s | b
        return emit("(" + c.name + " & " + s.name + ") | (" + b.name + " & ~" + s.name + ")");
      }
    }
    throw std::logic_error("bad node");
  }
  Val and_(const Val& a, const Val& b) {
    if (a.k == 0 || b.k == 0) return {0, ""};
    if (a.k == 1) return b;
    if (b.k == 1) return a;
    if (a == b) return a;
    return emit(a.name + " & " + b.name);
  }

  const Netlist& n_;
  std::unordered_map<int, int> konst_, slot_;
  std::ostream& out_;
  std::unordered_map<int, Val> memo_;
  std::unordered_map<int, int> on_path_;
  int next_ = 0;
};

// The input constants of the full-rate run (and of the reset, with rst_ni low) and the slots of
// the data inputs in the runtime's plane array: cos bits, then n bits.
struct Inputs {
  std::unordered_map<int, int> konst, slot;
};

Inputs inputs(const Netlist& n, int cos_width, bool in_reset) {
  Inputs in;
  for (std::size_t i = 0; i < n.inputs.size(); ++i) {
    const PortBit& p = n.inputs[i];
    const int k = static_cast<int>(i);
    if (p.port == "rst_ni")
      in.konst[k] = in_reset ? 0 : 1;
    else if (p.port == "in_valid_i" || p.port == "out_ready_i")
      in.konst[k] = 1;
    else if (p.port == "in_cos_i")
      in.slot[k] = p.bit;
    else if (p.port == "in_n_i")
      in.slot[k] = cos_width + p.bit;
  }
  return in;
}

// The step function: outputs before the clock edge, then every flop's next state.
void step(const Netlist& n, const CodegenOptions& o, bool count, std::ostream& s) {
  const Inputs in = inputs(n, o.cos_width, false);
  s << "void " << (count ? "step_count" : "step")
    << "(W* __restrict q, const W* __restrict in, W* __restrict out"
    << (count ? ", W* __restrict vals" : "") << ") {\n";
  Folder f(n, in.konst, in.slot, s);
  int k = 0;
  auto port = [&](const std::string& name, int width) {
    for (int b = 0; b < width; ++b, ++k) {
      const Val v = f.at(n.port_node(name, b, true));
      s << "  out[" << k << "] = " << (v.k == 0 ? "W{}" : v.k == 1 ? "~W{}" : v.name) << ";\n";
    }
  };
  port("out_spec_o", kOut.width);
  port("out_flags_o", kFlagWidth);
  port("out_valid_o", 1);
  port("in_ready_o", 1);
  std::vector<std::string> next;
  for (const Flop& fl : n.flops) {
    const Val d = f.at(fl.d), q = f.at(fl.q);
    const Val en = fl.en < 0 ? Val{1, ""} : f.at(fl.en);
    const Val clr = fl.clear < 0 ? Val{0, ""} : f.at(fl.clear);
    const Val pre = fl.preset < 0 ? Val{0, ""} : f.at(fl.preset);
    if (clr.k != 0 || pre.k != 0)
      throw std::runtime_error("a flop's clear or preset is active with rst_ni high");
    const Val nx =
        en.k == 1 ? d
        : en.k == 0
            ? q
            : Val{-1, "((" + d.name + " & " + en.name + ") | (" + q.name + " & ~" + en.name + "))"};
    next.push_back(nx.k == 0 ? "W{}" : nx.k == 1 ? "~W{}" : nx.name);
  }
  // Every cell output's value, for the runtime to count toggles against the previous clock's
  // (a plain store each: counting here made the source too big to compile in reasonable time).
  if (count) {
    for (std::size_t c = 0; c < n.cell_outputs.size(); ++c) {
      const Val v = f.at(n.cell_outputs[c].node);
      s << "  vals[" << c << "] = " << (v.k == 0 ? "W{}" : v.k == 1 ? "~W{}" : v.name) << ";\n";
    }
  }
  // Every next state is computed from the old q before any flop changes.
  for (std::size_t i = 0; i < next.size(); ++i)
    s << "  const W n" << i << " = " << next[i] << ";\n";
  for (std::size_t i = 0; i < next.size(); ++i) s << "  q[" << i << "] = n" << i << ";\n";
  s << "}\n\n";
}

// Post-reset state: each flop's clear or preset with rst_ni low (constants by then).
std::string reset_state(const Netlist& n, int cos_width) {
  const Inputs in = inputs(n, cos_width, true);
  std::ostringstream sink;
  Folder f(n, in.konst, {}, sink);  // data inputs read as 0: a reset must not depend on them
  std::string bits;
  for (const Flop& fl : n.flops) {
    const Val clr = fl.clear < 0 ? Val{0, ""} : f.at(fl.clear);
    const Val pre = fl.preset < 0 ? Val{0, ""} : f.at(fl.preset);
    if (clr.k < 0 || pre.k < 0)
      throw std::runtime_error("a flop's reset depends on more than rst_ni");
    bits += clr.k == 1 ? '0' : pre.k == 1 ? '1' : '0';  // no reset: starts at 0
  }
  return bits;
}

}  // namespace

std::string generate_cpp(const Netlist& n, const CodegenOptions& o) {
  std::ostringstream s;
  s << "// Generated by brdfsim's gate engine (sim/gates/codegen.cpp): " << n.nodes.size()
    << " nodes, " << n.flops.size() << " flops.\n#include \"sim/gates/gate_runtime.hpp\"\n\n"
    << "namespace {\nusing brdf::sim::gates::W;\n\n";
  // One copy of the netlist: with toggle counting the runtime steps through step_count alone.
  step(n, o, o.count_toggles, s);
  s << "}  // namespace\n\n"
    << "extern \"C\" __attribute__((visibility(\"default\"))) brdf::sim::gates::GateUnit* "
       "brdf_make_gate_unit() {\n"
    << "  brdf::sim::gates::Design d;\n"
    << "  d.cos_width = " << o.cos_width << ";\n"
    << "  d.reset_state = \"" << reset_state(n, o.cos_width) << "\";\n"
    << "  d.step = " << (o.count_toggles ? "nullptr" : "step") << ";\n"
    << "  d.step_count = " << (o.count_toggles ? "step_count" : "nullptr") << ";\n"
    << "  d.counted = " << (o.count_toggles ? n.cell_outputs.size() : 0) << ";\n"
    << "  return new brdf::sim::gates::GateUnitImpl(d);\n}\n";
  return s.str();
}

}  // namespace brdf::sim::gates
