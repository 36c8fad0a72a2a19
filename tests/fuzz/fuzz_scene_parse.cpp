// libFuzzer target for the scene renderer's parsers (sim/scene/scene_parse.hpp): the same text
// as a scene file and as OBJ. Neither may crash, hang or throw anything but
// std::invalid_argument; what parse_scene accepts must be within the limits it promises.
// Built and run by run_fuzz.sh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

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
    for (const Object& o : s.objects) {
      require(o.material.n >= 1 && o.material.n <= 1000);
      require(finite(o.center) && finite(o.point) && finite(o.normal) && std::isfinite(o.radius));
    }
    for (const Light& l : s.lights)
      require(finite(l.position) && finite(l.direction) && finite(l.color));
  } catch (const std::invalid_argument&) {
  }
  for (bool smooth : {false, true}) {
    try {
      const auto tris = parse_obj(text, smooth);
      require(tris.size() <= kMaxTriangles);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
