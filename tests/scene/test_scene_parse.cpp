// Scene parsing: a bad file is rejected with the path of the offending field, so a user can fix
// it without reading the parser; good files produce what they say. (OBJ/MTL: test_obj.cpp.)
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "sim/scene/scene_parse.hpp"

using namespace brdf::scene;

namespace {

// A valid scene with one sphere; `patch` replaces the text between the markers.
const char* kBase = R"({
  "image": {"width": 16, "height": 9},
  "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0]},
  "materials": {"shiny": {"diffuse": [0.5, 0.5, 0.5], "n": 64, "model": "blinn"}},
  "objects": [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "shiny"},
    {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0],
     "material": {"diffuse": [0.2, 0.2, 0.2], "n": 8, "specular_on": false}}
  ],
  "lights": [{"type": "point", "position": [2, 2, -3], "intensity": 0.5},
             {"type": "directional", "direction": [0, -1, 1]}]
})";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

std::string scene_error(const std::string& text) {
  try {
    parse_scene(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a valid scene parses into what it says", "[scene][parse]") {
  const Scene s = parse_scene(kBase);
  CHECK(s.width == 16);
  CHECK(s.height == 9);
  REQUIRE(s.objects.size() == 2);
  const Material& shiny = s.materials[s.objects[0].material];
  CHECK(shiny.name == "shiny");
  CHECK(shiny.n == 64);
  CHECK(shiny.model == SpecModel::kBlinn);
  CHECK(shiny.specular.x == 1.0);  // default
  const Material& inline_m = s.materials[s.objects[1].material];
  CHECK(inline_m.name == "objects[1]");
  CHECK_FALSE(inline_m.specular_on);
  CHECK(inline_m.reason_off == "specular_on false");
  CHECK(s.objects[1].type == ObjectType::kPlane);
  REQUIRE(s.lights.size() == 2);
  CHECK(s.lights[0].color.x == 0.5);  // colour x intensity
  CHECK(s.lights[1].direction.y == Approx(-std::sqrt(0.5)));
  CHECK(s.camera.fov_y_deg == 40.0);
  CHECK(s.shadows);
}

TEST_CASE("scene errors name the field", "[scene][parse]") {
  struct Case {
    std::string text;
    std::string want;
  };
  const Case cases[] = {
      {with("\"n\": 8", "\"n\": 0"), "objects[1].material.n: expected an integer 1..1000, got 0"},
      {with("\"n\": 8", "\"n\": 1001"), "objects[1].material.n: expected an integer 1..1000"},
      {with("\"n\": 8", "\"n\": 8.5"), "objects[1].material.n: expected an integer 1..1000"},
      {with("\"n\": 64", "\"n\": \"64\""), "materials.shiny.n: expected an integer 1..1000"},
      {with("\"radius\": 1", "\"radius\": -1"), "objects[0].radius: expected a number > 0"},
      {with("\"radius\": 1", "\"radus\": 1"), "objects[0].radus: unknown field"},
      {with("\"type\": \"sphere\"", "\"type\": \"cube\""),
       "objects[0].type: expected \"sphere\", \"plane\", \"mesh\" or \"obj\""},
      {with("\"model\": \"blinn\"", "\"model\": \"phng\""),
       "materials.shiny.model: expected \"phong\""},
      {with("\"material\": \"shiny\"", "\"material\": \"dull\""),
       "objects[0].material: unknown material \"dull\""},
      {with("\"diffuse\": [0.2, 0.2, 0.2]", "\"diffuse\": [0.2, 1.5, 0.2]"),
       "objects[1].material.diffuse[1]: expected a number in [0, 1]"},
      {with("\"diffuse\": [0.2, 0.2, 0.2], ", ""),
       "objects[1].material.diffuse: required field missing"},
      {with("\"normal\": [0, 1, 0]", "\"normal\": [0, 0, 0]"),
       "objects[1].normal: expected a non-zero direction"},
      {with("\"specular_on\": false", "\"specular_on\": 0"),
       "objects[1].material.specular_on: expected true or false"},
      {with("\"width\": 16", "\"width\": \"16\""), "image.width: expected an integer 1..8192"},
      {with("\"width\": 16", "\"width\": 100000"), "image.width: expected an integer 1..8192"},
      {with("\"position\": [0, 0, -5]", "\"position\": [0, \"a\", -5]"),
       "camera.position[1]: expected a number"},
      {with("\"position\": [0, 0, -5]", "\"position\": [0, 0]"),
       "camera.position: expected an array of 3 numbers"},
      {with("\"position\": [0, 0, -5]", "\"position\": [0, 0, 0]"), "camera.look_at: must differ"},
      {with("\"type\": \"point\"", "\"type\": \"spot\""),
       "lights[0].type: expected \"point\" or \"directional\""},
      {with("\"intensity\": 0.5", "\"intensity\": -1"),
       "lights[0].intensity: expected a number in [0, 100]"},
      {with("\"direction\": [0, -1, 1]", "\"dir\": [0, -1, 1]"), "lights[1].dir: unknown field"},
      {with("\"lights\": [", "\"lights\": [], \"_x\": ["), "lights: expected a non-empty array"},
      {with("\"image\": {\"width\": 16, \"height\": 9},", ""), "image: required field missing"},
      {with("{\"type\": \"sphere\"", "{\"kind\": \"sphere\""),
       "objects[0].type: required field missing"},
      {with("\"shiny\": {", "\"shiny\": ["), "JSON parse error at line"},
      {"[1, 2]", "(scene): expected a JSON object"},
      {with("\"n\": 8", "\"n\": 1e999"), "JSON number overflow"},
      {with("\"image\"", "\"imag\""), "imag: unknown field"},
  };
  for (const auto& c : cases) {
    const std::string got = scene_error(c.text);
    INFO("expected: " << c.want << "\n     got: " << got);
    CHECK(got.find(c.want) != std::string::npos);
  }
}

TEST_CASE("keys starting with _ are comments; // comments are allowed", "[scene][parse]") {
  CHECK_NOTHROW(parse_scene(with("\"image\"", "\"_note\": \"hi\", // a comment\n \"image\"")));
}

TEST_CASE("every bundled scene parses and its meshes load", "[scene][parse]") {
  for (const char* name : {"default", "plane_blinn", "meshes", "phong_vs_blinn", "obj_in_json"}) {
    INFO(name);
    std::ifstream in(std::string(BRDF_SCENES_DIR) + "/" + name + ".json");
    REQUIRE(in);
    std::stringstream ss;
    ss << in.rdbuf();
    Scene s = parse_scene(ss.str());
    REQUIRE_NOTHROW(load_meshes(s, BRDF_SCENES_DIR));
    for (const auto& o : s.objects) {
      if (o.type == ObjectType::kMesh || o.type == ObjectType::kObj) CHECK(!o.triangles.empty());
    }
  }
}
