#include "sim/scene/gltf_load.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "sim/scene/obj_check.hpp"

namespace brdf::scene {

namespace {

using json = nlohmann::json;

// Assimp's warnings for one import. Those saying that it dropped faces or vertices of a broken
// file make the file bad: the scene would not be the one its author wrote.
class Warnings : public Assimp::LogStream {
 public:
  void write(const char* message) override { text_ += message; }
  std::string dropped() const {
    for (const char* what : {"out-of-range indices", "not compatible with the"}) {
      const auto at = text_.find(what);
      if (at == std::string::npos) continue;
      const auto from = text_.rfind(':', at), to = text_.find('\n', at);
      return text_.substr(from == std::string::npos ? 0 : from + 2, to - from - 2);
    }
    return "";
  }

 private:
  std::string text_;
};

// The file's JSON (a .glb's first chunk): what Assimp 5.2.5 does not read.
json gltf_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    std::uint32_t len = 0;
    std::memcpy(&len, bytes.data() + 12, 4);  // chunk 0: length, "JSON", data
    bytes = bytes.substr(20, std::min<std::size_t>(len, bytes.size() - 20));
  }
  return json::parse(bytes, nullptr, /*allow_exceptions=*/false);
}

// materials[i].extensions.NAME.key as a number, or `dflt`.
double ext_number(const json& doc, unsigned i, const char* name, const char* key, double dflt) {
  if (!doc.is_object() || !doc.contains("materials") || !doc["materials"].is_array() ||
      i >= doc["materials"].size())
    return dflt;
  const json& m = doc["materials"][i];
  if (!m.is_object() || !m.contains("extensions") || !m["extensions"].contains(name)) return dflt;
  const json& e = m["extensions"][name];
  return e.is_object() && e.contains(key) && e[key].is_number() ? e[key].get<double>() : dflt;
}

Vec3 rgb(const aiColor4D& c) { return {c.r, c.g, c.b}; }

float get_float(const aiMaterial* m, const char* key, unsigned type, unsigned idx, float dflt) {
  float v = dflt;
  m->Get(key, type, idx, v);
  return v;
}

// The textures a material names, listed once each (they are not modelled).
void note_textures(const aiMaterial* am, const std::string& name, std::vector<std::string>* notes) {
  for (int t = aiTextureType_DIFFUSE; t <= AI_TEXTURE_TYPE_MAX; ++t) {
    const auto type = static_cast<aiTextureType>(t);
    if (am->GetTextureCount(type) > 0)
      add_note(notes, "material '" + name + "': " + aiTextureTypeToString(type) +
                          " texture ignored (textures are not modelled)");
  }
}

// One lobe of exponent 2/alpha^2 - 2 from `roughness`, colour `ks`.
void set_lobe(Material* m, double roughness, const Vec3& ks, const std::string& what,
              std::vector<std::string>* notes) {
  m->model = SpecModel::kBlinn;
  m->specular = ks;
  m->ns = gltf_exponent(roughness);
  m->mapping = what + " " + fmt(roughness);
  set_exponent(
      m, m->ns,
      "material '" + m->name + "': " + what + " " + fmt(roughness) + " gives n = 2/alpha^2 - 2 =",
      notes);
}

