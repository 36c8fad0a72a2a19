#include "sim/wave.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <map>
#include <regex>
#include <set>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "model/arch.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim {

std::vector<TraceSignal> vcd_signals(const std::string& vcd_header) {
  std::vector<TraceSignal> out;
  std::vector<std::string> scope;
  std::istringstream in(vcd_header);
  std::string tok;
  while (in >> tok) {
    if (tok == "$scope") {
      std::string kind, name;
      in >> kind >> name;
      scope.push_back(name);
    } else if (tok == "$upscope") {
      if (!scope.empty()) scope.pop_back();
    } else if (tok == "$var") {
      std::string kind, id, name, next;
      int width = 0;
      in >> kind >> width >> id >> name >> next;
      std::string path;
      for (const auto& s : scope) path += s + ".";
      path += name;
      if (next != "$end" && next.front() == '[')
        path += next;
      else if (width > 1)
        path += "[" + std::to_string(width - 1) + ":0]";
      out.push_back({path, width});
    } else if (tok == "$enddefinitions") {
      break;
    }
  }
  // Verilator lists a port both at the top and inside the module: keep the module's copy.
  std::vector<TraceSignal> dedup;
  for (const auto& s : out) {
    if (std::count(s.path.begin(), s.path.end(), '.') >= 2) dedup.push_back(s);
  }
  return dedup;
}

