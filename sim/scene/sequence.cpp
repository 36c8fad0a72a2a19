#include "sim/scene/sequence.hpp"

#include <cmath>

#include "sim/scene/geometry.hpp"
#include "sim/scene/scene_args.hpp"
#include "sim/util/timer.hpp"

namespace brdf::scene {

std::size_t render_sequence(const Scene& s, const RenderOptions& opts, int frames, double orbit_deg,
                            const FrameSink& sink) {
  Scene frame_scene = s;  // only its camera changes from frame to frame
  util::Stopwatch t0;
  const Tracer tracer(frame_scene);
  const double bvh = t0.seconds();
  ResultCache cache(opts.engine, *opts.arch);
  const Bounds b = scene_bounds(s);
  const Vec3 centre = b.empty ? s.camera.look_at : b.centre();
  for (int k = 0; k < frames; ++k) {
    frame_scene.camera = orbit(s.camera, centre, k * orbit_deg);
    Frame fr = render(frame_scene, tracer, opts, cache);
    if (k == 0) fr.times.bvh = bvh;
    sink(k, frame_scene, fr);
  }
  return cache.size();
}

nlohmann::ordered_json frame_json(int index, const Scene& s, const Frame& fr) {
  const Counts& c = fr.counts;
  const Vec3& p = s.camera.position;
  nlohmann::ordered_json j;
  j["frame"] = index;
  j["camera_position"] = {p.x, p.y, p.z};
  j["fragments"] = c.fragments;
  j["sent"] = c.sent;
  j["distinct_inputs"] = c.distinct;
  j["new_inputs_simulated"] = c.new_inputs;
  j["cache_hits"] = c.cache_hits;
  j["unit_transactions"] = fr.unit.transactions;
  j["unit_cycles"] = fr.unit.cycles;
  j["unit_lanes"] = fr.unit.lanes;
  j["wall_time_s"] = {
      {"bvh_build", fr.times.bvh}, {"ray_cast_lighting", fr.times.ray_cast_lighting},
      {"dedup", fr.times.dedup},   {"simulate", fr.times.simulate},
      {"shade", fr.times.shade},   {"total", fr.times.total()}};
  return j;
}

Image contact_sheet(const std::vector<Image>& thumbs, const std::vector<std::string>& captions) {
  std::vector<Image> panels;
  for (std::size_t k = 0; k < thumbs.size(); ++k)
    panels.push_back(captioned(thumbs[k], captions[k]));
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(panels.size()))));
  return grid(panels, cols, Image());
}

}  // namespace brdf::scene
