#include "sim/gates/netlist.hpp"

#include <cctype>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <unordered_map>

namespace brdf::sim::gates {
namespace {

using Json = nlohmann::json;

// Liberty's Boolean expressions: ! and ' (postfix) invert, then ^, then & * or juxtaposition,
// then + and |, left to right; names resolve through `env`.
class Expr {
 public:
  Expr(const std::string& text, std::vector<Node>& nodes,
       const std::function<int(const std::string&)>& env)
      : t_(text), nodes_(nodes), env_(env) {}
  int parse() {
    const int r = any_or();
    if (peek() != '\0') fail("unexpected '" + std::string(1, t_[p_]) + "'");
    return r;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("function \"" + t_ + "\": " + why);
  }
  char peek() {
    while (p_ < t_.size() && t_[p_] == ' ') ++p_;
    return p_ < t_.size() ? t_[p_] : '\0';
  }
  int add(Op op, int a, int b = -1) {
    nodes_.push_back({op, a, b, -1});
    return static_cast<int>(nodes_.size()) - 1;
  }
  int any_or() {
    int l = any_and();
    while (peek() == '+' || peek() == '|') {
      ++p_;
      l = add(Op::kOr, l, any_and());
    }
    return l;
  }
  int any_and() {
    int l = any_xor();
    for (char c = peek(); c == '*' || c == '&' || c == '!' || c == '(' ||
                          std::isalnum(static_cast<unsigned char>(c)) || c == '_';
         c = peek()) {
      if (c == '*' || c == '&') ++p_;
      l = add(Op::kAnd, l, any_xor());
    }
    return l;
  }
  int any_xor() {
    int l = unary();
    while (peek() == '^') {
      ++p_;
      l = add(Op::kXor, l, unary());
    }
    return l;
  }
  int unary() {
    if (peek() == '!') {
      ++p_;
      return add(Op::kNot, unary());
    }
    int v;
    if (peek() == '(') {
      ++p_;
      v = any_or();
      if (peek() != ')') fail("missing ')'");
      ++p_;
    } else {
      const std::size_t b = p_;
      while (p_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[p_])) || t_[p_] == '_'))
        ++p_;
      if (b == p_) fail("expected a name");
      const std::string name = t_.substr(b, p_ - b);
      v = name == "0" ? add(Op::kZero, -1) : name == "1" ? add(Op::kOne, -1) : env_(name);
    }
    while (peek() == '\'') {
      ++p_;
      v = add(Op::kNot, v);
    }
    return v;
  }

  const std::string& t_;
  std::size_t p_ = 0;
  std::vector<Node>& nodes_;
  const std::function<int(const std::string&)>& env_;
};

// Yosys's internal combinational gates as Liberty-style functions of their ports.
const std::map<std::string, std::string>& internal_gates() {
  static const std::map<std::string, std::string> g = {{"$_BUF_", "A"},
                                                       {"$_NOT_", "!A"},
                                                       {"$_AND_", "A&B"},
                                                       {"$_NAND_", "!(A&B)"},
                                                       {"$_OR_", "A|B"},
                                                       {"$_NOR_", "!(A|B)"},
                                                       {"$_XOR_", "A^B"},
                                                       {"$_XNOR_", "!(A^B)"},
                                                       {"$_ANDNOT_", "A&!B"},
                                                       {"$_ORNOT_", "A|!B"},
                                                       {"$_AOI3_", "!((A&B)|C)"},
                                                       {"$_OAI3_", "!((A|B)&C)"},
                                                       {"$_AOI4_", "!((A&B)|(C&D))"},
                                                       {"$_OAI4_", "!((A|B)&(C|D))"}};
  return g;
}

class Builder {
 public:
  Builder(Netlist& n, const Library* lib) : n_(n), lib_(lib) {}

