#include "sim/flow/mutate.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "model/formats.hpp"
#include "sim/flow/template.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/harness.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/models/model_cache.hpp"
#include "sim/regression.hpp"
#include "sim/sweep.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/process.hpp"
#include "sim/util/provenance.hpp"
#include "sim/util/timer.hpp"

namespace brdf::sim::mutate {
namespace {

// OUT/work/mutant_top.v: the netlist behind a simulation-only wrapper that samples every input
// at the falling edge. The harness drives inputs with the falling edge, so the netlist sees the
// same values in the same cycle; but none of its logic hangs off a top-level input. Fed straight
// from the inputs, Verilator 5.006 computes the flattened mutant netlists wrongly (mutant 0 of
// paper and exp2log2 failed the regression, while Icarus and a Verilator test bench with the
// same netlist as a submodule were right).
void write_wrapper(const std::string& dir, const arch::Config& a, int mutsel_width) {
  util::write_file_atomic(dir + "/mutant_top.v", wrapper_text(a, mutsel_width));
}

// OUT/work/mutant.v: every mutant of the list behind
// mutsel (0: none). Each Yosys script is written beside its log (yosys_list.ys, yosys_apply.ys).
void build_netlist(const Options& o, const std::string& dir, std::vector<Mutant>& list) {
  const std::vector<std::string> files = tradeoff::write_tool_rtl(*o.arch, dir);
  const std::string list_file = dir + "/list.ys";
  const std::string ys_list = write_script(
      dir + "/yosys_list.ys", list_script(files, *o.arch, o.mutants, o.seed, list_file));
  util::run_or_throw("yosys mutate -list", "yosys -q -s " + util::shell_quote(ys_list),
                     dir + "/yosys_list.log");
  list = parse_list(util::read_file(list_file));
  const int width = static_cast<int>(std::ceil(std::log2(static_cast<double>(list.size()) + 1.0)));
  std::string apply;
  for (const Mutant& m : list) {
    apply += "mutate -ctrl mutsel " + std::to_string(width) + " " + std::to_string(m.id) + " " +
             m.options + "\n";
  }
  util::write_file_atomic(dir + "/apply.ys", apply);
  write_wrapper(dir, *o.arch, width);
  const std::string ys_apply = write_script(
      dir + "/yosys_apply.ys", apply_script(files, *o.arch, dir + "/apply.ys", dir + "/mutant.v"));
  util::run_or_throw("yosys mutate -ctrl", "yosys -q -s " + util::shell_quote(ys_apply),
                     dir + "/yosys_apply.log");
}

// The netlist's model in the model cache (built once per netlist): a unit of it with any one
// mutant switched on.
class Plugin {
 public:
  Plugin(const std::string& dir, const arch::Config& a) {
    ModelRecipe r;
    r.label = "the mutants of " + a.name;
    r.top = "brdf_mutant_top";
    r.prefix = "Vmutant";
    r.sources = {{"mutant_top.v", util::read_file(dir + "/mutant_top.v")},
                 {"mutant.v", util::read_file(dir + "/mutant.v")}};
    r.args = {"-Wno-lint", "-Wno-style", "-Wno-UNOPTFLAT"};
    so_ = model_library(r);
  }
  std::unique_ptr<RtlUnit> make(int cos_width, int mutsel) const {
    return load_unit(so_, cos_width, mutsel);
  }

