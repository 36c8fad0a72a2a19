// A scene from one OBJ file, with the default camera and lights docs/scene.md describes, and
// the command-line overrides of camera, lights and the orbit of a sequence.
#pragma once

#include <string>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

/// The axis-aligned box around every sphere and triangle (planes are infinite and left out).
struct Bounds {
  Vec3 lo, hi;
  bool empty = true;
  Vec3 centre() const { return (lo + hi) * 0.5; }
  double radius() const { return 0.5 * length(hi - lo); }
};
Bounds scene_bounds(const Scene& s);

/// The camera rule's fallback (scene_setup.hpp): looks at the box's centre from the front (+z)
/// and 19 degrees above, vertical field of view 40 degrees, as near as lets the box's width and
/// height fit the image of `aspect` (width / height) with a 10 % margin.
Camera frame_camera(const Bounds& b, double aspect, bool right_handed);

/// The default lights (scene_setup.hpp: when the scene has no light and no emitter): a white
/// point light above and to the left of the camera (0.8) and a warm directional light from the
/// upper right behind it (0.4).
std::vector<Light> default_lights(const Camera& c, const Bounds& b);

/// `path` (an OBJ and its MTL files, or a glTF file) as a scene: 1280x720, its materials,
/// ambient 0.05, shadows on, the file's lights (glTF) and its first camera (glTF); without one,
/// a right-handed camera (the OBJ and glTF convention) left to the camera rule
/// (scene_setup.hpp: finish_scene()).
/// Throws std::invalid_argument "PATH:LINE: ..." as load_obj().
Scene model_scene(const std::string& path);

/// --camera "px,py,pz:lx,ly,lz:fov" (keeps `base`'s up and handedness). Throws
/// std::invalid_argument naming the value.
Camera parse_camera_arg(const std::string& text, const Camera& base);
/// --light "point:x,y,z[:r,g,b]" or "dir:dx,dy,dz[:r,g,b]" (the direction the light travels;
/// colour components 0..100, default 1,1,1). Throws std::invalid_argument naming the value.
Light parse_light_arg(const std::string& text);
/// --size "WxH". Throws std::invalid_argument naming the value.
void parse_size_arg(const std::string& text, int* width, int* height);

/// `c` with its position and look-at point turned by `deg` degrees about the vertical axis
/// (c.up) through `centre`: deg 0 gives `c` (to the last bit of rounding).
Camera orbit(const Camera& c, const Vec3& centre, double deg);

}  // namespace brdf::scene
