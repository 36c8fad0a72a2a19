// brdfsim bench: how close the exhaustive co-simulation runs to its limit, measured in one run on
// one machine: the golden model alone, the Verilated co-simulation, the SystemC pipeline on a
// slice, and Icarus Verilog on a slice, with the ratios the targets are stated in.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "model/formats.hpp"
#include "model/golden.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/io.hpp"
#include "sim/sweep.hpp"

namespace brdf::cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

sim::SweepResult timed_sweep(bool rtl, unsigned threads, const std::vector<std::uint32_t>& ns,
                             bool pow_per_vector = false) {
  sim::SweepConfig cfg;
  cfg.n_codes = ns;
  cfg.rtl = rtl;
  cfg.threads = threads;
  cfg.progress = false;
  cfg.ref_pow_per_vector = pow_per_vector;
  return sim::run_sweep(cfg);
}

std::vector<std::uint32_t> codes(std::uint32_t lo, std::uint32_t hi) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t n = lo; n <= hi; ++n) v.push_back(n);
  return v;
}

// Runs a shell command, returning its exit status and wall time.
std::pair<int, double> run_timed(const std::string& cmd) {
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  return {rc, seconds_since(t0)};
}

// Icarus on `count` random vectors through tests/rtl/brdf_unit_tb.sv; returns the vvp wall time
// (compilation excluded) or a negative value when Icarus is unavailable or fails.
double icarus_seconds(std::uint64_t count, const std::string& work) {
  ensure_dir(work);
  std::mt19937_64 rng(2024);
  std::ofstream hex(work + "/vectors.hex");
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint32_t c = static_cast<std::uint32_t>(rng() & 0xffff);
    const std::uint32_t n = static_cast<std::uint32_t>(rng() % kNCodes);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%07x\n", (c << 10) | n);
    hex << buf;
  }
  hex.close();
  const std::string src = BRDF_SOURCE_DIR;
  const std::string compile = "cd " + src + "/rtl && iverilog -g2012 -o " + work + "/tb.vvp -s brdf_unit_tb $(grep -v '^#' brdf.f) " +
                              src + "/tests/rtl/brdf_unit_tb.sv";
  if (run_timed(compile).first != 0) return -1;
  const auto [rc, s] = run_timed("vvp -n " + work + "/tb.vvp +vectors=" + work + "/vectors.hex +count=" +
                                 std::to_string(count) + " +out=" + work + "/out.txt > /dev/null");
  return rc == 0 ? s : -1;
}

}  // namespace

