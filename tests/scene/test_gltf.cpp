// The file decides: emitters (Ke, glTF emissive) light the scene from stratified samples, the
// camera rule looks into a Cornell box from its open side, and glTF materials map to lobes by
// the documented rule (clearcoat a second lobe; specular 0 and unlit send nothing); broken glTF
// files nobody here wrote (Debian's assimp-testmodels) fail naming the file and the problem.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "sim/scene/emitters.hpp"
#include "sim/scene/gltf_load.hpp"
#include "sim/scene/render.hpp"
#include "sim/scene/scene_args.hpp"
#include "sim/scene/scene_setup.hpp"

using namespace brdf;
using namespace brdf::scene;

namespace {

const std::string kScenes = BRDF_SCENES_DIR;
const std::string kGltf2 = BRDF_ASSIMP_GLTF2_DIR;

// A file as `brdfsim scene FILE --size WxH` loads it, with `samples` light samples.
Scene file_scene(const std::string& path, int w, int h, int samples = 16) {
  Scene s = model_scene(path);
  s.width = w;
  s.height = h;
  finish_scene(s, samples, nullptr);
  return s;
}

RenderOptions engine(Engine e) {
  RenderOptions o;
  o.engine = e;
  return o;
}

const Material& named(const Scene& s, const std::string& name, const std::string& lobe) {
  for (const Material& m : s.materials) {
    if (m.name == name && m.lobe == lobe) return m;
  }
  FAIL("no material " << name << " lobe " << lobe);
  return s.materials[0];
}

}  // namespace

TEST_CASE("emitters: stratified samples on the lamp, their colours add up to its Ke",
          "[scene][emitter]") {
  const Scene s = file_scene(kScenes + "/obj/cornell.obj", 64, 36, 16);
  CHECK(s.light_source == "emitters (1 x 16 samples)");
  REQUIRE(s.lights.size() == 16);
  Vec3 sum;
  std::set<std::pair<double, double>> at;
  for (const Light& l : s.lights) {
    CHECK(l.emitter >= 0);
    CHECK(l.type == LightType::kPoint);
    // cornell.obj's lamp: the square |x|, |z| <= 0.25 at y = 1.99.
    CHECK(l.position.y == Approx(1.99));
    CHECK(std::fabs(l.position.x) <= 0.25);
    CHECK(std::fabs(l.position.z) <= 0.25);
    at.insert({l.position.x, l.position.z});
    sum += l.color;
  }
  CHECK(at.size() == 16);  // no two samples at the same point
  CHECK(sum.x == Approx(1.2));
  CHECK(sum.y == Approx(1.1));
  CHECK(sum.z == Approx(0.9));
  // Each quarter of the lamp gets its share: the set is stratified, not clumped.
  int quarter[4] = {0, 0, 0, 0};
  for (const Light& l : s.lights) ++quarter[(l.position.x > 0) + 2 * (l.position.z > 0)];
  for (int q : quarter) CHECK(q >= 2);
  CHECK(emitter_lights(s, 5).size() == 5);
}

TEST_CASE("emitters: default lights only without a light and an emitter", "[scene][emitter]") {
  const Scene showcase = file_scene(kScenes + "/obj/showcase.obj", 64, 36);
  CHECK(showcase.light_source == "default (the file has no light and no emitter)");
  CHECK(showcase.lights.size() == 2);
  const Scene gltf = file_scene(kScenes + "/gltf/clearcoat.gltf", 64, 36);
  CHECK(gltf.light_source == "the file's (2)");
  CHECK(count_emitters(gltf) == 0);
}

TEST_CASE("Cornell box: every glossy object the lamp sees has a highlight sent to the unit",
          "[scene][emitter][obj]") {
  const Scene s = file_scene(kScenes + "/obj/cornell.obj", 320, 180);
  const Frame f = render(s, engine(Engine::kGolden));
  int glossy = 0;
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const Material& m = s.materials[k];
    INFO(m.name);
    CHECK(f.materials[k].fragments > 0);
    if (std::max({m.specular.x, m.specular.y, m.specular.z}) > 0) {
      ++glossy;
      CHECK(f.materials[k].sent > 0);
    } else {
      CHECK(f.materials[k].sent == 0);
    }
  }
  CHECK(glossy == 3);
  CHECK(f.counts.shadow > 0);  // the box and the spheres shadow the floor
}

TEST_CASE("camera rule: a Cornell box is seen from its open side, at the height of its centre",
          "[scene][camera]") {
  const Scene s = file_scene(kScenes + "/obj/cornell.obj", 160, 90);
  CHECK(s.camera_source == "rule: the open side +z, at the height of the centre");
  CHECK(s.camera.position.z > 1);
  CHECK(s.camera.position.x == Approx(0).margin(1e-12));
  CHECK(s.camera.position.y == Approx(1.0));  // the box spans y 0..2
  CHECK(s.camera.look_at.y == Approx(1.0));
  // Spheres on a floor have no wall to look at: the fallback, from the front and above.
  const Scene open = file_scene(kScenes + "/obj/showcase.obj", 160, 90);
  CHECK(open.camera_source == "rule: no open side, from +z and 19 degrees above");
  CHECK(open.camera.position.y > open.camera.look_at.y);
}