 private:
  std::string so_;
};

// The first set mutant `id` fails, and how ("" / "": it survives them all).
std::pair<std::string, std::string> first_kill(const Plugin& p, const arch::Config& a,
                                               const std::vector<StimulusSet>& sets, int id) {
  const auto unit = p.make(a.cos_width, id);
  for (const StimulusSet& s : sets) {
    std::string why = first_failure(*unit, a, s);
    if (!why.empty()) return {s.name, why};
  }
  return {"", ""};
}

void grade(const Options& o, const Plugin& p, const std::vector<StimulusSet>& sets, Report& r,
           const std::function<void(const std::string&)>& progress) {
  const auto base = first_kill(p, *o.arch, sets, 0);
  if (!base.first.empty()) {
    throw std::runtime_error("the unmutated netlist fails '" + base.first + "': " + base.second);
  }
  std::mutex mu;
  std::size_t done = 0;
  util::parallel_for(r.list.size(), o.threads, [&](std::size_t k) {
    Mutant& m = r.list[k];
    std::tie(m.killed_by, m.detail) = first_kill(p, *o.arch, sets, m.id);
    m.verdict = m.killed_by.empty() ? "survived" : "killed";
    const std::lock_guard<std::mutex> lock(mu);
    if (++done % 50 == 0 || done == r.list.size()) {
      progress("graded " + std::to_string(done) + "/" + std::to_string(r.list.size()) + " mutants");
    }
  });
}

// A survivor differs somewhere (a test gap) or nowhere (equivalent): every input at full rate,
// then a long stream under gaps and back-pressure for what only a stall can show.
void classify(const Options& o, const Plugin& p, Mutant& m) {
  SweepConfig cfg = sweep_config(*o.arch);
  cfg.threads = o.threads;
  cfg.progress = false;
  cfg.keep_mismatches = 1;
  const int id = m.id, width = o.arch->cos_width;
  cfg.make_unit = [&p, id, width] { return p.make(width, id); };
  const SweepResult s = run_sweep(cfg);
  if (s.mismatches > 0) {
    const Mismatch& x = s.first_mismatches.front();
    std::ostringstream d;
    d << s.mismatches << " of " << s.vectors << " vectors differ, first cos " << x.cos_code << " n "
      << x.n_code << ": rtl 0x" << std::hex << x.rtl.spec << "/" << x.rtl.flags << " golden 0x"
      << x.golden.spec << "/" << x.golden.flags;
    m.verdict = "test_gap";
    m.detail = d.str();
    return;
  }
  StimulusSet stalls{"exhaustive: 200000 random under back-pressure",
                     in_format(random_vectors(200000, 7), width),
                     {},
                     false};
  stalls.opts.gap = 0.2;
  stalls.opts.stall = 0.5;
  stalls.opts.seed = 7;
  const std::string why = first_failure(*p.make(width, id), *o.arch, stalls);
  m.verdict = why.empty() ? "equivalent" : "test_gap";
  m.detail = why;
}

// OUT/work/verdicts/ID: the netlist's hash, the verdict and its detail, written as each survivor is
// classified; read back only for the same netlist (the same RTL, seed and mutant count).
std::string verdict_path(const std::string& dir, int id) {
  return dir + "/verdicts/" + std::to_string(id);
}

bool reuse_verdict(const std::string& dir, const std::string& netlist_hash, Mutant& m) {
  const std::string path = verdict_path(dir, m.id);
  if (!util::exists(path)) return false;
  std::istringstream in(util::read_file(path));
  std::string hash, verdict, detail;
  std::getline(in, hash);
  std::getline(in, verdict);
  std::getline(in, detail);
  if (hash != netlist_hash || (verdict != "equivalent" && verdict != "test_gap")) return false;
  m.verdict = verdict;
  m.detail = detail;
  return true;
}

void classify_survivors(const Options& o, const Plugin& p, const std::string& dir, Report& r,
                        const std::function<void(const std::string&)>& progress) {
  const std::string hash = util::hash_hex(util::read_file(dir + "/mutant.v"));
  util::ensure_dir(dir + "/verdicts");
  std::size_t k = 0, n = 0;
  for (const Mutant& m : r.list) n += m.verdict == "survived";
  for (Mutant& m : r.list) {
    if (m.verdict != "survived") continue;
    const std::string which =
        std::to_string(++k) + "/" + std::to_string(n) + " (mutant " + std::to_string(m.id) + ")";
    if (o.resume && reuse_verdict(dir, hash, m)) {
      progress("survivor " + which + ": " + m.verdict + ", from the earlier run");
      continue;
    }
    progress("exhaustive sweep of survivor " + which);
    classify(o, p, m);
    std::string detail = m.detail;
    std::replace(detail.begin(), detail.end(), '\n', ' ');
    util::write_file_atomic(verdict_path(dir, m.id),
                            hash + "\n" + m.verdict + "\n" + detail + "\n");
  }
}

void tally(Report& r, const std::vector<StimulusSet>& sets) {
  r.kills_per_set.assign(sets.size(), 0);
  for (const Mutant& m : r.list) {
    if (m.verdict == "killed") {
      ++r.killed;
      for (std::size_t k = 0; k < sets.size(); ++k)
        r.kills_per_set[k] += sets[k].name == m.killed_by;
    } else {
      ++r.survived;
      r.equivalent += m.verdict == "equivalent";
      r.test_gaps += m.verdict == "test_gap";
    }
  }
  const int live = r.mutants - r.equivalent;
  r.score = live > 0 ? static_cast<double>(r.killed) / live : 1.0;
}

}  // namespace

std::string list_script(const std::vector<std::string>& files, const arch::Config& a, int count,
                        std::uint64_t seed, const std::string& list) {
  Fields f = rtl_fields(files, a);
  f.insert(f.end(),
           {{"COUNT", std::to_string(count)}, {"SEED", std::to_string(seed)}, {"LIST", list}});
  return fill_template("mutate_list.ys", f);
}

std::string apply_script(const std::vector<std::string>& files, const arch::Config& a,
                         const std::string& apply, const std::string& netlist) {
  Fields f = rtl_fields(files, a);
  f.insert(f.end(), {{"APPLY", apply}, {"NETLIST", netlist}});
  return fill_template("mutate_apply.ys", f);
}

std::string wrapper_text(const arch::Config& a, int mutsel_width) {
  const auto msb = [](int w) { return std::to_string(w - 1); };
  return fill_template("mutant_top.v", {{"COS_MSB", msb(a.cos_width)},
                                        {"N_MSB", msb(kNWidth)},
                                        {"SPEC_MSB", msb(kOut.width)},
                                        {"FLAGS_MSB", msb(kFlagWidth)},
                                        {"SEL_MSB", msb(mutsel_width)}});
}

std::vector<Mutant> parse_list(const std::string& text) {
  static const std::regex opt(R"(-(mode|module|cell|src) (\S+))");
  std::vector<Mutant> list;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line.rfind("mutate ", 0) != 0)
      throw std::runtime_error("not a mutate line: '" + line + "'");
    Mutant m;
    m.id = static_cast<int>(list.size()) + 1;
    m.options = line.substr(7);
    for (auto it = std::sregex_iterator(line.begin(), line.end(), opt);
         it != std::sregex_iterator(); ++it) {
      const std::string key = (*it)[1], val = (*it)[2];
      if (key == "mode") m.mode = val;
      if (key == "module") m.module = val;
      if (key == "cell") m.cell = val;
      if (key == "src" && m.src.empty()) m.src = val;  // the innermost source line first
    }
    if (m.mode.empty() || m.cell.empty())
      throw std::runtime_error("mutate line without -mode/-cell: '" + line + "'");
    // The source as the repository names it (rtl/...), and its module: one module per file.
    if (const auto at = m.src.rfind("rtl/"); at != std::string::npos) m.src = m.src.substr(at);
    if (!m.src.empty()) {
      const std::string file = m.src.substr(0, m.src.find(':'));
      const std::string stem = file.substr(file.rfind('/') + 1);
      m.module = stem.substr(0, stem.find('.'));
    }
    list.push_back(std::move(m));
  }
  return list;
}