Runner add_bench(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "bench",
      "Benchmark the exhaustive sweep against its limits, in one run: golden model alone, "
      "Verilated co-simulation, SystemC pipeline (slice), Icarus Verilog (slice, extrapolated); "
      "prints the ratios. Figures, not pass/fail: the machine may be shared.");
  struct Opts {
    std::string json, systemc, work = "bench-work";
    std::uint64_t icarus_vectors = 1000000, systemc_vectors = 1000000;
    bool skip_icarus = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--json", o->json, "Write the figures as JSON here");
  sub->add_option("--icarus-vectors", o->icarus_vectors, "Vectors for the Icarus slice")
      ->check(CLI::Range(1000, 10000000))
      ->capture_default_str();
  sub->add_flag("--skip-icarus", o->skip_icarus, "Leave Icarus out");
  sub->add_option("--systemc", o->systemc,
                  "The SystemC pipeline executable (default: next to brdfsim, if built)");
  sub->add_option("--systemc-vectors", o->systemc_vectors, "Transactions for the SystemC slice")
      ->check(CLI::Range(1000, 100000000))
      ->capture_default_str();
  sub->add_option("--work", o->work, "Scratch directory")->capture_default_str();
  return [o] {
    if (!o->json.empty()) check_writable(o->json);
    ensure_dir(o->work);
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const auto all = codes(0, kNCodes - 1);
    const double vectors = double(all.size()) * 65536.0;
    nlohmann::ordered_json j;
    j["machine"] = {{"hardware_threads", hw}};

    std::cerr << "bench: golden-only sweep, all codes, " << hw << " threads...\n";
    const auto g = timed_sweep(false, hw, all);
    std::cerr << "bench: co-simulation sweep, all codes, " << hw << " threads...\n";
    const auto c = timed_sweep(true, hw, all);
    // A slice for the single-thread and per-technique figures.
    const auto slice = codes(1, 128);
    const double slice_vectors = double(slice.size()) * 65536.0;
    std::cerr << "bench: slices (128 n codes): one thread, pow per vector...\n";
    const auto c1 = timed_sweep(true, 1, slice);
    const auto g1 = timed_sweep(false, 1, slice);
    const auto g1pow = timed_sweep(false, 1, slice, true);

    j["vectors"] = c.vectors;
    j["mismatches"] = c.mismatches;
    j["golden_s"] = g.wall_s;
    j["cosim_s"] = c.wall_s;
    j["golden_mvps"] = vectors / g.wall_s / 1e6;
    j["cosim_mvps"] = vectors / c.wall_s / 1e6;
    j["ratio_cosim_golden"] = c.wall_s / g.wall_s;
    j["cosim_1thread_mvps"] = slice_vectors / c1.wall_s / 1e6;
    j["thread_scaling"] = (vectors / c.wall_s) / (slice_vectors / c1.wall_s);
    j["golden_1thread_series_mvps"] = slice_vectors / g1.wall_s / 1e6;
    j["golden_1thread_pow_mvps"] = slice_vectors / g1pow.wall_s / 1e6;
    j["series_speedup"] = g1pow.wall_s / g1.wall_s;

    double icarus_mvps = 0;
    if (!o->skip_icarus) {
      std::cerr << "bench: Icarus, " << o->icarus_vectors << " vectors...\n";
      const double s = icarus_seconds(o->icarus_vectors, std::filesystem::absolute(o->work).string() + "/icarus");
      if (s > 0) {
        icarus_mvps = double(o->icarus_vectors) / s / 1e6;
        j["icarus_vectors"] = o->icarus_vectors;
        j["icarus_s"] = s;
        j["icarus_mvps"] = icarus_mvps;
        j["icarus_full_sweep_s_extrapolated"] = vectors / (icarus_mvps * 1e6);
        j["ratio_icarus"] = (vectors / c.wall_s / 1e6) / icarus_mvps;
      } else {
        j["icarus_error"] = "iverilog/vvp failed or missing";
      }
    }
    std::string sc = o->systemc;
    if (sc.empty()) {
      const auto guess = std::filesystem::path(BRDF_BINARY_DIR) / "sim/systemc/brdf_sc_pipeline";
      if (std::filesystem::exists(guess)) sc = guess.string();
    }
    if (!sc.empty()) {
      std::cerr << "bench: SystemC pipeline, " << o->systemc_vectors << " transactions...\n";
      const auto [rc, s] = run_timed("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1 " + sc + " --transactions " + std::to_string(o->systemc_vectors) +
                                     " --stall 0 --gap 0 > /dev/null");
      if (rc == 0) {
        j["systemc_vectors"] = o->systemc_vectors;
        j["systemc_s"] = s;
        j["systemc_mvps"] = double(o->systemc_vectors) / s / 1e6;
        j["ratio_cosim_systemc"] = (vectors / c.wall_s) / (double(o->systemc_vectors) / s);
      } else {
        j["systemc_error"] = "exit status " + std::to_string(rc);
      }
    }
    j["targets"] = {{"full_sweep_within_2s", c.wall_s <= 2.0},
                    {"cosim_within_3x_golden", c.wall_s <= 3.0 * g.wall_s},
                    {"icarus_100x", icarus_mvps > 0 && (vectors / c.wall_s / 1e6) >= 100 * icarus_mvps}};

    std::printf("%-44s %10s %12s\n", "measurement", "wall s", "M vectors/s");
    std::printf("%-44s %10.2f %12.1f\n", "golden model only, full sweep", g.wall_s, vectors / g.wall_s / 1e6);
    std::printf("%-44s %10.2f %12.1f\n", "co-simulation (RTL + golden), full sweep", c.wall_s, vectors / c.wall_s / 1e6);
    std::printf("%-44s %10.2f %12.1f\n", "co-simulation, 1 thread, 128 n", c1.wall_s, slice_vectors / c1.wall_s / 1e6);
    std::printf("%-44s %10.2f %12.1f\n", "golden, 1 thread, 128 n, PowSeries", g1.wall_s, slice_vectors / g1.wall_s / 1e6);
    std::printf("%-44s %10.2f %12.1f\n", "golden, 1 thread, 128 n, pow per vector", g1pow.wall_s, slice_vectors / g1pow.wall_s / 1e6);
    if (j.contains("icarus_s")) {
      std::printf("%-44s %10.2f %12.3f\n", "Icarus Verilog, random slice", j["icarus_s"].get<double>(), icarus_mvps);
    }
    if (j.contains("systemc_s")) {
      std::printf("%-44s %10.2f %12.2f\n", "SystemC pipeline, random slice", j["systemc_s"].get<double>(),
                  j["systemc_mvps"].get<double>());
    }
    std::printf("\nco-simulation / golden-only: %.2fx (target <= 3x)\n", c.wall_s / g.wall_s);
    std::printf("full sweep: %.2f s (target <= 2 s), %llu mismatches\n", c.wall_s,
                static_cast<unsigned long long>(c.mismatches));
    if (icarus_mvps > 0) std::printf("Verilator / Icarus: %.0fx (target >= 100x)\n", j["ratio_icarus"].get<double>());
    if (j.contains("ratio_cosim_systemc")) {
      std::printf("C++ harness / SystemC: %.1fx\n", j["ratio_cosim_systemc"].get<double>());
    }
    std::printf("PowSeries instead of pow per vector: %.2fx faster golden sweep\n", g1pow.wall_s / g1.wall_s);
    if (!o->json.empty()) write_file_atomic(o->json, j.dump(2) + "\n");
    return c.mismatches == 0 ? 0 : 1;
  };
}

}  // namespace brdf::cli