// The glTF material `i` as the base lobe and (with a clearcoat) the lobe after it.
std::vector<Material> gltf_material(const aiMaterial* am, unsigned i, const json& doc,
                                    std::vector<std::string>* notes) {
  Material m;
  aiString name;
  am->Get(AI_MATKEY_NAME, name);
  m.name = name.length ? name.C_Str() : "material " + std::to_string(i);
  aiColor4D base(1, 1, 1, 1), emissive(0, 0, 0, 1);
  if (am->Get(AI_MATKEY_BASE_COLOR, base) != AI_SUCCESS) am->Get(AI_MATKEY_COLOR_DIFFUSE, base);
  am->Get(AI_MATKEY_COLOR_EMISSIVE, emissive);
  const double metallic = std::clamp(get_float(am, AI_MATKEY_METALLIC_FACTOR, 1.f), 0.f, 1.f);
  const double rough = std::clamp(get_float(am, AI_MATKEY_ROUGHNESS_FACTOR, 1.f), 0.f, 1.f);
  const double spec = ext_number(doc, i, "KHR_materials_specular", "specularFactor", 1.0);
  const Vec3 b = rgb(base);
  m.diffuse = b * (1.0 - metallic);
  m.emission = rgb(emissive) *
               ext_number(doc, i, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
  int shading = 0;
  const bool unlit =
      am->Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Unlit;
  std::vector<std::string> unused;  // an unlit material's exponent is never used: no note
  set_lobe(&m, rough, Vec3{0.04, 0.04, 0.04} * (1.0 - metallic) + b * metallic, "roughness",
           unlit ? &unused : notes);
  if (unlit) {
    m.unlit = true;
    m.emission = b;  // shown as its base colour, whatever the lights
    m.diffuse = {0, 0, 0};
    m.specular_on = false;
    m.reason_off = "unlit (KHR_materials_unlit)";
  } else if (!(spec > 0)) {
    m.specular_on = false;
    m.reason_off = "specular 0 (KHR_materials_specular)";
  }
  note_textures(am, m.name, notes);
  std::vector<Material> out{m};
  const float coat = get_float(am, AI_MATKEY_CLEARCOAT_FACTOR, 0.f);
  if (coat > 0 && m.specular_on) {
    Material c;
    c.name = m.name;
    c.lobe = "clearcoat";
    c.diffuse = {0, 0, 0};
    set_lobe(&c, std::clamp(get_float(am, AI_MATKEY_CLEARCOAT_ROUGHNESS_FACTOR, 0.f), 0.f, 1.f),
             Vec3{0.04, 0.04, 0.04} * std::min(coat, 1.f), "clearcoat roughness", notes);
    out.push_back(c);
  }
  return out;
}

Vec3 point(const aiMatrix4x4& m, const aiVector3D& p) {
  const aiVector3D q = m * p;
  return {q.x, q.y, q.z};
}
Vec3 direction(const aiMatrix4x4& m, const aiVector3D& d) {
  const aiVector3D q = aiMatrix3x3(m) * d;
  return {q.x, q.y, q.z};
}

aiMatrix4x4 world_of(const aiNode* node) {
  aiMatrix4x4 m;
  for (; node != nullptr; node = node->mParent) m = node->mTransformation * m;
  return m;
}

struct Build {
  const aiScene* sc;
  const std::string& path;
  std::vector<std::uint32_t> first_lobe;  // glTF material -> index into ObjMesh::materials
  bool smooth;
  ObjMesh* out;
};

void add_mesh(const Build& b, const aiMesh* mesh, const aiMatrix4x4& world, std::uint32_t mat) {
  aiMatrix3x3 normal_m(world);
  normal_m.Inverse().Transpose();
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const aiVector3D& p = mesh->mVertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument(b.path + ": mesh '" + mesh->mName.C_Str() + "': vertex " +
                                  std::to_string(v) + " is not finite");
  }
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines are not drawn
    Triangle t;
    for (int k = 0; k < 3; ++k) t.p[k] = point(world, mesh->mVertices[face.mIndices[k]]);
    const Vec3 fn = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    if (!(length(fn) > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      Vec3 n = normalize(fn);
      if (b.smooth && mesh->HasNormals()) {
        const aiVector3D q = normal_m * mesh->mNormals[face.mIndices[k]];
        const Vec3 vn{q.x, q.y, q.z};
        if (length(vn) > 0 && std::isfinite(length(vn))) n = normalize(vn);
      }
      t.n[k] = n;
    }
    t.material = mat;
    b.out->triangles.push_back(t);
  }
}

void walk(const Build& b, const aiNode* node, const aiMatrix4x4& parent, int depth) {
  if (depth > 64) throw std::invalid_argument(b.path + ": nodes nested deeper than 64");
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = b.sc->mMeshes[node->mMeshes[k]];
    const std::uint32_t mat = b.first_lobe.empty() ? 0 : b.first_lobe[mesh->mMaterialIndex];
    add_mesh(b, mesh, world, mat);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) walk(b, node->mChildren[c], world, depth + 1);
}