Report run(const Options& o, const std::function<void(const std::string&)>& progress) {
  Report r;
  r.arch = o.arch->name;
  r.seed = o.seed;
  const std::string dir = o.out + "/work";
  util::ensure_dir(dir);
  const unsigned threads = util::thread_count(o.threads);
  util::Stopwatch sw;
  progress("yosys: " + std::to_string(o.mutants) + " mutations of " + r.arch + ", one netlist");
  build_netlist(o, dir, r.list);
  r.mutants = static_cast<int>(r.list.size());
  progress("verilator + c++: the mutant netlist (a minute or two)");
  const Plugin plugin(dir, *o.arch);
  r.build_s = sw.seconds();
  const std::vector<StimulusSet> sets = regression_sets(*o.arch);
  for (const StimulusSet& s : sets) r.sets.emplace_back(s.name, s.in.size());
  sw.restart();
  Options go = o;
  go.threads = threads;
  grade(go, plugin, sets, r, progress);
  r.grade_s = sw.seconds();
  sw.restart();
  if (o.classify) {
    classify_survivors(go, plugin, dir, r, progress);
    r.classified = true;
  }
  r.classify_s = sw.seconds();
  tally(r, sets);
  return r;
}

std::string to_json(const Report& r) {
  nlohmann::ordered_json j{
      {"arch", r.arch},         {"mutants", r.mutants},       {"killed", r.killed},
      {"survived", r.survived}, {"equivalent", r.equivalent}, {"test_gaps", r.test_gaps},
      {"score", r.score},       {"classified", r.classified}, {"seed", r.seed}};
  j["provenance"] = util::provenance();
  j["score_exhaustive"] =
      r.classified && r.mutants > r.equivalent
          ? static_cast<double>(r.killed + r.test_gaps) / (r.mutants - r.equivalent)
          : 1.0;
  for (std::size_t k = 0; k < r.sets.size(); ++k) {
    j["sets"].push_back(
        {{"name", r.sets[k].first}, {"vectors", r.sets[k].second}, {"kills", r.kills_per_set[k]}});
  }
  j["seconds"] = {{"build", r.build_s}, {"grade", r.grade_s}, {"classify", r.classify_s}};
  j["survivors"] = nlohmann::ordered_json::array();
  for (const Mutant& m : r.list) {
    if (m.verdict == "killed") continue;
    j["survivors"].push_back({{"id", m.id},
                              {"mode", m.mode},
                              {"src", m.src},
                              {"module", m.module},
                              {"cell", m.cell},
                              {"verdict", m.verdict},
                              {"difference", m.detail}});
  }
  return j.dump(2) + "\n";
}

