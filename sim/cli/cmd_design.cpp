// brdfsim design: the cheapest unit for an accuracy target; the search is sim/flow/design.hpp.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/flow/design.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {
namespace {

struct Args {
  double max_abs = 0, max_lsb = 0, min_fmax = 0;
  bool faithful = false, correct = false;
  CLI::Option *abs_opt = nullptr, *lsb_opt = nullptr, *fmax_opt = nullptr;
};

// The one target the options name; InputError naming the bad value otherwise.
sim::design::Target target(const Args& a) {
  const int given = (a.abs_opt->count() > 0) + (a.lsb_opt->count() > 0) + a.faithful + a.correct;
  if (given != 1)
    throw InputError("design: give exactly one of --max-abs, --max-lsb, --faithful and --correct");
  char buf[96];
  sim::design::Target t;
  if (a.faithful) {
    t.max_abs = 1.0 / 32768, t.strict = true;
    t.text = "faithful (max abs < 2^-15, one output LSB)";
  } else if (a.correct) {
    t.max_abs = 1.0 / 32768, t.strict = true, t.nearest = true;  // nearest implies half an LSB
    t.text = "correctly rounded (the nearest code at every input, ties up)";
  } else if (a.abs_opt->count()) {
    if (!(a.max_abs > 0) || !std::isfinite(a.max_abs)) {
      throw InputError("--max-abs " + a.abs_opt->as<std::string>() + ": needs a positive number");
    }
    t.max_abs = a.max_abs;
    std::snprintf(buf, sizeof buf, "max abs <= %.3g (%.2f LSB)", a.max_abs, a.max_abs * 32768);
    t.text = buf;
  } else {
    if (!(a.max_lsb > 0) || !std::isfinite(a.max_lsb)) {
      throw InputError("--max-lsb " + a.lsb_opt->as<std::string>() + ": needs a positive number");
    }
    t.max_abs = a.max_lsb / 32768;
    std::snprintf(buf, sizeof buf, "max abs <= %.3g (%g LSB)", t.max_abs, a.max_lsb);
    t.text = buf;
  }
  return t;
}

void check(const Args& a, sim::design::Options& o) {
  o.target = target(a);
  if (o.device != "generic" && sim::pnr::find_device(o.device) == nullptr) {
    throw InputError("--device '" + o.device + "': unknown (known: generic, " +
                     sim::pnr::device_names() + ")");
  }
  if (sim::design::candidates(o.cos_width).empty()) {
    throw InputError("--cos-width " + std::to_string(o.cos_width) +
                     ": outside the input widths any family takes (8 to 24)");
  }
  if (a.fmax_opt->count()) {
    if (!(a.min_fmax > 0))
      throw InputError("--min-fmax " + a.fmax_opt->as<std::string>() + ": needs a positive MHz");
    if (o.device == "generic")
      throw InputError("--min-fmax needs a device (--device hx8k or up5k), not generic");
    o.min_fmax = a.min_fmax;
  }
  if (o.finalists < 1)
    throw InputError("--finalists " + std::to_string(o.finalists) + ": needs at least 1");
  if (o.cache_dir.empty()) throw InputError("--cache: empty folder name");
}

}  // namespace

Runner add_design(CLI::App& app) {
  auto* sub = app.add_subcommand("design",
                                 "The cheapest unit that meets an accuracy target: every family's "
                                 "knob space (exp2log2 and faithful "
                                 "over l, e, f; the knobless families as one candidate each) "
                                 "screened by the golden model, a cost model "
                                 "fitted on the trade-off cache (calibration syntheses when it "
                                 "holds too few), the cheapest few swept "
                                 "exhaustively, synthesised and placed by the trade-off's flow, "
                                 "and the winner swept exhaustively against "
                                 "its RTL (0 mismatches). Prints the winner and the runners-up; "
                                 "writes OUT/design.json (winner.arch is an "
                                 "--arch value) and names the winner's manifest line. Exits 1 when "
                                 "no configuration meets the target.");
  auto a = std::make_shared<Args>();
  auto o = std::make_shared<sim::design::Options>();
  a->abs_opt = sub->add_option("--max-abs", a->max_abs,
                               "Target: max abs error against cos^n at every input");
  a->lsb_opt =
      sub->add_option("--max-lsb", a->max_lsb, "Target: max abs error in output LSBs (2^-15)");
  sub->add_flag("--faithful", a->faithful,
                "Target: within one output LSB (< 2^-15) at every input");
  sub->add_flag(
      "--correct", a->correct,
      "Target: correctly rounded, the nearest code at every input (sweep.json's not_nearest = 0)");
  sub->add_option("--cos-width", o->cos_width, "Input width in bits")->capture_default_str();
  sub->add_option(
         "--device", o->device,
         "Cost: hx8k or up5k (logic cells, then DSPs, then block RAMs, after place and route), or "
         "generic (Yosys generic cells)")
      ->capture_default_str();
  a->fmax_opt = sub->add_option("--min-fmax", a->min_fmax, "Minimum Fmax in MHz on the device");
  sub->add_option("--out", o->out, "Output directory (design.json)")->capture_default_str();
  o->cache_dir = util::cache_root();
  sub->add_option("--cache", o->cache_dir,
                  "The trade-off's cache of tool runs (brdfsim tradeoff --cache)")
      ->capture_default_str();
  sub->add_option("--finalists", o->finalists, "How many candidates are synthesised and placed")
      ->capture_default_str();
  sub->add_option("--jobs", o->jobs, "Yosys / nextpnr processes at once (0: one per core)")
      ->capture_default_str();
  sub->add_flag(
      "--quiet", [o](std::int64_t) { o->progress = false; }, "No progress on stderr");
  return [a, o] {
    check(*a, *o);
    util::ensure_dir(o->cache_dir);
    util::ensure_dir(o->out);
    const sim::design::Result r = sim::design::run(*o);
    util::write_file_atomic(o->out + "/design.json", sim::design::to_json(r, *o).dump(1) + "\n");
    std::cout << sim::design::to_table(r, *o);
    return r.winner ? 0 : 1;
  };
}

}  // namespace brdf::cli
