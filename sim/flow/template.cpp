#include "sim/flow/template.hpp"

#include <map>
#include <set>
#include <stdexcept>

#include "sim/flow/templates.hpp"
#include "sim/util/fs.hpp"

namespace brdf::sim {
namespace {

bool field_char(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// The end of the @NAME@ starting at `at` (one past its closing @), or npos: NAME is an upper-case
// letter and then upper-case letters, digits or '_', so SystemVerilog's `@(posedge clk)` is text.
std::size_t field_end(const std::string& t, std::size_t at) {
  if (at + 1 >= t.size() || t[at + 1] < 'A' || t[at + 1] > 'Z') return std::string::npos;
  std::size_t k = at + 1;
  while (k < t.size() && field_char(t[k])) ++k;
  return k < t.size() && t[k] == '@' ? k + 1 : std::string::npos;
}

}  // namespace

const std::string& template_text(const std::string& name) {
  static const std::map<std::string, std::string> texts = [] {
    std::map<std::string, std::string> m;
    for (const EmbeddedTemplate& e : embedded_templates()) {
      std::string t = e.text;
      const std::string n = e.name;
      if (n.size() > 3 && n.compare(n.size() - 3, 3, ".ys") == 0 && !t.empty() && t.back() == '\n')
        t.pop_back();
      m.emplace(n, std::move(t));
    }
    return m;
  }();
  const auto it = texts.find(name);
  if (it == texts.end())
    throw std::logic_error("no flow template '" + name + "' in sim/flow/templates");
  return it->second;
}

std::string fill(const std::string& text, const Fields& fields) {
  std::map<std::string, std::string> value;
  for (const auto& [k, v] : fields) {
    if (!value.emplace(k, v).second)
      throw std::logic_error("template field @" + k + "@ given twice");
  }
  std::set<std::string> used;
  std::string out;
  std::size_t from = 0;
  for (std::size_t at = text.find('@'); at != std::string::npos; at = text.find('@', at + 1)) {
    const std::size_t end = field_end(text, at);
    if (end == std::string::npos) continue;
    const std::string key = text.substr(at + 1, end - at - 2);
    const auto it = value.find(key);
    if (it == value.end()) throw std::logic_error("template field @" + key + "@ has no value");
    out += text.substr(from, at - from) + it->second;
    used.insert(key);
    from = end;
    at = end - 1;
  }
  for (const auto& [k, v] : fields) {
    if (used.count(k) == 0)
      throw std::logic_error("template field @" + k + "@ is not in the template");
  }
  return out + text.substr(from);
}

std::string fill_template(const std::string& name, const Fields& fields) {
  try {
    return fill(template_text(name), fields);
  } catch (const std::logic_error& e) {
    throw std::logic_error("sim/flow/templates/" + name + ": " + e.what());
  }
}

std::string space_joined(const std::vector<std::string>& files) {
  std::string list;
  for (const std::string& f : files) list += (list.empty() ? "" : " ") + f;
  return list;
}

Fields rtl_fields(const std::vector<std::string>& files, const arch::Config& a) {
  std::string sets;
  for (const auto& [k, v] : a.params) sets += " -set " + k + " " + std::to_string(v);
  return {{"FILES", space_joined(files)}, {"SETS", sets}, {"TOP", a.top}};
}

std::string abc_script_option(const arch::Config& a, bool sized) {
  if (a.family_id != arch::Family::kCorrect) return "";
  const std::string map =
      "+strash;&get,-n;&fraig,-x,-C,1000;&put;scorr;dc2;dretime;strash;&get,-n;&dch,-f;&nf,{D};&"
      "put";
  return " -script " + map + (sized ? ";buffer;upsize,{D};dnsize,{D};stime,-p" : "");
}

std::string write_script(const std::string& path, const std::string& text) {
  util::write_file_atomic(path, !text.empty() && text.back() == '\n' ? text : text + "\n");
  return path;
}

}  // namespace brdf::sim
