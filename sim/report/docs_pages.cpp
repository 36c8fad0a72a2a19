#include "sim/report/docs_pages.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "sim/report/docs_tables.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"

namespace brdf::sim::docs {
namespace fs = std::filesystem;

Data::Data(std::string dir) : dir_(std::move(dir)) {
  if (!fs::is_directory(dir_)) throw InputError("--data: '" + dir_ + "' is not a directory");
}

bool Data::has(const std::string& file) const { return fs::is_regular_file(dir_ + "/" + file); }

const nlohmann::json& Data::get(const std::string& file) {
  auto it = files_.find(file);
  if (it != files_.end()) return it->second;
  const std::string path = dir_ + "/" + file;
  if (!has(file))
    throw InputError("missing data file '" + path + "' (scripts/refresh-docs-data writes it)");
  try {
    return files_[file] = nlohmann::json::parse(util::read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("'" + path + "' is not valid JSON: " + e.what());
  }
}

std::vector<std::string> Data::list(const std::string& sub) const {
  std::vector<std::string> out;
  const fs::path d = fs::path(dir_) / sub;
  if (!fs::is_directory(d)) throw InputError("missing data folder '" + d.string() + "'");
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().extension() == ".json") out.push_back(sub + "/" + e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InputError("data folder '" + d.string() + "' holds no .json file");
  return out;
}

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

// Appends `text` (lines ending in '\n') to the page, each line marked with `origin`.
void emit(Page& p, const std::string& text, const std::string& origin) {
  p.text += text;
  p.origin.insert(p.origin.end(), std::count(text.begin(), text.end(), '\n'), origin);
}

// The field at `pointer` (RFC 6901), where a segment `arch=NAME` picks the element of a list
// whose "arch" is NAME (a trade-off row by its configuration, not by its place); null if none.
const nlohmann::json* field(const nlohmann::json& j, const std::string& pointer) {
  const std::size_t sel = pointer.find("/arch=");
  if (sel == std::string::npos) {
    const nlohmann::json::json_pointer ptr(pointer);
    return j.contains(ptr) ? &j.at(ptr) : nullptr;
  }
  const nlohmann::json* list = field(j, pointer.substr(0, sel));
  if (list == nullptr || !list->is_array()) return nullptr;
  const std::size_t end = std::min(pointer.find('/', sel + 1), pointer.size());
  const std::string name = pointer.substr(sel + 6, end - sel - 6);
  for (const nlohmann::json& e : *list) {
    if (e.is_object() && e.value("arch", "") == name) return field(e, pointer.substr(end));
  }
  return nullptr;
}

// One {{value FILE POINTER FMT}}.
std::string value(const std::vector<std::string>& w, Data& data) {
  if (w.size() != 4) throw InputError("{{value}} takes FILE POINTER FORMAT");
  const nlohmann::json* f = field(data.get(w[1]), w[2]);
  if (f == nullptr) throw InputError("'" + data.dir() + "/" + w[1] + "' has no field " + w[2]);
  return format_value(*f, w[3]);
}

// A line with its {{value}} directives replaced; the origin names the first value's field.
std::string expand_values(const std::string& line, Data& data, std::string& origin) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t open; (open = line.find("{{", at)) != std::string::npos;) {
    const std::size_t close = line.find("}}", open);
    if (close == std::string::npos) throw InputError("unclosed '{{'");
    const std::vector<std::string> w = words(line.substr(open + 2, close - open - 2));
    if (w.empty() || w[0] != "value") {
      throw InputError("'{{" + line.substr(open + 2, close - open - 2) +
                       "}}': only {{value}} may stand inside a line");
    }
    if (origin == "prose") origin = "value " + w[1] + " " + w[2];
    out += line.substr(at, open - at) + value(w, data);
    at = close + 2;
  }
  return out + line.substr(at);
}

void directive_line(Page& p, const std::vector<std::string>& w, Data& data,
                    const std::string& data_link) {
  if (w[0] == "table" && w.size() == 2) {
    const Table t = build_table(w[1], data);
    emit(p, stamp(t.sources, data) + "\n" + t.markdown, "table " + w[1]);
  } else if (w[0] == "figure" && w.size() >= 3) {
    if (!data.has(w[1])) throw InputError("missing figure '" + data.dir() + "/" + w[1] + "'");
    std::string caption = w[2];
    for (std::size_t k = 3; k < w.size(); ++k) caption += " " + w[k];
    emit(p, "![" + caption + "](" + data_link + "/" + w[1] + ")\n", "figure " + w[1]);
  } else {
    throw InputError("bad directive '{{" + w[0] +
                     "...}}': {{table NAME}} or {{figure FILE CAPTION}}");
  }
}

}  // namespace