std::string to_table(const Report& r) {
  std::ostringstream s;
  char line[512];
  if (r.classified) {
    std::snprintf(
        line, sizeof line,
        "%s: %d mutants, %d killed, %d survived (%d equivalent, %d test gaps), score %.4f\n",
        r.arch.c_str(), r.mutants, r.killed, r.survived, r.equivalent, r.test_gaps, r.score);
  } else {  // an unclassified survivor may be equivalent: the score is a lower bound
    std::snprintf(line, sizeof line,
                  "%s: %d mutants, %d killed, %d survived (not classified), score >= %.4f\n",
                  r.arch.c_str(), r.mutants, r.killed, r.survived, r.score);
  }
  s << line << "\n";
  std::snprintf(line, sizeof line, "%-44s %9s %6s\n", "regression set (in order)", "vectors",
                "kills");
  s << line;
  for (std::size_t k = 0; k < r.sets.size(); ++k) {
    std::snprintf(line, sizeof line, "%-44s %9zu %6d\n", r.sets[k].first.c_str(), r.sets[k].second,
                  r.kills_per_set[k]);
    s << line;
  }
  s << "\n";
  std::snprintf(line, sizeof line, "%5s %-10s %-7s %-18s %s\n", "id", "verdict", "mode", "module",
                "source / difference");
  s << line;
  for (const Mutant& m : r.list) {
    if (m.verdict == "killed") continue;
    std::snprintf(line, sizeof line, "%5d %-10s %-7s %-18s %s %s\n", m.id, m.verdict.c_str(),
                  m.mode.c_str(), m.module.c_str(), m.src.c_str(), m.detail.c_str());
    s << line;
  }
  return s.str();
}

}  // namespace brdf::sim::mutate