// The file's perspective cameras and punctual lights, placed by their nodes.
void cameras_and_lights(const aiScene* sc, ObjMesh* out) {
  for (unsigned i = 0; i < sc->mNumCameras; ++i) {
    const aiCamera* ac = sc->mCameras[i];
    if (ac->mHorizontalFOV <= 0) {
      add_note(&out->notes, std::string("camera '") + ac->mName.C_Str() +
                                "' ignored (orthographic cameras are not modelled)");
      continue;
    }
    const aiMatrix4x4 w = world_of(sc->mRootNode->FindNode(ac->mName));
    Camera c;
    c.right_handed = true;  // glTF's convention
    // A glTF camera sits at its node's origin; Assimp 5.2.5 also copies the node's translation
    // into mPosition, which would count it twice (checked on scenes/gltf/clearcoat.gltf).
    c.position = point(w, aiVector3D(0, 0, 0));
    c.look_at = c.position + normalize(direction(w, ac->mLookAt));
    c.up = normalize(direction(w, ac->mUp));
    // Assimp 5.2.5 stores glTF's yfov times its aspectRatio in mHorizontalFOV (measured: yfov
    // 36 degrees, aspectRatio 16/9 gives 64 degrees; aspect 0 when the file has none).
    const double yfov = ac->mHorizontalFOV / (ac->mAspect > 0 ? ac->mAspect : 1.0);
    c.fov_y_deg = std::clamp(yfov * 180.0 / M_PI, 1.0, 179.0);
    out->cameras.push_back(c);
  }
  for (unsigned i = 0; i < sc->mNumLights; ++i) {
    const aiLight* al = sc->mLights[i];
    const aiMatrix4x4 w = world_of(sc->mRootNode->FindNode(al->mName));
    Light l;
    l.color = vmin(Vec3{al->mColorDiffuse.r, al->mColorDiffuse.g, al->mColorDiffuse.b},
                   Vec3{100, 100, 100});
    if (al->mType == aiLightSource_DIRECTIONAL) {
      l.type = LightType::kDirectional;
      l.direction = normalize(direction(w, al->mDirection));
    } else {
      l.type = LightType::kPoint;
      l.position = point(w, al->mPosition);
      if (al->mType == aiLightSource_SPOT)
        add_note(&out->notes, "spot light cone ignored (a point light)");
    }
    out->lights.push_back(l);
  }
  if (!out->lights.empty())
    add_note(&out->notes, "glTF lights: colour x intensity, no distance fall-off, at most 100");
}

const aiScene* import(Assimp::Importer& imp, const std::string& path) {
  Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
  auto* warnings = new Warnings;  // owned by the logger from here on
  Assimp::DefaultLogger::get()->attachStream(warnings, Assimp::Logger::Warn);
  const aiScene* sc = imp.ReadFile(
      path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  const std::string dropped = warnings->dropped();
  Assimp::DefaultLogger::kill();
  if (sc == nullptr) throw std::invalid_argument(path + ": " + imp.GetErrorString());
  if (!dropped.empty()) throw std::invalid_argument(path + ": " + dropped);
  return sc;
}

}  // namespace

double gltf_exponent(double roughness) {
  const double alpha = roughness * roughness;
  return alpha > 0 ? 2.0 / (alpha * alpha) - 2.0 : HUGE_VAL;
}

ObjMesh load_gltf(const std::string& path, bool use_materials, bool smooth) {
  if (!std::ifstream(path, std::ios::binary))
    throw std::invalid_argument(path + ": cannot read the glTF file");
  Assimp::Importer imp;
  const aiScene* sc = import(imp, path);
  ObjMesh out;
  Build b{sc, path, {}, smooth, &out};
  if (use_materials) {
    const json doc = gltf_json(path);
    std::vector<bool> used(sc->mNumMaterials, false);  // Assimp adds a default one of its own
    for (unsigned k = 0; k < sc->mNumMeshes; ++k) used[sc->mMeshes[k]->mMaterialIndex] = true;
    for (unsigned i = 0; i < sc->mNumMaterials; ++i) {
      b.first_lobe.push_back(static_cast<std::uint32_t>(out.materials.size()));
      if (!used[i]) continue;
      std::vector<Material> lobes = gltf_material(sc->mMaterials[i], i, doc, &out.notes);
      if (lobes.size() > 1) lobes[0].coat = static_cast<int>(out.materials.size() + 1);
      out.materials.insert(out.materials.end(), lobes.begin(), lobes.end());
    }
  }
  if (out.materials.empty()) out.materials.push_back(default_obj_material());
  if (sc->mRootNode != nullptr) walk(b, sc->mRootNode, aiMatrix4x4(), 0);
  if (out.triangles.empty()) throw std::invalid_argument(path + ": no triangles to draw");
  cameras_and_lights(sc, &out);
  return out;
}

}  // namespace brdf::scene
