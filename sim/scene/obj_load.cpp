#include "sim/scene/obj_load.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/scene/gltf_load.hpp"
#include "sim/scene/obj_check.hpp"

namespace brdf::scene {

namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

Vec3 clamp01(const Vec3& c, const std::string& what, std::vector<std::string>* notes) {
  const Vec3 r{std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
  if (r.x != c.x || r.y != c.y || r.z != c.z) add_note(notes, what + " clamped to [0, 1]");
  return r;
}

// Serves the MTL files the line check read to tinyobjloader: the first `mtllib` loads them all
// (tinyobjloader itself stops at the first file of a line it can read).
class PreReadMtl : public tinyobj::MaterialReader {
 public:
  explicit PreReadMtl(const std::vector<std::string>& texts) : texts_(texts) {}
  bool operator()(const std::string&, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override {
    for (const std::string& t : texts_) {
      std::istringstream in(t);
      tinyobj::LoadMtl(names, materials, &in, warn, err);
    }
    texts_.clear();
    return true;
  }

 private:
  std::vector<std::string> texts_;
};

// The OBJ's MTL files, read through `mtl` and line-checked; their `illum` lines in `scan`.
std::vector<std::string> read_mtls(const std::string& path, const ObjScan& obj, const FileText& mtl,
                                   MtlScan* scan, std::vector<std::string>* notes) {
  std::vector<std::string> texts;
  for (const auto& lib : obj.mtllibs) {
    const std::string mtl_path = dir_of(path) + lib.name;
    try {
      texts.push_back(mtl(mtl_path));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ":" + std::to_string(lib.line) + ": mtllib '" + lib.name +
                                  "': " + e.what());
    }
    check_mtl_text(mtl_path, texts.back(), scan, notes);
  }
  return texts;
}

// Corner k of a face as a position and (when the file gives one and smooth) a normal.
struct Corner {
  Vec3 p, n;
  bool has_n = false;
};

Corner corner(const tinyobj::attrib_t& a, const tinyobj::index_t& ix, bool smooth) {
  Corner c;
  const auto v = static_cast<std::size_t>(ix.vertex_index);
  c.p = {a.vertices[3 * v], a.vertices[3 * v + 1], a.vertices[3 * v + 2]};
  if (smooth && ix.normal_index >= 0) {
    const auto k = static_cast<std::size_t>(ix.normal_index);
    c.n = {a.normals[3 * k], a.normals[3 * k + 1], a.normals[3 * k + 2]};
    c.has_n = length(c.n) > 0;
    if (c.has_n) c.n = normalize(c.n);
  }
  return c;
}

// Appends the triangle of three corners unless it is degenerate (it could never be hit).
void add_triangle(const Corner (&c)[3], std::uint32_t material, std::vector<Triangle>* out) {
  Triangle t;
  for (int k = 0; k < 3; ++k) t.p[k] = c[k].p;
  const Vec3 fn = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
  if (!(length(fn) > 0)) return;
  for (int k = 0; k < 3; ++k) t.n[k] = c[k].has_n ? c[k].n : normalize(fn);
  t.material = material;
  out->push_back(t);
}

}  // namespace

Material default_obj_material() {
  Material m;
  m.name = "(default)";
  m.diffuse = {0.7, 0.7, 0.7};
  m.specular = {0.5, 0.5, 0.5};
  m.n = 32;
  m.ns = 32;
  m.illum = 2;
  m.model = SpecModel::kBlinn;
  return m;
}

void set_exponent(Material* m, double x, const std::string& what, std::vector<std::string>* notes) {
  if (!(x >= 1)) {  // NaN cannot reach here from a file; below 1 includes it anyway
    m->n = 1;
    m->ns_clamp = -1;
    add_note(notes, what + " " + fmt(x) + " below 1, n = 1");
  } else if (x > 1000) {
    m->n = 1000;
    m->ns_clamp = 1;
    add_note(notes, what + " " + fmt(x) + " above 1000, n = 1000");
  } else {
    m->n = static_cast<int>(std::lround(x));
  }
}

Material mtl_material(const std::string& name, const Vec3& kd, const Vec3& ks, double ns, int illum,
                      std::vector<std::string>* notes) {
  Material m;
  m.name = name;
  m.model = SpecModel::kBlinn;  // the spec's highlight term Ks (N.H)^Ns
  m.diffuse = clamp01(kd, "material '" + name + "': Kd", notes);
  m.specular = clamp01(ks, "material '" + name + "': Ks", notes);
  m.ns = ns;
  const bool ks_zero = !(std::max({m.specular.x, m.specular.y, m.specular.z}) > 0);
  m.illum = illum >= 0 ? illum : (ks_zero ? 0 : 2);  // no illum line: Ks > 0 counts as illum 2
  set_exponent(&m, ns, "material '" + name + "': Ns", notes);
  if (ks_zero) {
    m.specular_on = false;
    m.reason_off = "Ks = 0";
  } else if (m.illum == 0 || m.illum == 1 || m.illum == 10) {
    m.specular_on = false;
    m.reason_off = "illum " + std::to_string(m.illum) + " has no highlight";
  } else if (m.illum > 2) {
    add_note(notes, "material '" + name + "': illum " + std::to_string(m.illum) +
                        ": only its highlight Ks (N.H)^Ns is modelled");
  }
  return m;
}

ObjMesh parse_obj(const std::string& path, const std::string& text, const FileText& mtl,
                  bool use_mtl, bool smooth) {
  ObjMesh out;
  ObjScan scan;
  check_obj_text(path, text, &scan, &out.notes);
  if (scan.triangles == 0) throw std::invalid_argument(path + ": empty mesh (no 'f' lines)");
  MtlScan has_illum;
  PreReadMtl reader(use_mtl ? read_mtls(path, scan, mtl, &has_illum, &out.notes)
                            : std::vector<std::string>());
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> mats;
  std::string warn, err;
  std::istringstream in(text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &mats, &warn, &err, &in, use_mtl ? &reader : nullptr))
    throw std::invalid_argument(path + ": " + err.substr(0, err.find('\n')));
  for (const auto& m : mats) {
    const auto it = has_illum.find(m.name);
    const int illum = it != has_illum.end() && it->second ? m.illum : -1;
    out.materials.push_back(mtl_material(m.name, {m.diffuse[0], m.diffuse[1], m.diffuse[2]},
                                         {m.specular[0], m.specular[1], m.specular[2]}, m.shininess,
                                         illum, &out.notes));
    // Ke: its faces are an area light (emitters.hpp); any brightness, never negative.
    const Vec3 ke{m.emission[0], m.emission[1], m.emission[2]};
    out.materials.back().emission = vmax(ke, Vec3{0, 0, 0});
    if (!(ke.x >= 0 && ke.y >= 0 && ke.z >= 0))
      add_note(&out.notes, "material '" + m.name + "': negative Ke clamped to 0");
  }
  // tinyobjloader warns "material [ 'NAME' ] not found in .mtl" for such a usemtl.
  for (std::size_t at = 0; (at = warn.find("material [ '", at)) != std::string::npos;) {
    const std::size_t from = at + 12, to = warn.find("' ]", from);
    if (to == std::string::npos) break;
    add_note(&out.notes, path + ": usemtl '" + warn.substr(from, to - from) +
                             "' is in no MTL file: its faces use (default)");
    at = to;
  }
  std::uint32_t fallback = 0;  // index of the default material once added
  for (const auto& shape : shapes) {
    std::size_t off = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t nv = shape.mesh.num_face_vertices[f];
      const int id = use_mtl ? shape.mesh.material_ids[f] : -1;
      if ((id < 0 || id >= static_cast<int>(mats.size())) && fallback == 0) {
        out.materials.push_back(default_obj_material());
        fallback = static_cast<std::uint32_t>(out.materials.size());
      }
      const auto material = id >= 0 && id < static_cast<int>(mats.size())
                                ? static_cast<std::uint32_t>(id)
                                : fallback - 1;
      for (std::size_t k = 1; k + 1 < nv; ++k) {  // a fan, should tinyobjloader keep a polygon
        const Corner c[3] = {corner(attrib, shape.mesh.indices[off], smooth),
                             corner(attrib, shape.mesh.indices[off + k], smooth),
                             corner(attrib, shape.mesh.indices[off + k + 1], smooth)};
        add_triangle(c, material, &out.triangles);
      }
      off += nv;
    }
  }
  if (out.triangles.empty()) throw std::invalid_argument(path + ": every face is degenerate");
  return out;
}

ObjMesh load_obj(const std::string& path, bool use_mtl, bool smooth) {
  const auto read = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::invalid_argument("cannot read '" + p + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw std::invalid_argument(path + ": cannot read the OBJ file");
  return parse_obj(path, read(path), read, use_mtl, smooth);
}

bool is_gltf(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = path.substr(dot == std::string::npos ? path.size() : dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".gltf" || ext == ".glb";
}

ObjMesh load_model(const std::string& path, bool use_materials, bool smooth) {
  return is_gltf(path) ? load_gltf(path, use_materials, smooth)
                       : load_obj(path, use_materials, smooth);
}

}  // namespace brdf::scene
