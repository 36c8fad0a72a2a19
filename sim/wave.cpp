#include "sim/wave.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <regex>
#include <cstdio>
#include <sstream>
#include <stdexcept>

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
      if (next != "$end" && next.front() == '[') path += next;
      else if (width > 1) path += "[" + std::to_string(width - 1) + ":0]";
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

// The quantity a signal carries: its name without the stage prefix and the _d/_q suffix.
std::string quantity(const std::string& name) {
  static const std::regex re("^(s[0-9]+_)?(.*?)(_d|_q)?$");
  std::smatch m;
  return std::regex_match(name, m, re) ? m[2].str() : name;
}

// Two's-complement quantities of the design, by the names the RTL gives them.
bool is_signed_quantity(const std::string& name) {
  static const std::regex re(
      "^(in_cos_i|cos\\w*|a|b|n_a|n_b|slope|icpt|s1|h1|s2|f)$");
  return std::regex_match(quantity(name), re);
}

std::string radix(const TraceSignal& s) {
  if (s.width == 1) return "@28";  // binary
  if (leaf(s.path).find("flags") != std::string::npos) return "@28";
  return is_signed_quantity(leaf(s.path)) ? "@420" : "@24";  // signed / unsigned decimal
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

std::string gtkw_save_file(const std::string& dumpfile, const std::vector<TraceSignal>& signals,
                           std::uint64_t period_ps) {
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
    for (const auto& s : group) o << radix(s) << "\n" << s.path << "\n";
  };
  emit("Inputs", inputs);
  // Order stage groups as the data flows: front end first, then the core, by stage number.
  std::vector<std::pair<std::string, int>> keys;
  for (const auto& kv : stages) keys.push_back(kv.first);
  auto rank = [](const std::string& m) { return m.find("acos") != std::string::npos ? 0 : m.find("core") != std::string::npos ? 1 : 2; };
  std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
    return rank(a.first) != rank(b.first) ? rank(a.first) < rank(b.first) : a.second < b.second;
  });
  for (const auto& k : keys) emit(k.first + " stage " + std::to_string(k.second), stages[k]);
  emit("Pipeline control", rest);
  emit("Outputs", outputs);
  return o.str();
}

void write_wave(const std::vector<Vector>& vectors, const std::string& fst_path, const std::string& arch,
                std::uint64_t period_ps) {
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

std::vector<TraceSignal> write_wave_files(const std::vector<Vector>& vectors, const std::string& out,
                                          bool vcd, const std::string& arch, std::uint64_t period_ps) {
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
  util::write_file_atomic(base + ".gtkw", gtkw_save_file(dumpname, signals, period_ps));
  return signals;
}

}  // namespace brdf::sim
