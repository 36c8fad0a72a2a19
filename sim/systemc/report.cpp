#include "sim/systemc/report.hpp"

#include <cstdio>
#include <sstream>

namespace brdf::sc {

nlohmann::json RunReport::to_json() const {
  nlohmann::json j;
  j["config"] = {{"source", source},
                 {"label", label},
                 {"seed", seed},
                 {"units", units},
                 {"dispatch", dispatch},
                 {"source_rate", rate},
                 {"in_fifo_depth", in_fifo_depth},
                 {"unit_fifo_depth", unit_fifo_depth},
                 {"stall", stall},
                 {"gap", gap},
                 {"clock_mhz", clock_mhz},
                 {"period_ps", period_ps}};
  j["transactions"] = transactions;
  j["sent"] = sent;
  j["accepted"] = accepted;
  j["delivered"] = delivered;
  j["mismatches"] = mismatches;
  j["lost"] = lost;
  j["duplicated"] = duplicated;
  j["out_of_order"] = out_of_order;
  j["timed_out"] = timed_out;
  j["pass"] = pass();
  j["cycles"] = cycles;
  j["stall_cycles"] = stall_cycles;
  j["source_blocked_cycles"] = source_blocked_cycles;
  j["dispatch_blocked_cycles"] = dispatch_blocked_cycles;
  j["unit_starved_cycles"] = unit_starved_cycles;
  j["gap_cycles"] = gap_cycles;
  j["latency_cycles"] = {{"min", latency_min}, {"mean", latency_mean}, {"max", latency_max}};
  j["delivered_per_unit"] = delivered_per_unit;
  j["throughput"] = {{"results_per_cycle", results_per_cycle()},
                     {"results_per_simulated_s", results_per_sim_s()}};
  j["simulated_s"] = simulated_s;
  j["wall_s"] = wall_s;
  j["elaboration_wall_s"] = elaboration_wall_s;
  j["results_per_wall_s"] = results_per_wall_s();
  j["cycles_per_wall_s"] = cycles_per_wall_s();
  return j;
}

std::string RunReport::to_text() const {
  std::ostringstream o;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "brdf_sc_pipeline: %s, %u unit%s (%s), source rate %u/clk, stall %.3g, gap %.3g, "
                "seed %llu, clock %.6g MHz\n",
                source.c_str(), units, units == 1 ? "" : "s", dispatch.c_str(), rate, stall, gap,
                (unsigned long long)seed, clock_mhz);
  o << buf;
  std::snprintf(buf, sizeof buf,
                "  transactions %llu: delivered %llu, mismatches %llu, lost %llu, duplicated "
                "%llu, out of order %llu%s\n",
                (unsigned long long)transactions, (unsigned long long)delivered,
                (unsigned long long)mismatches, (unsigned long long)lost,
                (unsigned long long)duplicated, (unsigned long long)out_of_order,
                timed_out ? " (watchdog: the pipeline stopped moving)" : "");
  o << buf;
  std::snprintf(buf, sizeof buf,
                "  cycles %llu, stall cycles %llu (unit-cycles), source blocked %llu, unit starved "
                "%llu (unit-cycles), latency %llu..%llu (mean %.2f)\n",
                (unsigned long long)cycles, (unsigned long long)stall_cycles,
                (unsigned long long)source_blocked_cycles, (unsigned long long)unit_starved_cycles,
                (unsigned long long)latency_min, (unsigned long long)latency_max, latency_mean);
  o << buf;
  std::snprintf(buf, sizeof buf,
                "  throughput %.4f results/cycle = %.4g results/s simulated\n"
                "  %s: %llu fragments in %.6g ms at %.6g MHz, %u unit%s\n"
                "  wall %.3f s (elaboration %.3f s): %.4g results/s, %.4g cycles/s\n",
                results_per_cycle(), results_per_sim_s(), label.c_str(),
                (unsigned long long)transactions, simulated_s * 1e3, clock_mhz, units,
                units == 1 ? "" : "s", wall_s, elaboration_wall_s, results_per_wall_s(),
                cycles_per_wall_s());
  o << buf;
  o << "  result: " << (pass() ? "PASS" : "FAIL") << "\n";
  return o.str();
}

}  // namespace brdf::sc
