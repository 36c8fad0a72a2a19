// brdfsim scene: render a scene file through the specular unit, simulating only the fragments
// that need it and each distinct (cos_code, n) input once; reference, hardware, heat-map and
// side-by-side PNGs plus metrics.json in --out.
#include <iostream>
#include <memory>

#include "model/arch.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/eval_parse.hpp"
#include "sim/scene/render.hpp"
#include "sim/scene/scene_parse.hpp"
#include "sim/scene/scene_report.hpp"
#include "sim/util/fs.hpp"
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
  for (const auto& a : scene::available_archs()) s += (s.empty() ? "" : ", ") + a;
  return s;
}

}  // namespace

Runner add_scene(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "scene",
      "Render a scene file (JSON, see docs/scene.md) through the specular unit: only lit fragments "
      "with the specular effect on and cos > 0 reach the unit, each distinct (cos_code, n) input "
      "is "
      "simulated once. Writes reference.png, hardware.png, diff_heatmap.png, side_by_side.png and "
      "metrics.json to --out.");
  struct Opts {
    std::string file, out, arch = "paper", engine = "rtl", trace_pixel, dump_fragments;
    int side_width = 0;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("file", o->file, "Scene file (JSON)")->required();
  sub->add_option("--out", o->out, "Output directory (created if missing)")->required();
  sub->add_option("--arch", o->arch, "Specular unit architecture (available: " + arch_list() + ")")
      ->capture_default_str();
  sub->add_option("--engine", o->engine, "rtl (the Verilated unit) or golden (the C++ model)")
      ->check(CLI::IsMember({"rtl", "golden"}))
      ->capture_default_str();
  sub->add_option(
      "--trace-pixel", o->trace_pixel,
      "X,Y: write OUT/pixel_X_Y.fst, the RTL waveform of that pixel's unit transactions");
  sub->add_option("--dump-fragments", o->dump_fragments,
                  "Write every fragment sent to the unit, in raster order, as 'cos_code n_code' "
                  "lines (the `brdfsim eval` input format): a scene's stream for other test benches");
  sub->add_option("--side-width", o->side_width,
                  "Downscale side_by_side.png to this width in pixels (0: full resolution)")
      ->check(CLI::Range(0, 16384))
      ->capture_default_str();
  return [o] {
    const util::Stopwatch t_start;
    if (const arch::ArchInfo* a = arch::find(o->arch); a != nullptr && a->cos_width != kCos.width) {
      // The renderer quantises cos to Q1.14, the contract of brdf_unit.
      throw InputError("--arch " + o->arch + " takes " + std::to_string(a->cos_width) +
                       "-bit cos codes; the scene feeds 16-bit Q1.14 codes");
    }
    if (!scene::is_arch(o->arch)) {
      throw InputError("--arch '" + o->arch + "': unknown architecture (available: " + arch_list() +
                       ")");
    }
    int tx = -1, ty = -1;
    const bool trace = !o->trace_pixel.empty();
    if (trace && !parse_pixel(o->trace_pixel, &tx, &ty)) {
      throw InputError("--trace-pixel '" + o->trace_pixel +
                       "': expected X,Y (two non-negative integers)");
    }
    const std::string text = util::read_file(o->file);
    scene::Scene s;
    try {
      s = scene::parse_scene(text);
      scene::load_meshes(s, dir_of(o->file));
    } catch (const std::invalid_argument& e) {
      throw InputError(o->file + ": " + e.what());
    }
    if (trace && (tx >= s.width || ty >= s.height)) {
      throw InputError("--trace-pixel " + o->trace_pixel + ": outside the " +
                       std::to_string(s.width) + "x" + std::to_string(s.height) + " image (X 0.." +
                       std::to_string(s.width - 1) + ", Y 0.." + std::to_string(s.height - 1) +
                       ")");
    }
    util::ensure_dir(o->out);
    util::check_writable(o->out + "/metrics.json");
    if (!o->dump_fragments.empty()) util::check_writable(o->dump_fragments);
    scene::RunInfo run;
    run.scene_file = o->file;
    run.engine = o->engine;
    run.arch = o->arch;
    run.extra_times.emplace_back("parse", t_start.seconds());

    scene::RenderOptions ro;
    ro.engine = o->engine == "rtl" ? scene::Engine::kRtl : scene::Engine::kGolden;
    ro.arch = o->arch;
    const scene::Frame fr = scene::render(s, ro);

    if (!o->dump_fragments.empty()) {
      std::vector<sim::Vector> sent;
      sent.reserve(fr.terms.size());
      for (const auto& term : fr.terms) sent.push_back({term.cos_code, term.n});
      util::write_file_atomic(o->dump_fragments, format_fragments(sent));
    }

    util::Stopwatch t;
    const scene::SceneImages im = scene::make_images(fr);
    run.extra_times.emplace_back("tone_map_metrics", t.seconds());

    t.restart();
    const std::string hw_label =
        (o->engine == "rtl" ? "RTL " + arch::find(o->arch)->top : std::string("golden model")) +
        " (" + o->arch + ")";
    const std::vector<std::pair<std::string, const scene::Image*>> files = {
        {"reference.png", &im.ref}, {"hardware.png", &im.hw}};
    for (const auto& [name, img] : files) {
      util::write_file_atomic(o->out + "/" + name, scene::encode_png(*img));
      run.outputs.push_back(o->out + "/" + name);
    }
    util::write_file_atomic(o->out + "/diff_heatmap.png", scene::encode_png(scene::heat_map_figure(im)));
    run.outputs.push_back(o->out + "/diff_heatmap.png");
    util::write_file_atomic(o->out + "/side_by_side.png",
                      scene::encode_png(scene::side_by_side_figure(im, hw_label, o->side_width)));
    run.outputs.push_back(o->out + "/side_by_side.png");
    run.extra_times.emplace_back("write_images", t.seconds());

    std::string trace_note;
    if (trace) {
      t.restart();
      const std::string fst =
          o->out + "/pixel_" + std::to_string(tx) + "_" + std::to_string(ty) + ".fst";
      const scene::PixelTrace pt = scene::trace_pixel(s, fr, tx, ty, o->arch, fst);
      if (pt.transactions == 0) {
        trace_note = "trace: pixel " + o->trace_pixel + " sends nothing to the unit" +
                     (pt.hit ? " (every fragment culled, see metrics.json trace_pixel)"
                             : " (background)") +
                     "; no FST written\n";
      } else {
        run.outputs.push_back(fst);
        trace_note = "trace: " + std::to_string(pt.transactions) + " transaction(s) of pixel " +
                     o->trace_pixel + " -> " + fst + "\n";
      }
      run.trace = pt.json;
      run.extra_times.emplace_back("trace", t.seconds());
    }

    run.outputs.push_back(o->out + "/metrics.json");
    util::write_file_atomic(o->out + "/metrics.json", scene::metrics_json(fr, im, run).dump(1) + "\n");
    std::cout << scene::summary_table(fr, im, run) << "\n"
              << trace_note << "outputs: " << o->out
              << "/{reference,hardware,diff_heatmap,side_by_side}.png, metrics.json\n";
    return 0;
  };
}

}  // namespace brdf::cli