namespace {

std::string leaf(const std::string& path) {
  std::string n = path.substr(path.rfind('.') + 1);
  return n.substr(0, n.find('['));
}

std::string radix(const TraceSignal& s, const std::set<std::string>& signed_paths) {
  if (s.width == 1) return "@28";  // binary
  if (leaf(s.path).find("flags") != std::string::npos) return "@28";
  return signed_paths.count(s.path.substr(0, s.path.find('[')))
             ? "@420"
             : "@24";  // signed / unsigned decimal
}

// The RTL without its comments, line for line.
std::string uncommented(const std::string& text) {
  std::string out;
  for (std::size_t k = 0; k < text.size();) {
    if (text.compare(k, 2, "//") == 0) {
      k = text.find('\n', k);
    } else if (text.compare(k, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", k + 2);
      out += std::string(
          static_cast<std::size_t>(std::count(
              text.begin() + static_cast<long>(k),
              end == std::string::npos ? text.end() : text.begin() + static_cast<long>(end), '\n')),
          '\n');  // the lines stay where they were
      k = end == std::string::npos ? end : end + 2;
    } else {
      out += text[k++];
    }
    if (k == std::string::npos) break;
  }
  return out;
}

// The names one statement declares, each with whether it is signed: `logic signed [..] a, b`,
// the ports of a module header (`input logic [..] x_i, output logic y_o`), `wire`s and `reg`s.
// Split at the commas, a piece with a type starts a declaration and a bare name continues it.
void declared(const std::string& statement, std::map<std::string, bool>& names) {
  static const std::regex typed(
      R"(\b(?:logic|wire|reg)\b\s*(signed\b)?\s*(?:\[[^\]]*\]\s*)*(\w+))");
  static const std::regex bare(R"(^\s*(\w+)\s*(=.*)?$)");
  std::istringstream in(statement);
  std::smatch m;
  bool in_decl = false, is_signed = false;
  for (std::string piece; std::getline(in, piece, ',');) {
    if (std::regex_search(piece, m, typed)) {
      in_decl = true, is_signed = m[1].matched;
      names[m[2]] = is_signed;
    } else if (in_decl && std::regex_match(piece, m, bare)) {
      names[m[1]] = is_signed;
    } else {
      in_decl = false;
    }
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// Whether a line's comment calls what it declares signed ("Q.16 signed", "two's complement"):
// a port arrives as plain logic (conventions 14) and the comment gives its format.
bool comment_says_signed(const std::string& line) {
  static const std::regex yes(R"(\bsigned\b|two's complement)"), no(R"(\bunsigned\b)");
  const std::size_t c = line.find("//");
  if (c == std::string::npos) return false;
  const std::string comment = line.substr(c);
  return std::regex_search(comment, yes) && !std::regex_search(comment, no);
}

// Each module's declared names and whether each is signed: declared `signed`, or so described
// by the comment on its line.
std::map<std::string, std::map<std::string, bool>> declarations(
    const std::vector<SourceFile>& rtl) {
  static const std::regex module_name(R"(^\s+(\w+))");
  std::map<std::string, std::map<std::string, bool>> out;
  for (const SourceFile& f : rtl) {
    const std::string text = uncommented(f.text);
    const std::vector<std::string> raw = lines_of(f.text), code = lines_of(text);
    for (std::size_t at = text.find("module"); at != std::string::npos;
         at = text.find("module", at + 6)) {
      const bool word =
          (at == 0 ||
           (!std::isalnum(static_cast<unsigned char>(text[at - 1])) && text[at - 1] != '_')) &&
          at + 6 < text.size() && std::isspace(static_cast<unsigned char>(text[at + 6]));
      const std::size_t end = text.find("endmodule", at);
      std::smatch m;
      const std::string rest = text.substr(at + 6, 200);
      if (!word || end == std::string::npos || !std::regex_search(rest, m, module_name)) continue;
      auto& names = out[m[1]];
      std::istringstream body(text.substr(at, end - at));
      for (std::string statement; std::getline(body, statement, ';');) declared(statement, names);
      const auto first = static_cast<std::size_t>(
          std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      const auto last =
          first + static_cast<std::size_t>(std::count(text.begin() + static_cast<long>(at),
                                                      text.begin() + static_cast<long>(end), '\n'));
      for (std::size_t l = first; l <= last && l < raw.size() && l < code.size(); ++l) {
        std::map<std::string, bool> on_line;
        std::string line = code[l];
        std::replace(line.begin(), line.end(), ';', ',');
        if (comment_says_signed(raw[l])) declared(line, on_line);
        for (const auto& [name, is_signed] : on_line) names[name] = true;
      }
      at = end;
    }
  }
  return out;
}

// Stage groups show the registers and the main combinational results, not the _d copies or
// the sign/zero extensions made only to size an operand.
bool worth_showing(const std::string& name) {
  static const std::regex hide("(_d|_ext|_ext_s|_full|_low|_neg)$");
  return !std::regex_search(name, hide);
}

int stage_of(const std::string& name) {
  static const std::regex re("^s([0-9]+)_");
  std::smatch m;
  return std::regex_search(name, m, re) ? std::stoi(m[1]) : 0;
}

std::string module_of(const std::string& path) {
  const auto last = path.rfind('.');
  const auto prev = path.rfind('.', last - 1);
  return path.substr(prev + 1, last - prev - 1);
}

}  // namespace

std::set<std::string> signed_signals(const std::vector<TraceSignal>& signals,
                                     const std::vector<SourceFile>& rtl) {
  const auto modules = declarations(rtl);
  std::map<std::string, std::vector<std::string>> scopes;  // scope -> its signals' names
  for (const TraceSignal& s : signals) {
    const std::string path = s.path.substr(0, s.path.find('['));
    scopes[path.substr(0, path.rfind('.'))].push_back(leaf(path));
  }
  std::set<std::string> out;
  for (const auto& [scope, names] : scopes) {
    // The module that declares the most of the scope's names, then the one with fewest others.
    const std::map<std::string, bool>* best = nullptr;
    std::size_t best_hits = 0, best_rest = 0;
    for (const auto& [module, decl] : modules) {
      std::size_t hits = 0;
      for (const std::string& n : names) hits += decl.count(n);
      const std::size_t rest = decl.size() - hits;
      if (hits > best_hits || (hits == best_hits && hits > 0 && rest < best_rest)) {
        best = &decl, best_hits = hits, best_rest = rest;
      }
    }
    if (best == nullptr) continue;
    for (const std::string& n : names) {
      const auto it = best->find(n);
      if (it != best->end() && it->second) out.insert(scope + "." + n);
    }
  }
  return out;
}

std::string gtkw_save_file(const std::string& dumpfile, const std::vector<TraceSignal>& signals,
                           const std::set<std::string>& signed_paths, std::uint64_t period_ps) {
  // GTKWave's zoom z shows 2^-z time units per pixel; z = -4 (16 ps a pixel) was the view of the
  // traces at 10 ps a clock: the same clocks per pixel at every period.
  const double zoom = -std::log2(1.6 * static_cast<double>(period_ps));
  std::ostringstream o;
  o << "[dumpfile] \"" << dumpfile << "\"\n"
    << "[timestart] 0\n[size] 1600 900\n[pos] -1 -1\n*" << std::fixed << std::setprecision(6)
    << zoom << " 0 -1\n"
    << "[sst_width] 260\n[signals_width] 360\n[sst_expanded] 1\n[sst_vpaned_height] 250\n";
  std::vector<TraceSignal> inputs, outputs, rest;
  std::map<std::pair<std::string, int>, std::vector<TraceSignal>> stages;  // (module, stage)
  for (const auto& s : signals) {
    const std::string n = leaf(s.path);
    const bool top = module_of(s.path) == "brdf_unit";
    if (top && n.size() > 2 && n.compare(n.size() - 2, 2, "_i") == 0) {
      inputs.push_back(s);
    } else if (top && n.size() > 2 && n.compare(n.size() - 2, 2, "_o") == 0) {
      outputs.push_back(s);
    } else if (const int k = stage_of(n); k > 0) {
      if (worth_showing(n)) stages[{module_of(s.path), k}].push_back(s);
    } else if (n.find("unused") == std::string::npos && n.rfind('_') != std::string::npos &&
               (n.compare(n.size() - 2, 2, "_q") == 0 || n == "en")) {
      rest.push_back(s);
    }
  }
  auto emit = [&](const std::string& title, const std::vector<TraceSignal>& group) {
    if (group.empty()) return;
    o << "@200\n-" << title << "\n";
    for (const auto& s : group) o << radix(s, signed_paths) << "\n" << s.path << "\n";
  };
  emit("Inputs", inputs);
  // Order stage groups as the data flows: front end first, then the core, by stage number.
  std::vector<std::pair<std::string, int>> keys;
  for (const auto& kv : stages) keys.push_back(kv.first);
  auto rank = [](const std::string& m) {
    return m.find("acos") != std::string::npos ? 0 : m.find("core") != std::string::npos ? 1 : 2;
  };
  std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
    return rank(a.first) != rank(b.first) ? rank(a.first) < rank(b.first) : a.second < b.second;
  });
  for (const auto& k : keys) emit(k.first + " stage " + std::to_string(k.second), stages[k]);
  emit("Pipeline control", rest);
  emit("Outputs", outputs);
  return o.str();
}

void write_wave(const std::vector<Vector>& vectors, const std::string& fst_path,
                const arch::Config& arch, std::uint64_t period_ps) {
  const auto unit = make_rtl_unit(arch);
  unit->open_trace(fst_path, period_ps);
  unit->reset(2);
  // Some back-pressure so the trace also shows stalls, deterministically.
  StreamOpts opts;
  opts.stall = 0.1;
  opts.seed = 1;
  unit->stream(vectors, opts);
  unit->close_trace();
}

std::string path_stem(const std::string& path) {
  const auto dot = path.rfind('.');
  const auto slash = path.rfind('/');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash)
             ? path
             : path.substr(0, dot);
}

std::vector<TraceSignal> write_wave_files(const std::vector<Vector>& vectors,
                                          const std::string& out, bool vcd,
                                          const arch::Config& arch, std::uint64_t period_ps) {
  const std::string base = path_stem(out);
  const std::string fst = vcd ? base + ".fst.tmp" : out + ".tmp";
  write_wave(vectors, fst, arch, period_ps);
  // The signal list for the save file comes from the trace's own header.
  const std::string header =
      util::run_cmd("fst2vcd " + util::shell_quote(fst) + " 2>/dev/null | sed '/enddefinitions/q'")
          .out;
  const auto signals = vcd_signals(header);
  if (signals.empty()) {
    std::remove(fst.c_str());
    throw std::runtime_error("fst2vcd could not read back " + fst + " (is gtkwave installed?)");
  }
  if (vcd) {
    const std::string tmp = out + ".tmp";
    const int status =
        util::run_cmd("fst2vcd " + util::shell_quote(fst) + " > " + util::shell_quote(tmp)).status;
    std::remove(fst.c_str());
    if (status != 0) {
      std::remove(tmp.c_str());
      throw std::runtime_error("fst2vcd failed writing " + out);
    }
    util::replace_file(tmp, out);
  } else {
    util::replace_file(fst, out);
  }
  const std::string dumpname = out.substr(out.rfind('/') + 1);
  const std::set<std::string> signed_paths = signed_signals(signals, config_rtl(arch));
  util::write_file_atomic(base + ".gtkw",
                          gtkw_save_file(dumpname, signals, signed_paths, period_ps));
  return signals;
}

}  // namespace brdf::sim
