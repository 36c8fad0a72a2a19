// libFuzzer target for the scene renderer's parsers (sim/scene/scene_parse.hpp, obj_load.hpp):
// the same text as a scene file, as an OBJ and as the MTL it names. None may crash, hang or
// throw anything but std::invalid_argument; what they accept must be within the limits they
// promise.
// Built and run by run_fuzz.sh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/scene/obj_load.hpp"
#include "sim/scene/scene_parse.hpp"

namespace {
void require(bool ok) {
  if (!ok) std::abort();  // libFuzzer records the input as a crash
}
bool finite(const brdf::scene::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace brdf::scene;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Scene s = parse_scene(text);
    require(s.width >= 1 && s.width <= kMaxImageSide && s.height >= 1 && s.height <= kMaxImageSide);
    require(s.objects.size() <= kMaxObjects && s.lights.size() <= kMaxLights);
    for (const Material& m : s.materials) require(m.n >= 1 && m.n <= 1000);
    for (const Object& o : s.objects) {
      require(o.material < s.materials.size() || o.type == ObjectType::kObj);
      require(finite(o.center) && finite(o.point) && finite(o.normal) && std::isfinite(o.radius));
    }
    for (const Light& l : s.lights)
      require(finite(l.position) && finite(l.direction) && finite(l.color));
  } catch (const std::invalid_argument&) {
  }
  // Every mtllib the text names reads as the text itself: the MTL checker and tinyobjloader's
  // MTL parser see the same bytes.
  const FileText same = [&text](const std::string&) { return text; };
  for (bool smooth : {false, true}) {
    try {
      const ObjMesh m = parse_obj("fuzz.obj", text, same, /*use_mtl=*/true, smooth);
      require(m.triangles.size() <= kMaxTriangles && !m.materials.empty());
      for (const Triangle& t : m.triangles) require(t.material < m.materials.size());
      for (const Material& mat : m.materials) require(mat.n >= 1 && mat.n <= 1000);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
