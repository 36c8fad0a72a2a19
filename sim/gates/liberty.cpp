#include "sim/gates/liberty.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace brdf::sim::gates {
namespace {

// The syntax tree: `type (args) { attributes; groups }`, `name : value;`, `name (args);`.
struct Group {
  std::string type;
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> attrs;               // simple attributes
  std::vector<std::pair<std::string, std::vector<std::string>>> lists;  // complex attributes
  std::vector<Group> groups;
  std::string attr(const std::string& k) const {
    for (const auto& [n, v] : attrs) {
      if (n == k) return v;
    }
    return "";
  }
  const std::vector<std::string>* list(const std::string& k) const {
    for (const auto& [n, v] : lists) {
      if (n == k) return &v;
    }
    return nullptr;
  }
};

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}

  Group top() {
    Group g;
    std::string name = word();
    g.type = name;
    expect('(');
    g.args = args();
    expect('{');
    body(g);
    return g;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const long line =
        1 + std::count(t_.begin(), t_.begin() + static_cast<long>(std::min(p_, t_.size())), '\n');
    throw std::runtime_error("liberty line " + std::to_string(line) + ": " + what);
  }
  void skip() {
    for (;;) {
      while (p_ < t_.size() && (std::isspace(static_cast<unsigned char>(t_[p_])) || t_[p_] == '\\'))
        ++p_;
      if (t_.compare(p_, 2, "/*") == 0) {
        const auto e = t_.find("*/", p_ + 2);
        if (e == std::string::npos) fail("unterminated comment");
        p_ = e + 2;
      } else {
        return;
      }
    }
  }
  char peek() {
    skip();
    return p_ < t_.size() ? t_[p_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++p_;
  }
  // A name, a number or a quoted string (quotes removed).
  std::string word() {
    skip();
    if (p_ >= t_.size()) fail("unexpected end");
    if (t_[p_] == '"') {
      const auto e = t_.find('"', p_ + 1);
      if (e == std::string::npos) fail("unterminated string");
      std::string s = t_.substr(p_ + 1, e - p_ - 1);
      p_ = e + 1;
      return s;
    }
    const std::size_t b = p_;
    while (p_ < t_.size() && std::string("(){}:;,\"").find(t_[p_]) == std::string::npos &&
           !std::isspace(static_cast<unsigned char>(t_[p_]))) {
      ++p_;
    }
    if (b == p_) fail(std::string("unexpected '") + t_[p_] + "'");
    return t_.substr(b, p_ - b);
  }
  std::vector<std::string> args() {
    std::vector<std::string> v;
    while (peek() != ')') {
      v.push_back(word());
      if (peek() == ',') ++p_;
    }
    ++p_;
    return v;
  }
  void body(Group& g) {
    while (peek() != '}') {
      const std::string name = word();
      if (peek() == ':') {
        ++p_;
        std::string v = word();
        while (peek() != ';' && peek() != '}') v += " " + word();  // unquoted values with spaces
        if (peek() == ';') ++p_;
        g.attrs.emplace_back(name, v);
        continue;
      }
      expect('(');
      std::vector<std::string> a = args();
      if (peek() == '{') {
        ++p_;
        Group sub;
        sub.type = name;
        sub.args = std::move(a);
        body(sub);
        g.groups.push_back(std::move(sub));
      } else {
        if (peek() == ';') ++p_;
        g.lists.emplace_back(name, std::move(a));
      }
    }
    ++p_;
  }

  const std::string& t_;
  std::size_t p_ = 0;
};

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, ',')) {
    if (cur.find_first_not_of(" \t") != std::string::npos) v.push_back(std::stod(cur));
  }
  return v;
}

Table table(const Group& g) {
  Table t;
  if (const auto* i1 = g.list("index_1")) t.index_1 = numbers(i1->at(0));
  if (const auto* i2 = g.list("index_2")) t.index_2 = numbers(i2->at(0));
  if (const auto* vs = g.list("values")) {
    for (const std::string& row : *vs) t.values.push_back(numbers(row));
  }
  if (t.values.empty()) throw std::runtime_error("liberty: table " + g.type + " without values");
  return t;
}

Pin pin(const Group& g) {
  Pin p;
  p.direction = g.attr("direction");
  if (!g.attr("capacitance").empty()) p.capacitance = std::stod(g.attr("capacitance"));
  p.function = g.attr("function");
  for (const Group& ip : g.groups) {
    if (ip.type != "internal_power") continue;
    for (const Group& t : ip.groups) {
      if (t.type == "rise_power") p.rise_energy.push_back(table(t));
      if (t.type == "fall_power") p.fall_energy.push_back(table(t));
    }
  }
  return p;
}

Cell cell(const Group& g) {
  Cell c;
  c.name = g.args.at(0);
  if (!g.attr("area").empty()) c.area = std::stod(g.attr("area"));
  if (!g.attr("cell_leakage_power").empty()) c.leakage = std::stod(g.attr("cell_leakage_power"));
  for (const Group& s : g.groups) {
    if (s.type == "pin") {
      for (const std::string& n : s.args) c.pins[n] = pin(s);
    } else if (s.type == "ff") {
      c.has_ff = true;
      c.ff = {s.args.at(0),         s.args.size() > 1 ? s.args[1] : "",
              s.attr("next_state"), s.attr("clocked_on"),
              s.attr("clear"),      s.attr("preset")};
    }
  }
  return c;
}

// Index of the interval of `v` that holds x, and the weight of its upper end (clamped).
std::pair<std::size_t, double> locate(const std::vector<double>& v, double x) {
  if (v.size() < 2) return {0, 0.0};
  std::size_t i = 0;
  while (i + 2 < v.size() && x > v[i + 1]) ++i;
  const double w = (x - v[i]) / (v[i + 1] - v[i]);
  return {i, std::clamp(w, 0.0, 1.0)};
}

}  // namespace

double Table::at(double x, double y) const {
  const auto [i, wi] = locate(index_1, x);
  const auto [j, wj] = locate(index_2, y);
  auto v = [&](std::size_t a, std::size_t b) {
    const auto& row = values[std::min(a, values.size() - 1)];
    return row[std::min(b, row.size() - 1)];
  };
  const double lo = v(i, j) * (1 - wj) + v(i, j + 1) * wj;
  const double hi = v(i + 1, j) * (1 - wj) + v(i + 1, j + 1) * wj;
  return values.size() == 1 ? (index_1.size() > 1 ? v(0, i) * (1 - wi) + v(0, i + 1) * wi : v(0, 0))
                            : lo * (1 - wi) + hi * wi;
}

const Cell& Library::cell(const std::string& type) const {
  const auto it = cells.find(type);
  if (it == cells.end()) throw std::runtime_error("cell '" + type + "' is not in library " + name);
  return it->second;
}

Library parse_liberty(const std::string& text) {
  const Group top = Parser(text).top();
  if (top.type != "library") throw std::runtime_error("liberty: the top group is not library()");
  Library lib;
  lib.name = top.args.empty() ? "" : top.args[0];
  if (!top.attr("nom_voltage").empty()) lib.voltage = std::stod(top.attr("nom_voltage"));
  for (const Group& g : top.groups) {
    if (g.type == "cell") {
      Cell c = cell(g);
      lib.cells[c.name] = std::move(c);
    }
  }
  return lib;
}

}  // namespace brdf::sim::gates
