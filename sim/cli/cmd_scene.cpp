// brdfsim scene: render a scene file (JSON, OBJ/MTL or glTF 2.0) through the specular unit,
// simulating only the fragments that need it and each distinct (cos_code, n) input once;
// reference, hardware, heat-map and side-by-side PNGs plus metrics.json in --out, or a sequence
// of frames.
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>

#include "model/arch.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/eval_parse.hpp"
#include "sim/scene/obj_load.hpp"
#include "sim/scene/render.hpp"
#include "sim/scene/scene_args.hpp"
#include "sim/scene/scene_parse.hpp"
#include "sim/scene/scene_report.hpp"
#include "sim/scene/scene_setup.hpp"
#include "sim/scene/sequence.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/provenance.hpp"
#include "sim/util/timer.hpp"

namespace brdf::cli {
namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// "X,Y", two non-negative decimal integers.
bool parse_pixel(const std::string& s, int* x, int* y) {
  const auto comma = s.find(',');
  if (comma == std::string::npos) return false;
  auto num = [](const std::string& t, int* v) {
    if (t.empty() || t.size() > 6) return false;
    for (char ch : t) {
      if (ch < '0' || ch > '9') return false;
    }
    *v = std::stoi(t);
    return true;
  };
  return num(s.substr(0, comma), x) && num(s.substr(comma + 1), y);
}

std::string arch_list() {
  std::string s;
  for (const arch::Config* a : scene::available_archs()) s += (s.empty() ? "" : ", ") + a->name;
  return s;
}

// Material names come from MTL files as written, not always UTF-8 (assimp's regr01.mtl has a
// Latin-1 name): invalid bytes become U+FFFD rather than failing the run.
std::string json_text(const nlohmann::ordered_json& j) {
  return j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

struct SceneOpts {
  std::string file, out, arch = "paper", engine = "rtl", trace_pixel, dump_fragments;
  std::string camera, size;
  std::vector<std::string> lights;
  int side_width = 0;
  int frames = 1;
  double orbit = 10.0;
  int light_samples = 16;
};

bool is_model(const std::string& path) {
  if (scene::is_gltf(path)) return true;
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".obj";
}

// The scene of FILE (JSON, or an OBJ with the default camera and lights) with the command
// line's overrides; every bad input is an InputError before anything is written.
scene::Scene load_scene(const SceneOpts& o) {
  scene::Scene s;
  try {
    if (is_model(o.file)) {
      s = scene::model_scene(o.file);
    } else {
      const std::string text = util::read_file(o.file);
      try {
        s = scene::parse_scene(text);
        scene::load_meshes(s, dir_of(o.file));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(o.file + ": " + e.what());
      }
    }
    if (!o.size.empty()) scene::parse_size_arg(o.size, &s.width, &s.height);
    if (!o.camera.empty()) {
      s.camera = scene::parse_camera_arg(o.camera, s.camera);
      s.camera_from_rule = false;
      s.camera_source = "--camera";
    }
    std::vector<scene::Light> cli_lights;
    for (const auto& l : o.lights) cli_lights.push_back(scene::parse_light_arg(l));
    scene::finish_scene(s, o.light_samples, o.lights.empty() ? nullptr : &cli_lights);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return s;
}

// FILE.txt -> FILE_NNN.txt: one fragment stream per frame of a sequence.
std::string frame_file(const std::string& path, int k) {
  char num[16];
  std::snprintf(num, sizeof num, "_%03d", k);
  const auto dot = path.rfind('.');
  const auto slash = path.rfind('/');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return ext ? path.substr(0, dot) + num + path.substr(dot) : path + num;
}

void dump_fragments(const scene::Frame& fr, const std::string& path) {
  std::vector<sim::Vector> sent;
  sent.reserve(fr.terms.size());
  for (const auto& term : fr.terms) sent.push_back({term.cos_code, term.n});
  util::write_file_atomic(path, format_fragments(sent));
}

// --frames N: frame_NNN.png, frames.png and metrics.json with one line per frame.
int run_sequence(const SceneOpts& o, const scene::Scene& s, const scene::RenderOptions& ro,
                 scene::RunInfo run) {
  std::vector<scene::Image> thumbs;
  std::vector<std::string> captions;
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  std::cout << "frame      sent  distinct  simulated  cache hits  cycles  ray cast+light s\n";
  const std::size_t total = scene::render_sequence(
      s, ro, o.frames, o.orbit, [&](int k, const scene::Scene& fs, const scene::Frame& fr) {
        const scene::Image hw = scene::tone_map(fr.hw, fr.width, fr.height);
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%03d.png", k);
        util::write_file_atomic(o.out + name, scene::encode_png(hw));
        run.outputs.push_back(o.out + name);
        if (!o.dump_fragments.empty()) dump_fragments(fr, frame_file(o.dump_fragments, k));
        thumbs.push_back(scene::resize_to_width(hw, std::min(fr.width, 320)));
        captions.push_back("frame " + std::to_string(k) + ": " +
                           std::to_string(fr.counts.new_inputs) + " new, " +
                           std::to_string(fr.counts.cache_hits) + " cached");
        frames.push_back(scene::frame_json(k, fs, fr));
        std::printf("%5d %9llu %9llu %10llu %11llu %7llu %17.3f\n", k,
                    static_cast<unsigned long long>(fr.counts.sent),
                    static_cast<unsigned long long>(fr.counts.distinct),
                    static_cast<unsigned long long>(fr.counts.new_inputs),
                    static_cast<unsigned long long>(fr.counts.cache_hits),
                    static_cast<unsigned long long>(fr.unit.cycles), fr.times.ray_cast_lighting);
        std::fflush(stdout);
      });
  util::write_file_atomic(o.out + "/frames.png",
                          scene::encode_png(scene::contact_sheet(thumbs, captions)));
  run.outputs.push_back(o.out + "/frames.png");
  run.outputs.push_back(o.out + "/metrics.json");
  nlohmann::ordered_json j;
  j["provenance"] = util::provenance();
  j["scene"] = run.scene_file;
  j["engine"] = run.engine;
  j["arch"] = run.arch->name;
  j["image"] = {{"width", s.width}, {"height", s.height}};
  j["frames"] = o.frames;
  j["orbit_deg"] = o.orbit;
  j["distinct_inputs_simulated_total"] = total;
  j["per_frame"] = frames;
  j["ignored"] = s.notes;
  j["outputs"] = run.outputs;
  util::write_file_atomic(o.out + "/metrics.json", json_text(j));
  std::cout << "\n"
            << total << " distinct (cos_code, n) simulated over " << o.frames
            << " frames; outputs: " << o.out << "/{frame_NNN.png, frames.png, metrics.json}\n";
  return 0;
}

// The single-frame run: every image, the optional pixel trace, metrics.json and the table.
int run_frame(const SceneOpts& o, const scene::Scene& s, const scene::RenderOptions& ro,
              scene::RunInfo run, int tx, int ty) {
  const scene::Frame fr = scene::render(s, ro);
  if (!o.dump_fragments.empty()) dump_fragments(fr, o.dump_fragments);
  util::Stopwatch t;
  const scene::SceneImages im = scene::make_images(fr);
  run.extra_times.emplace_back("tone_map_metrics", t.seconds());

  t.restart();
  const std::string hw_label =
      (o.engine == "rtl" ? "RTL " + ro.arch->top : std::string("golden model")) + " (" +
      ro.arch->name + ")";
  const std::vector<std::pair<std::string, scene::Image>> files = {
      {"reference.png", im.ref},
      {"hardware.png", im.hw},
      {"diff_heatmap.png", scene::heat_map_figure(im)},
      {"side_by_side.png", scene::side_by_side_figure(im, hw_label, o.side_width)}};
  for (const auto& [name, img] : files) {
    util::write_file_atomic(o.out + "/" + name, scene::encode_png(img));
    run.outputs.push_back(o.out + "/" + name);
  }
  run.extra_times.emplace_back("write_images", t.seconds());

  std::string trace_note;
  if (tx >= 0) {
    t.restart();
    const std::string fst =
        o.out + "/pixel_" + std::to_string(tx) + "_" + std::to_string(ty) + ".fst";
    const scene::PixelTrace pt = scene::trace_pixel(s, fr, tx, ty, *ro.arch, fst);
    if (pt.transactions == 0) {
      trace_note =
          "trace: pixel " + o.trace_pixel + " sends nothing to the unit" +
          (pt.hit ? " (every fragment culled, see metrics.json trace_pixel)" : " (background)") +
          "; no FST written\n";
    } else {
      run.outputs.push_back(fst);
      trace_note = "trace: " + std::to_string(pt.transactions) + " transaction(s) of pixel " +
                   o.trace_pixel + " -> " + fst + "\n";
    }
    run.trace = pt.json;
    run.extra_times.emplace_back("trace", t.seconds());
  }

  run.outputs.push_back(o.out + "/metrics.json");
  util::write_file_atomic(o.out + "/metrics.json", json_text(scene::metrics_json(s, fr, im, run)));
  std::cout << scene::summary_table(s, fr, im, run) << "\n"
            << trace_note << "outputs: " << o.out
            << "/{reference,hardware,diff_heatmap,side_by_side}.png, metrics.json\n";
  return 0;
}

int run_scene(const SceneOpts& o) {
  const util::Stopwatch t_start;
  const arch::Config& a = arch_option(o.arch);
  try {
    scene::check_renders(a);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--arch: ") + e.what());
  }
  int tx = -1, ty = -1;
  const bool trace = !o.trace_pixel.empty();
  if (trace && !parse_pixel(o.trace_pixel, &tx, &ty)) {
    throw InputError("--trace-pixel '" + o.trace_pixel +
                     "': expected X,Y (two non-negative integers)");
  }
  if (trace && o.frames > 1) throw InputError("--trace-pixel traces one frame: not with --frames");
  const scene::Scene s = load_scene(o);
  // Clamped Ns and ignored MTL/OBJ features: warned once here, listed again in the report.
  for (const auto& note : s.notes) std::cerr << "brdfsim scene: warning: " << note << "\n";
  if (trace && (tx >= s.width || ty >= s.height)) {
    throw InputError("--trace-pixel " + o.trace_pixel + ": outside the " + std::to_string(s.width) +
                     "x" + std::to_string(s.height) + " image (X 0.." +
                     std::to_string(s.width - 1) + ", Y 0.." + std::to_string(s.height - 1) + ")");
  }
  util::ensure_dir(o.out);
  util::check_writable(o.out + "/metrics.json");
  if (!o.dump_fragments.empty())
    util::check_writable(o.frames > 1 ? frame_file(o.dump_fragments, 0) : o.dump_fragments);
  scene::RunInfo run;
  run.scene_file = o.file;
  run.engine = o.engine;
  run.arch = &a;
  run.extra_times.emplace_back("parse", t_start.seconds());
  scene::RenderOptions ro;
  ro.engine = o.engine == "rtl" ? scene::Engine::kRtl : scene::Engine::kGolden;
  ro.arch = &a;
  return o.frames > 1 ? run_sequence(o, s, ro, run) : run_frame(o, s, ro, run, tx, ty);
}

}  // namespace

Runner add_scene(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "scene",
      "Render a scene (JSON, see docs/scene.md; a Wavefront OBJ with its MTL materials; a glTF "
      "2.0 file with its cameras, lights and material extensions) "
      "through the specular unit: only lit fragments with the specular effect on and cos > 0 "
      "reach the unit, each distinct (cos_code, n) input is simulated once. Writes "
      "reference.png, hardware.png, diff_heatmap.png, side_by_side.png and metrics.json to "
      "--out; with --frames N, frame_NNN.png, frames.png and metrics.json.");
  auto o = std::make_shared<SceneOpts>();
  sub->add_option("file", o->file,
                  "Scene file: JSON, .obj (its MTL files next to it), or .gltf/.glb")
      ->required();
  sub->add_option("--out", o->out, "Output directory (created if missing)")->required();
  sub->add_option("--arch", o->arch, "Specular unit architecture (available: " + arch_list() + ")")
      ->capture_default_str();
  sub->add_option("--engine", o->engine, "rtl (the Verilated unit) or golden (the C++ model)")
      ->check(CLI::IsMember({"rtl", "golden"}))
      ->capture_default_str();
  sub->add_option("--camera", o->camera,
                  "px,py,pz:lx,ly,lz:fov: camera position, look-at point and vertical field of "
                  "view in degrees (default: the file's; else the open-side rule of "
                  "docs/scene.md)");
  sub->add_option("--light", o->lights,
                  "point:x,y,z[:r,g,b] or dir:dx,dy,dz[:r,g,b] (repeatable): replace the scene's "
                  "lights and emitters (default: the file's lights and emitters, else "
                  "docs/scene.md's default lights)");
  sub->add_option("--light-samples", o->light_samples,
                  "Sample points per emitter (a material with Ke > 0 or a glTF emissive one: an "
                  "area light), a deterministic stratified set; each sample is a light")
      ->check(CLI::Range(1, 255))
      ->capture_default_str();
  sub->add_option("--size", o->size,
                  "WxH image size (default: the scene's; OBJ and glTF: 1280x720)");
  sub->add_option("--frames", o->frames,
                  "Render a sequence of N frames, the camera orbiting the scene's centre, with "
                  "one result cache")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--orbit", o->orbit, "Degrees the camera turns per frame of a sequence")
      ->check(CLI::Range(-360.0, 360.0))
      ->capture_default_str();
  sub->add_option(
      "--trace-pixel", o->trace_pixel,
      "X,Y: write OUT/pixel_X_Y.fst, the RTL waveform of that pixel's unit transactions");
  sub->add_option("--dump-fragments", o->dump_fragments,
                  "Write every fragment sent to the unit, in raster order, as 'cos_code n_code' "
                  "lines (the `brdfsim eval` input format): a scene's stream for other test "
                  "benches; with --frames, one file per frame (FILE_NNN.txt)");
  sub->add_option("--side-width", o->side_width,
                  "Downscale side_by_side.png to this width in pixels (0: full resolution)")
      ->check(CLI::Range(0, 16384))
      ->capture_default_str();
  return [o] { return run_scene(*o); };
}

}  // namespace brdf::cli
