// brdfsim formal: the stream contract of every configuration's top proven by k-induction
// (sim/flow/formal.hpp; the properties are in rtl/common/brdf_unit.sv).
#include <iostream>
#include <thread>

#include "sim/cli/command.hpp"
#include "sim/flow/formal.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_formal(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "formal",
      "Proves brdf_unit's stream contract for each configuration with Yosys and yosys-smtbmc: P1 a "
      "waiting result is stable, P2 in_ready_o == !out_valid_o || out_ready_i, P3 the latency with "
      "out_ready_i held, P4 no loss, duplication or reordering (a tracked transfer the solver "
      "picks "
      "leaves once, in order, with its tag), P5 no valid or non-zero output during and after "
      "reset. "
      "BMC, then k-induction, then every cover statement reached. Arithmetic is cut (free "
      "$mul/$div "
      "outputs). Writes OUT/formal.json, OUT/formal.txt and per configuration the model, the logs "
      "and any counterexample VCD. Exits 1 when a property fails.");
  auto o = std::make_shared<sim::formal::Options>();
  o->out = "results/formal";
  o->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto archs = std::make_shared<std::string>("all");
  add_arch_option(sub, *archs, "Comma-separated configurations, or all")->capture_default_str();
  sub->add_option("--depth", o->depth, "BMC and induction steps (0: latency + 4 each)")
      ->capture_default_str()
      ->check(CLI::Range(0, 200));
  sub->add_option("--out", o->out, "Output directory")->capture_default_str();
  sub->add_option("--rtl-dir", o->rtl_dir,
                  "The rtl/ folder to prove (default: this build's sources)");
  sub->add_option("--solver", o->solver, "yosys-smtbmc solver")->capture_default_str();
  sub->add_option("--jobs", o->jobs, "Configurations proven at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  return [o, archs] {
    o->archs.clear();
    if (*archs == "all") {
      for (const auto& a : arch::all()) o->archs.push_back(&a);
    } else {
      for (const std::string& name : arch_list(*archs)) o->archs.push_back(&arch_option(name));
    }
    if (o->archs.empty()) throw InputError("--arch '" + *archs + "' names no configuration");
    if (!o->rtl_dir.empty() && !util::exists(o->rtl_dir + "/brdf.f")) {
      throw InputError("--rtl-dir: no brdf.f in '" + o->rtl_dir + "'");
    }
    util::ensure_dir(o->out);
    util::check_writable(o->out + "/formal.json");
    const auto results =
        sim::formal::run(*o, [](const std::string& line) { std::cerr << line << "\n"; });
    util::write_file_atomic(o->out + "/formal.json", sim::formal::to_json(*o, results));
    const std::string table = sim::formal::to_table(results);
    util::write_file_atomic(o->out + "/formal.txt", table);
    std::cout << table << "report: " << o->out << "/formal.json, formal.txt\n";
    for (const auto& r : results) {
      if (!r.proven()) return 1;
    }
    return 0;
  };
}

}  // namespace brdf::cli
