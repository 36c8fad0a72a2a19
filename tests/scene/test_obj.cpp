// OBJ/MTL through tinyobjloader: every bad input names its file and line, the MTL rules of
// docs/scene.md (illum, Ks, Ns) decide which materials reach the unit, vertex normals are
// interpolated, and real files nobody here wrote (Debian's assimp-testmodels) load as they say.
#include <catch2/catch.hpp>
#include <map>

#include "sim/scene/geometry.hpp"
#include "sim/scene/obj_load.hpp"
#include "sim/scene/scene_args.hpp"

using namespace brdf::scene;

namespace {

const std::string kAssimp = BRDF_ASSIMP_OBJ_DIR;

// In-memory files for parse_obj: name -> text; a name not there "cannot be read".
struct Files {
  std::map<std::string, std::string> texts;
  FileText reader() const {
    return [this](const std::string& name) {
      const auto it = texts.find(name);
      if (it == texts.end()) throw std::invalid_argument("cannot read '" + name + "'");
      return it->second;
    };
  }
};

const char* kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string obj_error(const std::string& obj, const Files& f = {}) {
  try {
    parse_obj("m/a.obj", obj, f.reader(), true, true);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

// One material through the MTL rules, from an MTL text with one newmtl block.
Material one(const std::string& mtl, std::vector<std::string>* notes = nullptr) {
  Files f;
  f.texts["m/a.mtl"] = "newmtl m\n" + mtl;
  const ObjMesh mesh =
      parse_obj("m/a.obj", std::string("mtllib a.mtl\n") + kTri + "usemtl m\nf 1 2 3\n", f.reader(),
                true, true);
  REQUIRE(mesh.materials.size() == 1);
  if (notes) *notes = mesh.notes;
  return mesh.materials[0];
}

bool has_note(const std::vector<std::string>& notes, const std::string& part) {
  for (const auto& n : notes) {
    if (n.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("OBJ errors name the file and line", "[scene][obj]") {
  struct Case {
    std::string obj, want;
  };
  const std::string t = kTri;
  const Case cases[] = {
      {t + "f 1 2 4\n", "m/a.obj:4: vertex index 4 out of range (3 defined so far)"},
      {t + "f 1 2 0\n", "m/a.obj:4: vertex index 0 out of range"},
      {t + "f -4 2 3\n", "m/a.obj:4: vertex index -4 out of range"},
      {t + "f 1//1 2//1 3//1\n", "m/a.obj:4: normal index 1 out of range (0 defined so far)"},
      {t + "f 1 2\n", "m/a.obj:4: a face needs at least 3 vertices, got 2"},
      {t + "f 1 2 x\n", "m/a.obj:4: bad vertex index 'x'"},
      {"v 0 0\n", "m/a.obj:1: 'v' needs 3 to 7 numbers, got 2"},
      {"v 0 x 0\n", "m/a.obj:1: bad number 'x' in 'v'"},
      {"v 0 0 nan\n", "m/a.obj:1: bad number 'nan' in 'v'"},
      {"vn 0 0 1 1\n", "m/a.obj:1: 'vn' needs 3 numbers, got 4"},
      {"# nothing\nv 0 0 0\n", "m/a.obj: empty mesh (no 'f' lines)"},
      {"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "m/a.obj: every face is degenerate"},
      {"mtllib none.mtl\n" + t + "f 1 2 3\n",
       "m/a.obj:1: mtllib 'none.mtl': cannot read 'm/none.mtl'"},
  };
  for (const auto& c : cases) {
    const std::string got = obj_error(c.obj);
    INFO("expected: " << c.want << "\n     got: " << got);
    CHECK(got.find(c.want) != std::string::npos);
  }
}

TEST_CASE("MTL errors name the file and line", "[scene][obj]") {
  const std::string obj = std::string("mtllib a.mtl\n") + kTri + "f 1 2 3\n";
  const std::pair<std::string, std::string> cases[] = {
      {"newmtl m\nKs 0.5 x 0.5\n", "m/a.mtl:2: bad number 'x' in 'Ks'"},
      {"newmtl m\nKd 0.5 0.5\n", "m/a.mtl:2: 'Kd' needs 3 numbers, got 2"},
      {"newmtl m\nillum 11\n", "m/a.mtl:2: illum expects an integer 0..10, got '11'"},
      {"newmtl m\nillum 2.5\n", "m/a.mtl:2: illum expects an integer 0..10"},
      {"newmtl m\nNs\n", "m/a.mtl:2: 'Ns' needs 1 numbers, got 0"},
      {"Kd 1 1 1\n", "m/a.mtl:1: 'Kd' before any newmtl"},
  };
  for (const auto& [mtl, want] : cases) {
    Files f;
    f.texts["m/a.mtl"] = mtl;
    const std::string got = obj_error(obj, f);
    INFO("expected: " << want << "\n     got: " << got);
    CHECK(got.find(want) != std::string::npos);
  }
}

TEST_CASE("MTL illum and Ks decide whether the highlight is on", "[scene][obj][mtl]") {
  for (int illum : {0, 1, 10}) {
    INFO("illum " << illum);
    const Material m = one("Ks 1 1 1\nNs 50\nillum " + std::to_string(illum) + "\n");
    CHECK_FALSE(m.specular_on);
    CHECK(m.reason_off == "illum " + std::to_string(illum) + " has no highlight");
  }
  for (int illum = 2; illum <= 9; ++illum) {
    INFO("illum " << illum);
    const Material m = one("Ks 1 1 1\nNs 50\nillum " + std::to_string(illum) + "\n");
    CHECK(m.specular_on);
    CHECK(m.model == SpecModel::kBlinn);  // the spec's Ks (N.H)^Ns
    CHECK(m.illum == illum);
  }
  const Material ks0 = one("Ks 0 0 0\nNs 50\nillum 2\n");
  CHECK_FALSE(ks0.specular_on);
  CHECK(ks0.reason_off == "Ks = 0");
  const Material no_ks = one("Kd 1 1 1\nNs 50\nillum 2\n");  // Ks defaults to 0
  CHECK_FALSE(no_ks.specular_on);
  // No illum line: tinyobjloader says 0; with Ks > 0 it counts as illum 2.
  const Material no_illum = one("Ks 0.5 0.5 0.5\nNs 50\n");
  CHECK(no_illum.specular_on);
  CHECK(no_illum.illum == 2);
  const Material no_illum_ks0 = one("Ks 0 0 0\nNs 50\n");
  CHECK_FALSE(no_illum_ks0.specular_on);
  CHECK(no_illum_ks0.reason_off == "Ks = 0");
}

TEST_CASE("MTL Ns: rounded to the nearest integer, clamped to 1..1000 with a note",
          "[scene][obj][mtl]") {
  std::vector<std::string> notes;
  CHECK(one("Ks 1 1 1\nNs 31.5\n").n == 32);
  CHECK(one("Ks 1 1 1\nNs 31.49\n").n == 31);
  CHECK(one("Ks 1 1 1\nNs 1000\n").n == 1000);
  const Material low = one("Ks 1 1 1\nNs 0\n", &notes);
  CHECK(low.n == 1);
  CHECK(low.ns == 0);
  CHECK(low.ns_clamp == -1);
  CHECK(has_note(notes, "material 'm': Ns 0 below 1, n = 1"));
  const Material high = one("Ks 1 1 1\nNs 4096\n", &notes);
  CHECK(high.n == 1000);
  CHECK(high.ns_clamp == 1);
  CHECK(has_note(notes, "material 'm': Ns 4096 above 1000, n = 1000"));
  CHECK(one("Ks 1 1 1\nNs 0.6\n").n == 1);  // below 1 (before rounding): clamped
}

TEST_CASE("what the unit does not model is listed once", "[scene][obj][mtl]") {
  Files f;
  f.texts["m/a.mtl"] =
      "newmtl a\nKs 1 1 1\nmap_Kd a.png\nd 0.5\nNi 1.5\nillum 7\n"
      "newmtl b\nKs 1 1 1\nmap_Kd b.png\nd 0.5\n";
  const ObjMesh mesh =
      parse_obj("m/a.obj", std::string("mtllib a.mtl\n") + kTri + "vt 0 0\nusemtl a\nf 1 2 3\n",
                f.reader(), true, true);
  std::map<std::string, int> count;
  for (const auto& n : mesh.notes) ++count[n];
  for (const auto& [n, k] : count) CHECK(k == 1);
  CHECK(has_note(mesh.notes, "a.mtl: map_Kd ignored (texture)"));
  CHECK(has_note(mesh.notes, "a.mtl: d ignored (dissolve)"));
  CHECK(has_note(mesh.notes, "a.mtl: Ni ignored (refraction)"));
  CHECK(has_note(mesh.notes, "material 'a': illum 7: only its highlight"));
  CHECK(has_note(mesh.notes, "a.obj: vt ignored"));
}

TEST_CASE("vertex normals are interpolated; faces without them use the face normal",
          "[scene][obj]") {
  // One triangle in the z = 0 plane with three different vertex normals.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn -1 0 1\nvn 1 0 1\nvn 0 1 1\nf 1//1 2//2 3//3\n";
  for (bool smooth : {true, false}) {
    INFO("smooth " << smooth);
    Scene s;
    Object o;
    o.type = ObjectType::kObj;
    o.triangles = parse_obj("t.obj", obj, Files{}.reader(), true, smooth).triangles;
    s.materials.push_back(default_obj_material());
    s.objects.push_back(o);
    const Tracer tracer(s);
    // The ray hits barycentric (u, v) = (0.25, 0.5): p = 0.25 p1 + 0.5 p2 + 0.25 p0.
    Hit h;
    REQUIRE(tracer.nearest({{0.25, 0.5, 5}, {0, 0, -1}}, &h));
    CHECK(h.p.x == Approx(0.25));
    CHECK(h.p.y == Approx(0.5));
    CHECK(h.t == Approx(5.0));
    const Vec3 want =
        smooth ? normalize(normalize(Vec3{-1, 0, 1}) * 0.25 + normalize(Vec3{1, 0, 1}) * 0.25 +
                           normalize(Vec3{0, 1, 1}) * 0.5)
               : Vec3{0, 0, 1};
    CHECK(h.n.x == Approx(want.x).margin(1e-12));
    CHECK(h.n.y == Approx(want.y).margin(1e-12));
    CHECK(h.n.z == Approx(want.z).margin(1e-12));
    CHECK(h.n_geo.z == Approx(1.0));
  }
}

TEST_CASE("Debian's assimp test models load with their MTL materials", "[scene][obj][assimp]") {
  // Two materials, no illum lines, non-zero Ks: both count as illum 2 and are on. Its first
  // faces ask for "mtl3", which its MTL does not define: they take the default material.
  const ObjMesh cube = load_obj(kAssimp + "/cube_usemtl.obj", true, true);
  REQUIRE(cube.materials.size() == 3);
  CHECK(cube.triangles.size() == 12);
  for (const auto& m : cube.materials) {
    INFO(m.name);
    CHECK(m.specular_on);
    CHECK(m.illum == 2);
  }
  CHECK(cube.materials[0].n == 200);
  CHECK(cube.materials[1].n == 16);
  CHECK(cube.materials[2].name == "(default)");
  CHECK(has_note(cube.notes, "usemtl 'mtl3' is in no MTL file"));
  // spider: Ks 0 everywhere (highlights off by Ks), texture maps ignored and listed.
  const ObjMesh spider = load_obj(kAssimp + "/spider.obj", true, true);
  CHECK(spider.triangles.size() > 1000);
  for (const auto& m : spider.materials) {
    INFO(m.name);
    CHECK_FALSE(m.specular_on);
    CHECK(m.reason_off == "Ks = 0");
  }
  CHECK(has_note(spider.notes, "spider.mtl: map_Kd ignored (texture)"));
  // regr01: Ns 0 with illum 2: n = 1, each material noted once.
  const ObjMesh regr = load_obj(kAssimp + "/regr01.obj", true, true);
  for (const auto& m : regr.materials) {
    INFO(m.name);
    CHECK(m.n == 1);
    CHECK(m.ns_clamp == -1);
    CHECK(m.specular_on);
  }
  // WusonOBJ: no MTL at all: every face takes the default material.
  const ObjMesh wuson = load_obj(kAssimp + "/WusonOBJ.obj", true, true);
  REQUIRE(wuson.materials.size() == 1);
  CHECK(wuson.materials[0].name == "(default)");
}

TEST_CASE("Debian's assimp test models: the broken ones fail naming file and line",
          "[scene][obj][assimp]") {
  auto err = [](const std::string& name) {
    try {
      load_obj(kAssimp + "/" + name, true, true);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // Its mtllib names a file that is not there (the MTL is cube_mtllib_after_g.mtl).
  CHECK(err("cube_mtllib_after_g.obj")
            .find("cube_mtllib_after_g.obj:2: mtllib "
                  "'cube_mtllib_after_g.mat': cannot read") != std::string::npos);
  // "3.1+e2" is not a number.
  CHECK(err("number_formats.obj").find("number_formats.obj:11: bad number '3.1+e2'") !=
        std::string::npos);
  CHECK(err("point_cloud.obj").find("point_cloud.obj: empty mesh") != std::string::npos);
  CHECK(err("no_such_file.obj").find("no_such_file.obj: cannot read the OBJ file") !=
        std::string::npos);
}

TEST_CASE("command-line camera, light and size", "[scene][args]") {
  const Camera c = parse_camera_arg("1,2,3:0,0,0:30", Camera{});
  CHECK(c.position.z == 3.0);
  CHECK(c.fov_y_deg == 30.0);
  const Light p = parse_light_arg("point:1,2,3:0.5,0.5,0.5");
  CHECK(p.type == LightType::kPoint);
  CHECK(p.color.x == 0.5);
  const Light d = parse_light_arg("dir:0,-2,0");
  CHECK(d.direction.y == -1.0);
  int w = 0, h = 0;
  parse_size_arg("64x36", &w, &h);
  CHECK((w == 64 && h == 36));
  for (const char* bad : {"1,2:0,0,0:30", "1,2,3:0,0,0", "1,2,3:0,0,0:0", "1,2,3:1,2,3:30",
                          "0,5,0:0,0,0:30", "1,2,3:0,0,x:30"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_camera_arg(bad, Camera{}),
                      Catch::Contains("--camera '" + std::string(bad) + "'"));
  }
  for (const char* bad : {"spot:1,2,3", "point:1,2", "dir:0,0,0", "point:1,2,3:1,1", "point"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_light_arg(bad), Catch::Contains("--light '" + std::string(bad) + "'"));
  }
  for (const char* bad : {"64", "0x10", "64x", "x36", "64x36x", "9000x10"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_size_arg(bad, &w, &h),
                      Catch::Contains("--size '" + std::string(bad) + "'"));
  }
}