Page render(const std::string& name, const std::string& tmpl, Data& data,
            const std::string& data_link, const std::string& sources) {
  Page p{name, "", {}};
  emit(p,
       "<!-- Written by `brdfsim docs` from " +
           (sources.empty() ? "templates/" + name + " and the JSON of data/" : sources) +
           ": edit those, not this page. -->\n",
       "header");
  std::istringstream in(tmpl);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    try {
      const bool whole = line.rfind("{{", 0) == 0 && line.size() > 4 &&
                         line.compare(line.size() - 2, 2, "}}") == 0 &&
                         line.find("{{", 2) == std::string::npos;
      const std::vector<std::string> w =
          whole ? words(line.substr(2, line.size() - 4)) : std::vector<std::string>{};
      if (whole && !w.empty() && w[0] != "value") {
        directive_line(p, w, data, data_link);
      } else {
        std::string origin = "prose";
        const std::string text = expand_values(line, data, origin) + "\n";
        emit(p, text, origin);
      }
    } catch (const InputError& e) {
      throw InputError("template " + name + " line " + std::to_string(number) + ": " + e.what());
    }
  }
  return p;
}

std::optional<Difference> first_difference(const Page& want, const std::string& written) {
  std::istringstream a(written), b(want.text);
  std::string have_line, want_line;
  for (int line = 1;; ++line) {
    const bool more_have = static_cast<bool>(std::getline(a, have_line));
    const bool more_want = static_cast<bool>(std::getline(b, want_line));
    if (!more_have && !more_want) return std::nullopt;
    if (more_have && more_want && have_line == want_line) continue;
    const std::size_t k = static_cast<std::size_t>(line - 1);
    return Difference{line, k < want.origin.size() ? want.origin[k] : "the end of the page",
                      more_have ? have_line : "(end of page)",
                      more_want ? want_line : "(end of page)"};
  }
}

namespace {

std::string templates_dir(const Options& o) {
  return o.templates.empty() ? o.out + "/templates" : o.templates;
}

// The path of `to` as seen from folder `from`.
std::string relative_link(const std::string& from, const std::string& to) {
  return fs::relative(fs::absolute(to), fs::absolute(from)).generic_string();
}

std::string page_path(const Options& o, const Page& p) {
  return (fs::path(o.out) / p.name).lexically_normal().generic_string();
}

}  // namespace

std::vector<Page> render_all(const Options& o) {
  if (!fs::is_directory(o.out)) throw InputError("--out: '" + o.out + "' is not a directory");
  const std::string tdir = templates_dir(o);
  if (!fs::is_directory(tdir))
    throw InputError("templates folder '" + tdir + "' is not a directory");
  std::vector<std::string> names;
  // Every page of the folder but its README (which describes the folder itself); the front
  // page is the repository's README, one folder above OUT.
  for (const auto& e : fs::directory_iterator(tdir)) {
    const std::string n = e.path().filename().string();
    if (n != "README.md" && n != kFrontPage && e.path().extension() == ".md") names.push_back(n);
  }
  if (names.empty()) throw InputError("templates folder '" + tdir + "' holds no page (*.md)");
  std::sort(names.begin(), names.end());
  Data data(o.data);
  std::vector<Page> pages;
  for (const std::string& n : names)
    pages.push_back(render(n, util::read_file(tdir + "/" + n), data, relative_link(o.out, o.data)));
  const std::string front = tdir + "/" + kFrontPage;
  if (util::exists(front)) {
    const std::string top = (fs::path(o.out) / "..").lexically_normal().string();
    Page p =
        render(kFrontPage, util::read_file(front), data, relative_link(top, o.data),
               relative_link(top, front) + " and the JSON of " + relative_link(top, o.data) + "/");
    p.name = "../README.md";
    pages.push_back(std::move(p));
  }
  return pages;
}

std::vector<std::string> write_all(const Options& o) {
  std::vector<std::string> written;
  for (const Page& p : render_all(o)) {
    written.push_back(page_path(o, p));
    util::write_file_atomic(written.back(), p.text);
  }
  return written;
}

std::vector<std::string> check_all(const Options& o) {
  std::vector<std::string> problems;
  for (const Page& p : render_all(o)) {
    const std::string path = page_path(o, p);
    if (!util::exists(path)) {
      problems.push_back(path + ": missing (run `brdfsim docs` to write it)");
      continue;
    }
    if (const auto d = first_difference(p, util::read_file(path))) {
      problems.push_back(path + ": " + d->origin + " disagrees with its data at line " +
                         std::to_string(d->line) + "\n  page: " + d->have + "\n  data: " + d->want);
    }
  }
  return problems;
}

}  // namespace brdf::sim::docs
