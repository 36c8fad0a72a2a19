// The line check that runs before tinyobjloader (see obj_load.hpp for why): every statement
// tinyobjloader reads is checked for its number of values, their syntax and, for faces, that each
// index refers to a vertex, texture coordinate or normal defined above it. The first bad line
// throws std::invalid_argument "PATH:LINE: ...". Statements the unit does not model are noted.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace brdf::scene {

/// What check_obj_text found besides errors.
struct ObjScan {
  struct Lib {
    std::string name;  ///< as written after `mtllib`
    int line;
  };
  std::vector<Lib> mtllibs;
  std::size_t triangles = 0;  ///< after fanning polygons
};

/// Per `newmtl` name: whether its block has an `illum` line (tinyobjloader's default illum is 0,
/// and the MTL rules count a missing line with Ks > 0 as illum 2).
using MtlScan = std::map<std::string, bool>;

void check_obj_text(const std::string& path, const std::string& text, ObjScan* scan,
                    std::vector<std::string>* notes);
void check_mtl_text(const std::string& path, const std::string& text, MtlScan* scan,
                    std::vector<std::string>* notes);

/// Appends `note` unless it is there already (each ignored feature is listed once).
void add_note(std::vector<std::string>* notes, const std::string& note);

/// `x` as the scene readers' notes and errors print it (an ostream's default, 6 digits).
std::string fmt(double x);

}  // namespace brdf::scene
