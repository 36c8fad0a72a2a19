// Sequences: N frames with the camera orbiting the scene's centre, one tracer and one result
// cache for all of them, so each distinct (cos_code, n) is simulated once per sequence and
// every frame after the first simulates only the inputs no earlier frame had.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "sim/scene/image.hpp"
#include "sim/scene/render.hpp"

namespace brdf::scene {

/// Called with each finished frame (index from 0) and the scene it was rendered with (its
/// camera turned to that frame); the frame is discarded afterwards.
using FrameSink = std::function<void(int index, const Scene& scene, const Frame& frame)>;

/// Renders `frames` frames; frame k's camera is `s.camera` turned by k * orbit_deg degrees
/// about the vertical axis through the centre of the scene's bounds (the camera's look-at point
/// when the scene has no bounded object). Returns the result cache's final size: the distinct
/// inputs simulated over the sequence.
std::size_t render_sequence(const Scene& s, const RenderOptions& opts, int frames, double orbit_deg,
                            const FrameSink& sink);

/// One frame's line of a sequence's metrics.json: its camera, fragments, distinct inputs, new
/// inputs simulated, cache hits, unit cycles and wall times.
nlohmann::ordered_json frame_json(int index, const Scene& s, const Frame& fr);

/// The contact sheet frames.png: the frames' thumbnails in a grid, each captioned with its
/// index, new inputs and cache hits.
Image contact_sheet(const std::vector<Image>& thumbs, const std::vector<std::string>& captions);

}  // namespace brdf::scene
