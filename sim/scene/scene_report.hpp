// What `brdfsim scene` writes about a rendered Frame: the 8-bit images, their differences,
// the heat map and side-by-side composites, metrics.json and the summary table.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scene/image.hpp"
#include "sim/scene/render.hpp"

namespace brdf::scene {

struct SceneImages {
  Image ref;               ///< reference.png: cos^n of the exact dot product
  Image ref_q;             ///< cos^n of the quantised input (not written; the split of the error)
  Image hw;                ///< hardware.png
  DiffStats hw_vs_ref;     ///< the headline: what a viewer sees
  DiffStats hw_vs_ref_q;   ///< the unit alone (model + fixed-point rounding)
  DiffStats ref_q_vs_ref;  ///< input quantisation alone
  int scale = 4;           ///< heat-map colour-bar scale (8-bit levels)
};

/// Tone maps the three images and compares them.
SceneImages make_images(const Frame& fr);

/// diff_heatmap.png: |hw - ref| with its legend below.
Image heat_map_figure(const SceneImages& im);
/// side_by_side.png: reference | hardware over |hw - ref| | |hw - ref_q|, one legend;
/// downscaled to `width` pixels when width > 0.
Image side_by_side_figure(const SceneImages& im, const std::string& hw_label, int width);

nlohmann::ordered_json diff_json(const DiffStats& d);

/// Everything about the run that is not in the Frame.
struct RunInfo {
  std::string scene_file;
  std::string engine;
  const arch::Config* arch = nullptr;
  std::vector<std::pair<std::string, double>> extra_times;  ///< stages outside render()
  std::vector<std::string> outputs;
  nlohmann::ordered_json trace;  ///< the --trace-pixel report, or null
};

/// --trace-pixel: one pixel's fragments re-traced (inspect_pixel), checked against what `fr`
/// sent for it, and the RTL waveform of its unit transactions.
struct PixelTrace {
  nlohmann::ordered_json json;   ///< for RunInfo::trace: the fragments, their fates and results
  std::size_t transactions = 0;  ///< 0: the pixel sent nothing and no FST was written
  bool hit = false;              ///< the pixel shows an object (not the background)
};

/// Traces pixel (x, y) of `fr`, rendered from `scene` through `arch`, into `fst_path` (written
/// whole or not at all, and only when the pixel sent something to the unit). Throws
/// std::runtime_error when the re-trace or the traced results disagree with the frame.
PixelTrace trace_pixel(const Scene& scene, const Frame& fr, int x, int y, const arch::Config& arch,
                       const std::string& fst_path);

/// The camera as reported: where it came from (Scene::camera_source), position, look-at, up, fov.
nlohmann::ordered_json camera_json(const Camera& c, const std::string& source);

/// Per material of `s` (one entry per lobe): name, lobe, ns, n, illum, ks, specular_on,
/// reason_off (when off), fragments, fragments_sent, distinct_inputs (from fr.materials).
nlohmann::ordered_json materials_json(const Scene& s, const Frame& fr);
/// The same as a table.
std::string materials_table(const Scene& s, const Frame& fr);
/// The distinct n values among the unit's inputs of `fr`, ascending.
std::vector<std::uint32_t> n_values(const Frame& fr);

nlohmann::ordered_json metrics_json(const Scene& s, const Frame& fr, const SceneImages& im,
                                    const RunInfo& run);
std::string summary_table(const Scene& s, const Frame& fr, const SceneImages& im,
                          const RunInfo& run);

}  // namespace brdf::scene
