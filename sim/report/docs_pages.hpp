// `brdfsim docs`: the pages of docs/ that state measurements (docs/results-*.md and the topic
// pages that quote them) written from committed templates (docs/templates/*.md but its
// README.md) and the JSON reports of the commands (docs/data/). A template is
// markdown with three directives, so that no number in a page is typed by hand:
//   {{table NAME}}              on a line of its own: a table of docs_tables.cpp, stamped with
//                               the commit and machine of the JSON it was built from;
//   {{figure FILE CAPTION}}     on a line of its own: an image of the data folder (must exist);
//   {{value FILE POINTER FMT}}  anywhere: one number of a JSON file (RFC 6901 pointer), printed
//                               by FMT: a printf conversion (%.4f, %d, %s, ...), `commas` (an
//                               integer with thousands separators), `pct:D` (x100, D decimals)
//                               `pctg:S` (x100, S significant digits) or `lsb:S` (x2^15:
//                               output LSBs of Q1.15, S significant digits).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace brdf::sim::docs {

/// The JSON files of a data folder, each parsed once. Missing or unparsable files throw
/// InputError naming the path (brdfsim exits 2).
class Data {
 public:
  explicit Data(std::string dir);
  const std::string& dir() const { return dir_; }
  const nlohmann::json& get(const std::string& file);
  /// The .json files of sub-folder `sub`, sorted by name (relative paths: "sweep/paper.json").
  std::vector<std::string> list(const std::string& sub) const;
  bool has(const std::string& file) const;

 private:
  std::string dir_;
  std::map<std::string, nlohmann::json> files_;
};

/// A page as written: its text and, per line, what wrote it ("table accuracy", "prose", ...).
/// The template of the repository's README, written one folder above the pages.
inline constexpr const char* kFrontPage = "front-page.md";

struct Page {
  std::string name;  ///< the path from the pages' folder: results-accuracy.md, ../README.md
  std::string text;
  std::vector<std::string> origin;  ///< one entry per line of `text`
};

/// Expands template `tmpl` (named `name`, for messages); `data_link` is the data folder as the
/// page links to it (figures); `sources`, what the header names as its sources (default:
/// templates/NAME and data/). Throws InputError for an unknown directive, table or file.
Page render(const std::string& name, const std::string& tmpl, Data& data,
            const std::string& data_link, const std::string& sources = "");

/// The first line where `written` (a page as found on disk) differs from `want`.
struct Difference {
  int line = 0;  ///< 1-based
  std::string origin, have, want;
};
std::optional<Difference> first_difference(const Page& want, const std::string& written);

/// The folders of one run: templates in, JSON in, pages out.
struct Options {
  std::string data = "docs/data";
  std::string out = "docs";
  std::string templates;  ///< default: OUT/templates
};

/// Every page of the templates folder (*.md but README.md), rendered, front-page.md as the
/// repository's README (OUT/../README.md); throws InputError for a missing folder, no template,
/// or bad data. Nothing is written.
std::vector<Page> render_all(const Options& o);

/// Writes every page (each atomically, after all of them rendered). Returns the paths written.
std::vector<std::string> write_all(const Options& o);

/// Compares every page on disk with its rendering: empty when all agree, else one message
/// naming the page, its table (or prose) and the first differing line, for each page that differs.
std::vector<std::string> check_all(const Options& o);

}  // namespace brdf::sim::docs