  // The node of one JSON bit: a net id or a constant string.
  int bit(const Json& b) {
    if (b.is_string()) return b.get<std::string>() == "1" ? one() : zero();
    const long id = b.get<long>();
    auto it = net_.find(id);
    if (it != net_.end()) return it->second;
    n_.nodes.push_back({Op::kBuf, -1});  // a placeholder until its driver is read
    return net_[id] = static_cast<int>(n_.nodes.size()) - 1;
  }
  void drive(const Json& b, Op op, int a, int bb = -1, int c = -1) {
    const int k = bit(b);
    if (n_.nodes[k].a != -1 || n_.nodes[k].op != Op::kBuf)
      throw std::runtime_error("a net with two drivers");
    n_.nodes[k] = {op, a, bb, c};
  }
  int add(Op op, int a, int b = -1, int c = -1) {
    n_.nodes.push_back({op, a, b, c});
    return static_cast<int>(n_.nodes.size()) - 1;
  }
  int zero() { return konst(zero_, Op::kZero); }
  int one() { return konst(one_, Op::kOne); }

  void cell(const std::string& name, const Json& c) {
    const std::string type = c.at("type");
    const Json& con = c.at("connections");
    auto pin = [&](const std::string& p) { return bit(con.at(p).at(0)); };
    ++n_.cell_counts[type];
    const auto g = internal_gates().find(type);
    if (g != internal_gates().end()) {
      function(con.at("Y").at(0), g->second, [&](const std::string& p) { return pin(p); });
      record(name, type, "Y", con.at("Y").at(0));
    } else if (type == "$_MUX_" || type == "$_NMUX_") {
      const int m = add(Op::kMux, pin("S"), pin("A"), pin("B"));
      if (type == "$_MUX_")
        drive(con.at("Y").at(0), Op::kBuf, m);
      else
        drive(con.at("Y").at(0), Op::kNot, m);
      record(name, type, "Y", con.at("Y").at(0));
    } else if (type.rfind("$_", 0) == 0) {
      internal_flop(type, con, pin);
      record(name, type, "Q", con.at("Q").at(0));
    } else {
      if (lib_ == nullptr) throw std::runtime_error("cell type " + type + " needs a library");
      library_cell(name, lib_->cell(type), con, pin);
    }
  }

  void finish() {
    for (Node& x : n_.nodes) {
      if (x.op == Op::kBuf && x.a == -1) x = {Op::kZero};  // an undriven net reads 0
    }
  }
  std::unordered_map<long, int> net_;

 private:
  int konst(int& slot, Op op) {
    if (slot < 0) slot = add(op, -1);
    return slot;
  }
  void function(const Json& out, const std::string& f,
                const std::function<int(const std::string&)>& env) {
    const int r = Expr(f, n_.nodes, env).parse();
    drive(out, Op::kBuf, r);
  }
  void record(const std::string& cell, const std::string& type, const std::string& pin,
              const Json& b) {
    n_.cell_outputs.push_back({cell, type, pin, bit(b), {}});
  }
  int active(int node, char pol) { return pol == 'P' ? node : add(Op::kNot, node); }

  // $_DFF_P_, $_DFF_PN0_, $_DFFE_PN0P_, $_SDFFE_PP0P_, $_DFFSR_PNN_, ...: positive clock only.
  template <class PinFn>
  void internal_flop(const std::string& type, const Json& con, PinFn pin) {
    static const std::regex re(R"(\$_(DFF|DFFE|SDFF|SDFFE|SDFFCE|DFFSR|DFFSRE)_([PN])([NP01]*)_)");
    std::smatch m;
    if (!std::regex_match(type, m, re)) throw std::runtime_error("unsupported cell " + type);
    if (m[2] != "P") throw std::runtime_error("unsupported cell " + type + ": negative-edge clock");
    const std::string kind = m[1], pol = m[3];
    Flop f;
    f.d = pin("D");
    const bool en = kind == "DFFE" || kind == "SDFFE" || kind == "SDFFCE" || kind == "DFFSRE";
    if (en) f.en = active(pin("E"), pol.back());
    if (kind == "DFF" || kind == "DFFE") {
      if (pol.size() >= 2) (pol[1] == '0' ? f.clear : f.preset) = active(pin("R"), pol[0]);
    } else if (kind == "DFFSR" || kind == "DFFSRE") {
      f.preset = active(pin("S"), pol[0]);
      f.clear = active(pin("R"), pol[1]);
    } else {  // synchronous reset: a mux in front of D (over the enable unless SDFFCE)
      const int r = active(pin("R"), pol[0]);
      f.d = add(Op::kMux, r, f.d, pol[1] == '1' ? one() : zero());
      if (kind == "SDFFE") f.en = add(Op::kOr, r, f.en);
    }
    new_flop(f, con.at("Q").at(0));
  }
  void new_flop(Flop f, const Json& q) {
    f.q = bit(q);
    n_.nodes[f.q] = {Op::kQ, static_cast<int>(n_.flops.size())};
    n_.flops.push_back(f);
  }

