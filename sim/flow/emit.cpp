#include "sim/flow/emit.hpp"

#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/flow/template.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::emit {
namespace {

namespace fs = std::filesystem;
const char* const kVectorFile = "brdf_unit_vectors.hex";

// The module a file defines (one module per file), or "" for a package.
std::string module_of(const std::string& text) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(R"((^|\n)module\s+(\w+))")) ? m[2].str() : "";
}

// The modules of brdf_unit's hierarchy elaborated with `a`'s parameters, by Yosys from the
// sources written under `work`. "$paramod$<hash>\brdf_lzc" and "$paramod\brdf_rom\Table=..."
// are instances of brdf_lzc and brdf_rom.
std::set<std::string> used_modules(const arch::Config& a, const std::vector<SourceFile>& rtl,
                                   const std::string& work) {
  if (util::run_cmd("command -v yosys >/dev/null 2>&1").status != 0) {
    throw InputError("brdfsim emit needs yosys on the PATH (scripts/install-deps.sh installs it)");
  }
  const std::string list = work + "/modules.txt";
  const std::string script = write_script(
      work + "/yosys.ys", hierarchy_script(write_sources(rtl, work + "/src"), a, list));
  util::run_or_throw("yosys hierarchy of " + a.name, "yosys -q -s " + util::shell_quote(script),
                     work + "/yosys.log");
  std::set<std::string> used;
  std::istringstream text(util::read_file(list));
  const std::regex line(R"(^\s+(\$paramod(\$[0-9a-f]+)?\\)?(\w+))");
  std::smatch m;
  for (std::string l; std::getline(text, l);) {
    if (std::regex_search(l, m, line)) used.insert(m[3].str());
  }
  if (used.count(a.top) == 0) throw std::runtime_error("yosys listed no " + a.top + " in " + list);
  return used;
}

// brdf_unit.sv with `a`'s parameters as its defaults, behind the emitted header.
std::string emitted_top(const arch::Config& a, std::string text) {
  for (const auto& [k, v] : a.params) {
    const std::regex re("(parameter int " + k + R"(\s*=\s*)[^,/\n]+?(\s*(,|///|\n)))");
    std::string value = std::to_string(v);
    if (k == "Arch" && v == static_cast<int>(a.family_id))
      value = std::string("brdf_pkg::Arch") + arch::traits(a.family_id).sv_name;
    std::smatch m;
    if (!std::regex_search(text, m, re))
      throw std::logic_error("brdf_unit.sv: no default to set for parameter " + k);
    text = m.prefix().str() + m[1].str() + value + m[2].str() + m.suffix().str();
  }
  std::string head;
  for (const std::string& l : header_lines(a, text)) head += l.empty() ? "//\n" : "// " + l + "\n";
  return head + "//\n" + text;
}

// Refuses an --out that is a file or a folder holding something other than an earlier emit.
void check_out_dir(const std::string& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec))
    throw InputError("--out '" + out + "' exists and is not a folder");
  const bool empty = fs::is_empty(out, ec);
  const bool earlier = fs::exists(out + "/brdf.f", ec) && fs::exists(out + "/tb_brdf_unit.sv", ec);
  if (!empty && !earlier) {
    throw InputError(
        "--out '" + out +
        "' holds other files (not an earlier brdfsim emit): give an empty or new folder");
  }
}

// The sibling folder the IP is built in; removed unless committed.
class Staging {
 public:
  explicit Staging(const std::string& out) : out_(fs::path(out).lexically_normal().string()) {
    if (!out_.empty() && out_.back() == '/') out_.pop_back();
    dir_ = out_ + ".emit-" + std::to_string(::getpid());
    try {
      util::ensure_dir(dir_);
    } catch (const InputError& e) {
      throw InputError("--out '" + out + "' cannot be written: " + e.what());
    }
  }
  ~Staging() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& dir() const { return dir_; }
  void commit() {
    std::error_code ec;
    fs::remove_all(dir_ + "/work", ec);
    fs::remove_all(out_, ec);
    fs::rename(dir_, out_, ec);
    if (ec) throw InputError("--out '" + out_ + "': cannot move the IP there: " + ec.message());
  }

 private:
  std::string out_, dir_;
};

}  // namespace

std::string hierarchy_script(const std::vector<std::string>& files, const arch::Config& a,
                             const std::string& list) {
  std::string chparams;
  for (const auto& [k, v] : a.params) chparams += " -chparam " + k + " " + std::to_string(v);
  return fill_template(
      "emit_hierarchy.ys",
      {{"FILES", space_joined(files)}, {"TOP", a.top}, {"CHPARAMS", chparams}, {"LIST", list}});
}

Result emit_ip(const arch::Config& a, const std::string& out_dir) {
  check_out_dir(out_dir);
  Staging st(out_dir);
  const std::vector<SourceFile> rtl = config_rtl(a);
  const std::set<std::string> used = used_modules(a, rtl, st.dir() + "/work");
  std::vector<SourceFile> ip;  // paths relative to the IP folder, compile order
  std::vector<std::string> rtl_paths;
  std::string list, top_text;
  for (const SourceFile& f : rtl) {
    const std::string mod = module_of(f.text);
    if (!mod.empty() && used.count(mod) == 0) continue;
    ip.push_back({"rtl/" + fs::path(f.path).filename().string(),
                  mod == a.top ? emitted_top(a, f.text) : f.text});
    if (mod == a.top) top_text = ip.back().text;
    rtl_paths.push_back(ip.back().path);
    list += ip.back().path + "\n";
  }
  const std::vector<Vector> vec = make_vectors(a);
  ip.push_back({"brdf.f", list});
  ip.push_back({"waivers.vlt", rtl_waivers().text});
  ip.push_back({kVectorFile, vector_file_text(a, vec)});
  ip.push_back({"tb_brdf_unit.sv", bench_text(a, vec.size(), kVectorFile)});
  ip.push_back({"README.md", readme_text(a, top_text, rtl_paths, vec.size())});
  write_sources(ip, st.dir());
  Result r;
  r.dir = out_dir;
  r.vectors = vec.size();
  r.modules.assign(used.begin(), used.end());
  for (const SourceFile& f : ip) r.files.push_back({f.path, f.text.size()});
  st.commit();
  return r;
}

}  // namespace brdf::sim::emit
