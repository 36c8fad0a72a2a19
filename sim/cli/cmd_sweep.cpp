// brdfsim sweep: the main job. Every (cos code, n code) through the RTL, compared with the
// golden model bit for bit, with the error against cos^n per n.
#include <iostream>

#include "model/arch.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/fs.hpp"
#include "sim/cli/ranges.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/gate_option.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_checkpoint.hpp"
#include "sim/sweep_report.hpp"

namespace brdf::cli {

Runner add_sweep(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sweep",
      "Exhaustive co-simulation: every cos code x every n code (67,108,864 vectors by default) "
      "through the Verilated unit, compared with the golden model; error against cos^n per n. "
      "Exits 1 on any mismatch (and, with --require-nearest, on any output that is not the nearest "
      "code).");
  struct Opts {
    std::string n = "all", cos = "all", out = "sweep-out", json, shard = "0/1";
    unsigned threads = 0;
    double checkpoint_every = sim::kCheckpointEveryS;
    bool golden_only = false, no_plots = false, quiet = false, resume = false,
         require_nearest = false;
    std::string psi_ns = "1,8,32,128,512,1000";
    std::string arch = "paper";
    GateOption gates;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--n", o->n,
                  "n codes: 'all' (0..1023), 'legal' (1..1000), or a list like 1,8,30-34")
      ->capture_default_str();
  sub->add_option("--cos", o->cos, "cos codes: 'all' or lo:hi (signed, inclusive)")
      ->capture_default_str();
  sub->add_option("--out", o->out, "Directory for sweep.json, per_n.csv and the plots")
      ->capture_default_str();
  sub->add_option("--json", o->json, "Write the JSON report here instead of OUT/sweep.json");
  sub->add_option("--shard", o->shard, "Run shard k of N (0-based): every N-th n code from k")
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  sub->add_flag("--golden-only", o->golden_only, "Skip the RTL: golden model and metrics only");
  sub->add_flag("--no-plots", o->no_plots, "Do not draw PNG plots");
  sub->add_flag(
      "--require-nearest", o->require_nearest,
      "Exit 1 also when a legal output is not the correctly rounded code (not_nearest > 0): "
      "the check of a correct* architecture");
  sub->add_option("--plot-n", o->psi_ns, "n values for the error-against-psi plot")
      ->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress on stderr");
  add_arch_option(sub, o->arch, "Architecture")->capture_default_str();
  sub->add_option(
         "--checkpoint-every", o->checkpoint_every,
         "Seconds between writes of the partial result to OUT/checkpoint.json (removed when "
         "the report is written); SIGINT and SIGTERM write a last one and exit with code " +
             std::to_string(kExitCheckpointed) + ". 0: no checkpoint")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  sub->add_flag("--resume", o->resume,
                "Continue from OUT/checkpoint.json when it is there (else start from the first n "
                "code); one of other options or another build of brdfsim is refused (exit code 2)");
  add_gate_options(*sub, o->gates);
  return [o] {
    if (o->resume && o->checkpoint_every == 0)
      throw InputError("--resume needs --checkpoint-every above 0");
    const arch::Config& info = arch_option(o->arch);
    sim::SweepConfig cfg = sim::sweep_config(info);
    if (o->gates.on() && !o->golden_only) cfg.make_unit = gate_factory(o->gates, info, !o->quiet);
    try {
      cfg.shard = sim::parse_shard(o->shard);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--shard: ") + e.what());
    }
    cfg.n_codes = sim::shard_codes(parse_n_codes(o->n), cfg.shard);
    if (cfg.n_codes.empty()) throw InputError("--shard " + o->shard + " selects no n code");
    if (info.cos_width == kCos.width) {
      std::tie(cfg.cos_lo, cfg.cos_hi) = parse_cos_range(o->cos);
    } else if (o->cos != "all") {
      // sweep_config() set the whole range of the architecture's own input format.
      throw InputError("--cos " + o->cos + ": " + o->arch + " takes " +
                       std::to_string(info.cos_width) +
                       "-bit cos codes; only --cos all is supported for it");
    }
    std::vector<int> psi_ns;
    for (std::uint32_t n : parse_n_codes(o->psi_ns)) psi_ns.push_back(static_cast<int>(n));
    cfg.threads = o->threads;
    cfg.rtl = !o->golden_only;
    cfg.progress = !o->quiet;
    const std::string json_path = o->json.empty() ? o->out + "/sweep.json" : o->json;
    // Fail on an unwritable report path before spending the sweep's time (and, for --json,
    // before creating the --out directory, so a refused run leaves nothing behind).
    if (!o->json.empty()) util::check_writable(json_path);
    util::ensure_dir(o->out);
    util::check_writable(json_path);
    const std::string checkpoint = o->out + "/checkpoint.json";
    if (o->checkpoint_every > 0) util::check_writable(checkpoint);
    sim::SweepResult r = o->checkpoint_every > 0
                             ? sim::run_checkpointed(cfg, {checkpoint, o->checkpoint_every,
                                                           o->resume, true, kExitCheckpointed})
                             : sim::run_sweep(cfg);
    if (o->gates.on() && !o->golden_only) r.engine = o->gates.engine_name();
    util::write_file_atomic(json_path, sim::sweep_to_json(r).dump(1) + "\n");
    util::write_file_atomic(o->out + "/per_n.csv", sim::per_n_csv(r));
    if (o->checkpoint_every > 0) sim::remove_checkpoint(checkpoint);  // the report supersedes it
    if (!o->no_plots) sim::write_sweep_plots(r, psi_ns, o->out, info.eval);
    std::cout << "architecture: " << info.name << "\n";
    std::cout << sim::summary_table(r);
    std::cout << "\nreport: " << json_path << ", " << o->out << "/per_n.csv"
              << (o->no_plots ? "" : ", " + o->out + "/error_vs_n.png, error_vs_psi.png") << "\n";
    if (r.mismatches != 0) {
      std::cout << "\n" << sim::mismatch_listing(r);
      return 1;
    }
    if (o->require_nearest && r.not_nearest() != 0) {
      std::cout << "\n"
                << r.not_nearest() << " outputs are not the nearest code (--require-nearest)\n";
      return 1;
    }
    return 0;
  };
}

}  // namespace brdf::cli
