#include "sim/scene/obj_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "sim/scene/scene_parse.hpp"

namespace brdf::scene {

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void add_note(std::vector<std::string>* notes, const std::string& note) {
  if (std::find(notes->begin(), notes->end(), note) == notes->end()) notes->push_back(note);
}

namespace {

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// One line of an OBJ or MTL file: its keyword, its whitespace-separated values and the rest of
// the line after the keyword (names may contain spaces).
struct Line {
  std::string where;  // "PATH:LINE"
  int number_of_line = 0;
  std::string keyword;
  std::vector<std::string> values;
  std::string rest;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(where + ": " + what);
  }
  void need_values(std::size_t lo, std::size_t hi) const {
    if (values.size() >= lo && values.size() <= hi) return;
    const std::string want =
        lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
    fail("'" + keyword + "' needs " + want + " numbers, got " + std::to_string(values.size()));
  }
  double number(std::size_t k) const {
    const std::string& tok = values[k];
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0' || !std::isfinite(x) || std::fabs(x) > 1e9)
      fail("bad number '" + tok + "' in '" + keyword + "'");
    return x;
  }
  void numbers() const {
    for (std::size_t k = 0; k < values.size(); ++k) number(k);
  }
};

// Calls `fn` for every non-empty, non-comment line of `text`.
template <typename Fn>
void for_each_line(const std::string& path, const std::string& text, Fn fn) {
  std::istringstream in(text);
  std::string raw;
  int n = 0;
  while (std::getline(in, raw)) {
    ++n;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::istringstream ls(raw);
    Line line;
    if (!(ls >> line.keyword) || line.keyword[0] == '#') continue;
    line.where = path + ":" + std::to_string(n);
    line.number_of_line = n;
    std::getline(ls, line.rest);
    line.rest.erase(0, line.rest.find_first_not_of(" \t"));
    line.rest.erase(line.rest.find_last_not_of(" \t") + 1);
    std::istringstream vs(line.rest.substr(0, line.rest.find('#')));
    for (std::string tok; vs >> tok;) line.values.push_back(tok);
    fn(line);
  }
}

// One index of a face corner: 1-based, or negative (counted back from the last defined); 0 and
// anything past what is defined so far are errors.
void check_index(const Line& l, const std::string& tok, std::size_t defined, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(tok.c_str(), &end, 10);
  if (tok.empty() || *end != '\0') l.fail("bad " + std::string(what) + " index '" + tok + "'");
  const long n = static_cast<long>(defined);
  const long idx = v > 0 ? v - 1 : n + v;
  if (v == 0 || idx < 0 || idx >= n) {
    l.fail(std::string(what) + " index " + tok + " out of range (" + std::to_string(defined) +
           " defined so far)");
  }
}

struct Counts {
  std::size_t v = 0, vt = 0, vn = 0;
};

void check_face(const Line& l, const Counts& c, ObjScan* scan) {
  if (l.values.size() < 3)
    l.fail("a face needs at least 3 vertices, got " + std::to_string(l.values.size()));
  for (const std::string& corner : l.values) {
    const auto s1 = corner.find('/');
    check_index(l, corner.substr(0, s1), c.v, "vertex");
    if (s1 == std::string::npos) continue;
    const auto s2 = corner.find('/', s1 + 1);
    const std::string vt = corner.substr(s1 + 1, s2 == std::string::npos ? s2 : s2 - s1 - 1);
    if (!vt.empty()) check_index(l, vt, c.vt, "texture coordinate");
    if (s2 != std::string::npos) check_index(l, corner.substr(s2 + 1), c.vn, "normal");
  }
  scan->triangles += l.values.size() - 2;
  if (scan->triangles > kMaxTriangles)
    l.fail("more than " + std::to_string(kMaxTriangles) + " triangles");
}

}  // namespace

void check_obj_text(const std::string& path, const std::string& text, ObjScan* scan,
                    std::vector<std::string>* notes) {
  Counts c;
  const std::string file = base_name(path);
  for_each_line(path, text, [&](const Line& l) {
    const std::string& k = l.keyword;
    if (k == "v") {
      l.need_values(3, 7);  // x y z, optionally w or a vertex colour
      l.numbers();
      ++c.v;
    } else if (k == "vn") {
      l.need_values(3, 3);
      l.numbers();
      ++c.vn;
    } else if (k == "vt") {
      l.need_values(1, 3);
      l.numbers();
      ++c.vt;
      add_note(notes, file + ": vt ignored (texture coordinates: textures are not modelled)");
    } else if (k == "f") {
      check_face(l, c, scan);
    } else if (k == "mtllib") {
      if (l.values.empty()) l.fail("'mtllib' names no file");
      for (const auto& name : l.values) scan->mtllibs.push_back({name, l.number_of_line});
    } else if (k != "g" && k != "o" && k != "s" && k != "usemtl") {
      add_note(notes, file + ": '" + k + "' ignored (only v, vn, f and materials are drawn)");
    }
  });
}

namespace {

// What an MTL keyword the unit does not model is, for the note.
const char* ignored_what(const std::string& k) {
  if (k.rfind("map_", 0) == 0 || k == "bump" || k == "disp" || k == "decal" || k == "norm")
    return "texture";
  if (k == "refl") return "reflection";
  if (k == "Ni" || k == "Tf") return "refraction";
  if (k == "d" || k == "Tr") return "dissolve";
  if (k == "Ka") return "ambient colour: the scene's ambient light times Kd is used";
  return "not modelled";
}

}  // namespace

void check_mtl_text(const std::string& path, const std::string& text, MtlScan* scan,
                    std::vector<std::string>* notes) {
  const std::string file = base_name(path);
  std::string current;
  bool in_material = false;
  for_each_line(path, text, [&](const Line& l) {
    const std::string& k = l.keyword;
    if (k == "newmtl") {
      current = l.rest;
      in_material = true;
      (*scan)[current] = false;
      return;
    }
    if (!in_material) l.fail("'" + k + "' before any newmtl");
    if (k == "Kd" || k == "Ks" || k == "Ka" || k == "Ke" || k == "Tf") {
      if (!l.values.empty() && (l.values[0] == "spectral" || l.values[0] == "xyz"))
        l.fail("'" + k + " " + l.values[0] + "' colours are not supported (use r g b)");
      if (l.values.size() != 1) l.need_values(3, 3);
      l.numbers();
    } else if (k == "Ns" || k == "Ni" || k == "Tr" || k == "sharpness" || k == "d") {
      Line v = l;
      if (k == "d" && !v.values.empty() && v.values[0] == "-halo") v.values.erase(v.values.begin());
      v.need_values(1, 1);
      v.numbers();
    } else if (k == "illum") {
      l.need_values(1, 1);
      char* end = nullptr;
      const long x = std::strtol(l.values[0].c_str(), &end, 10);
      if (*end != '\0' || x < 0 || x > 10)
        l.fail("illum expects an integer 0..10, got '" + l.values[0] + "'");
      (*scan)[current] = true;
    }
    if (k != "Kd" && k != "Ks" && k != "Ns" && k != "illum" && k != "Ke")
      add_note(notes, file + ": " + k + " ignored (" + ignored_what(k) + ")");
  });
}

}  // namespace brdf::scene
