// brdfsim merge: joins the JSON reports of sweep shards into one report, exactly (per-n
// statistics merge without rounding), so a sweep can be spread over processes or machines.
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/util/fs.hpp"
#include "sim/sweep_merge.hpp"
#include "sim/sweep_report.hpp"

namespace brdf::cli {

Runner add_merge(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "merge",
      "Join sweep shard reports (sweep --shard k/N --json FILE) into one report. Every report "
      "must be of the same architecture (its \"arch\" field; a report without one, from before "
      "the field was always written, is \"paper\"): mixing architectures exits 2.");
  struct Opts {
    std::vector<std::string> inputs;
    std::string json, csv;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("inputs", o->inputs, "Shard JSON reports")->required();
  sub->add_option("--json", o->json, "Write the merged JSON report here (default: stdout)");
  sub->add_option("--csv", o->csv, "Also write the merged per-n CSV here");
  return [o] {
    if (!o->json.empty()) util::check_writable(o->json);
    if (!o->csv.empty()) util::check_writable(o->csv);
    std::vector<sim::ShardReport> shards;
    for (const std::string& path : o->inputs) shards.push_back({path, util::read_file(path)});
    const sim::SweepResult all = sim::merge_shard_reports(shards);
    const auto merged = sim::sweep_to_json(all);
    const std::string out = merged.dump(1) + "\n";
    if (o->json.empty()) {
      std::cout << out;
    } else {
      util::write_file_atomic(o->json, out);
    }
    if (!o->csv.empty()) util::write_file_atomic(o->csv, sim::per_n_csv(all));
    std::cerr << sim::summary_table(all);
    return all.mismatches == 0 ? 0 : 1;
  };
}

}  // namespace brdf::cli
