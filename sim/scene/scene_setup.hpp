// What a scene file leaves open, decided after it is loaded: the camera when the file has none
// (the open-side rule below) and the lights (the file's, its emitters, or the defaults).
#pragma once

#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

/// The camera rule for a file without a camera. The four vertical sides of the bounding box
/// (+z, -z, +x, -x, up = +y) are probed with a 12 x 12 grid of rays cast inwards; a side is
/// closed when at least 90 % of them hit within 5 % of the box's depth from it (a wall). When
/// some side is open and the side opposite it closed (a box seen through its open side, a stage
/// seen from the front), the camera looks from the first such side, in that order, horizontally
/// at the height of the box's centre, as near as lets the side fit the image with a 10 %
/// margin (vertical field of view 40 degrees). Otherwise (no wall to look at) it is
/// frame_camera(): from +z and 19 degrees above. `how` says which.
Camera rule_camera(const Scene& s, bool right_handed, std::string* how);

/// The lights of a scene without --light: the file's (JSON lights, glTF punctual lights) and a
/// point light per sample of each emitter (emitter_lights()); when there is neither, the
/// default lights. Sets Scene::light_source. Throws std::invalid_argument when that makes more
/// than 255 lights.
void choose_lights(Scene& s, int light_samples);

/// The camera rule when the file had no camera (Scene::camera_from_rule), then choose_lights()
/// unless `cli_lights` replaces every light (emitters still show their colour).
void finish_scene(Scene& s, int light_samples, const std::vector<Light>* cli_lights);

}  // namespace brdf::scene