  template <class PinFn>
  void library_cell(const std::string& name, const Cell& lc, const Json& con, PinFn pin) {
    int q = -1;
    auto env = [&](const std::string& p) {
      if (lc.has_ff && p == lc.ff.iq) return q;
      if (lc.has_ff && p == lc.ff.iqn) return add(Op::kNot, q);
      if (!con.contains(p)) throw std::runtime_error(lc.name + ": pin " + p + " not connected");
      return pin(p);
    };
    if (lc.has_ff) {
      if (lc.ff.clocked_on.find_first_of("!'") != std::string::npos) {
        throw std::runtime_error("unsupported cell " + lc.name + ": negative-edge clock");
      }
      q = add(Op::kQ, static_cast<int>(n_.flops.size()));
      Flop f;
      f.q = q;
      f.d = Expr(lc.ff.next_state, n_.nodes, env).parse();
      if (!lc.ff.clear.empty()) f.clear = Expr(lc.ff.clear, n_.nodes, env).parse();
      if (!lc.ff.preset.empty()) f.preset = Expr(lc.ff.preset, n_.nodes, env).parse();
      n_.flops.push_back(f);
    }
    for (const auto& [pname, p] : lc.pins) {
      if (p.direction != "output" || !con.contains(pname)) continue;
      if (p.function.empty())
        throw std::runtime_error("unsupported cell " + lc.name + ": output " + pname +
                                 " has no function");
      function(con.at(pname).at(0), p.function, env);
      record(name, lc.name, pname, con.at(pname).at(0));
    }
  }

  Netlist& n_;
  const Library* lib_;
  int zero_ = -1, one_ = -1;
};

}  // namespace

int Netlist::port_node(const std::string& port, int bit, bool output) const {
  for (const PortBit& p : output ? outputs : inputs) {
    if (p.port == port && p.bit == bit) return p.node;
  }
  throw std::runtime_error("netlist has no " + std::string(output ? "output " : "input ") + port +
                           "[" + std::to_string(bit) + "]");
}

Netlist read_yosys_json(const std::string& text, const std::string& top, const Library* lib) {
  const Json j = Json::parse(text);
  const Json& m = j.at("modules").at(top);
  Netlist n;
  Builder b(n, lib);
  for (const auto& [name, p] : m.at("ports").items()) {
    const Json& bits = p.at("bits");
    for (std::size_t i = 0; i < bits.size(); ++i) {
      if (p.at("direction") == "input") {
        b.drive(bits[i], Op::kInput, static_cast<int>(n.inputs.size()));
        n.inputs.push_back({name, static_cast<int>(i), b.bit(bits[i])});
      }
    }
  }
  for (const auto& [name, c] : m.at("cells").items()) b.cell(name, c);
  for (const auto& [name, p] : m.at("ports").items()) {
    const Json& bits = p.at("bits");
    for (std::size_t i = 0; i < bits.size(); ++i) {
      if (p.at("direction") == "output")
        n.outputs.push_back({name, static_cast<int>(i), b.bit(bits[i])});
    }
  }
  b.finish();
  // Fan-out of every cell output: the library pins it drives (their capacitance is its load).
  std::unordered_map<int, std::size_t> by_node;
  for (std::size_t k = 0; k < n.cell_outputs.size(); ++k) by_node[n.cell_outputs[k].node] = k;
  for (const auto& [name, c] : m.at("cells").items()) {
    const std::string type = c.at("type");
    for (const auto& [pin, bits] : c.at("connections").items()) {
      const auto dir = c.contains("port_directions") ? c["port_directions"].value(pin, "") : "";
      if (dir != "input" || !bits.at(0).is_number()) continue;
      const auto it = by_node.find(b.net_.at(bits.at(0).get<long>()));
      if (it != by_node.end()) n.cell_outputs[it->second].fanout_pins.push_back(type + "/" + pin);
    }
  }
  return n;
}

}  // namespace brdf::sim::gates