TEST_CASE("glTF: the mapping n = 2/alpha^2 - 2, alpha = roughness^2", "[scene][gltf]") {
  CHECK(gltf_exponent(1.0) == 0.0);
  CHECK(gltf_exponent(0.5) == Approx(30.0));    // alpha 0.25: 2/0.0625 - 2
  CHECK(gltf_exponent(0.25) == Approx(510.0));  // alpha 0.0625
  CHECK(std::isinf(gltf_exponent(0.0)));
}

TEST_CASE("glTF: clearcoat is a second lobe with its own n; specular 0 and unlit send nothing",
          "[scene][gltf]") {
  const Scene s = file_scene(kScenes + "/gltf/clearcoat.gltf", 320, 180);
  CHECK(s.camera_source == "the file's");
  CHECK(s.camera.fov_y_deg == Approx(36.0).epsilon(1e-6));
  CHECK(s.camera.position.z == Approx(12.0).epsilon(1e-6));  // placed once by its node
  const Material& base = named(s, "clearcoat_red", "base");
  const Material& coat = named(s, "clearcoat_red", "clearcoat");
  CHECK(base.n == 13);   // roughness 0.6: 2/0.1296 - 2 = 13.43
  CHECK(coat.n == 510);  // clearcoat roughness 0.25
  CHECK(&s.materials[base.coat] == &coat);
  CHECK(named(s, "gold_metal", "base").specular.x == Approx(1.0));  // metal: F0 = base colour
  CHECK(named(s, "rough_dielectric", "base").specular.x == Approx(0.04));
  CHECK(named(s, "rough_dielectric", "base").n == 30);
  CHECK(named(s, "specular_zero", "base").reason_off == "specular 0 (KHR_materials_specular)");
  CHECK(named(s, "unlit_white", "base").reason_off == "unlit (KHR_materials_unlit)");
  const Frame f = render(s, engine(Engine::kGolden));
  std::set<std::uint32_t> n_seen;
  for (const auto& v : f.inputs) n_seen.insert(v.n_code);
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const Material& m = s.materials[k];
    INFO(m.name << " " << m.lobe);
    if (m.name == "specular_zero" || m.name == "unlit_white") {
      CHECK(f.materials[k].sent == 0);
    } else {
      CHECK(f.materials[k].sent > 0);
      CHECK(n_seen.count(static_cast<std::uint32_t>(m.n)) == 1);
    }
  }
  // Both lobes of the coated sphere are lit by the same fragments.
  const auto ib = static_cast<std::size_t>(&base - s.materials.data());
  CHECK(f.materials[ib].fragments == f.materials[static_cast<std::size_t>(base.coat)].fragments);
}

TEST_CASE("glTF: broken files fail naming the file and the problem", "[scene][gltf][assimp]") {
  const std::pair<const char*, const char*> bad[] = {
      {"IndexOutOfRange/IndexOutOfRange.gltf", "out-of-range indices"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "has no faces"},
      {"MissingBin/BoxTextured.gltf", "could not open referenced file \"BoxTextured0.bin\""},
      {"wrongTypes/badArray.gltf", "was not of type \"array\""},
      {"wrongTypes/badNumber.gltf", "was not of type \"number\""},
      {"wrongTypes/badUint.gltf", "was not of type"},
      {"SchemaFailures/sceneWrongType.gltf", "\"scene\" was not of type \"uint\""},
      {"IncorrectVertexArrays/Cube.gltf", "not compatible with the TRIANGLES mode"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "is not finite"},
      {"RecursiveNodes/RecursiveNodes.gltf", "recursive reference"},
      {"TestNoRootNode/NoScene.gltf", "No scene"},
      {"does/not/exist.gltf", "cannot read the glTF file"},
  };
  for (const auto& [file, what] : bad) {
    INFO(file);
    const std::string path = kGltf2 + "/" + file;
    try {
      load_gltf(path, true, true);
      FAIL("loaded");
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      CHECK(msg.rfind(path + ": ", 0) == 0);
      CHECK_THAT(msg, Catch::Contains(what));
    }
  }
}

TEST_CASE("glTF: Debian's test models load, textures listed as ignored", "[scene][gltf][assimp]") {
  const ObjMesh m = load_gltf(kGltf2 + "/BoxTextured-glTF-Binary/BoxTextured.glb", true, true);
  CHECK(m.triangles.size() == 12);
  bool texture_note = false;
  for (const auto& n : m.notes) texture_note |= n.find("texture ignored") != std::string::npos;
  CHECK(texture_note);
  const ObjMesh cams = load_gltf(kGltf2 + "/cameras/Cameras.gltf", true, true);
  REQUIRE(cams.cameras.size() == 1);  // the orthographic one is noted and skipped
  CHECK(cams.cameras[0].fov_y_deg == Approx(0.7 * 180 / M_PI).epsilon(1e-6));
  CHECK(cams.cameras[0].position.z == Approx(3.0));
}

TEST_CASE("new bundled scenes: the RTL image equals the golden image bit for bit",
          "[scene][rtl][gltf]") {
  for (const char* name : {"obj/cornell.obj", "gltf/clearcoat.gltf"}) {
    INFO(name);
    const Scene s = file_scene(kScenes + "/" + name, 160, 90);
    const Frame r = render(s, engine(Engine::kRtl));
    const Frame g = render(s, engine(Engine::kGolden));
    CHECK(r.counts.sent > 0);
    CHECK(r.outputs == g.outputs);
    CHECK(r.hw == g.hw);
  }
}
