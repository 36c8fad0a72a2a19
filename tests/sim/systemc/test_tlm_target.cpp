// The TLM-2.0 target (sim/systemc/tlm_target.hpp) through its socket: the loosely timed delay is
// the cycle count of the Verilated RTL for every block size and architecture of the build, the two
// fidelities return the same results, and a malformed payload gets an error response, not a crash.
//
// SystemC elaborates once per process: one bench module holds a target of each fidelity for each
// architecture the build verilated, and Catch runs inside its SC_THREAD (targets may wait()).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <memory>
#include <random>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "sim/cli/command.hpp"
#include "sim/harness.hpp"
#include "sim/systemc/shader_core.hpp"
#include "sim/systemc/tlm_map.hpp"
#include "sim/systemc/tlm_target.hpp"

namespace {

using namespace brdf;
using brdf::sc::Fidelity;
namespace map = brdf::tlm_map;
using Socket = tlm_utils::simple_initiator_socket<sc_core::sc_module>;

constexpr double kPeriodNs = 10.0;

struct Endpoint {
  std::unique_ptr<sc::UnitTarget> target;
  std::unique_ptr<Socket> socket;
};

struct Bench : sc_core::sc_module {
  std::vector<Endpoint> ends;  // for each architecture: lt, then ca
  int argc;
  char** argv;
  int rc = 1;
  SC_HAS_PROCESS(Bench);
  Bench(const sc_core::sc_module_name& n, int c, char** v) : sc_module(n), argc(c), argv(v) {
    // The family and input-width representatives (sim/verilate.cmake): each a single-unit model.
    for (const std::string& a : cli::comma_list(BRDF_HANDSHAKE_CONFIGS)) {
      for (Fidelity f : {Fidelity::LooselyTimed, Fidelity::CycleAccurate}) {
        const std::string name = a + "_" + sc::fidelity_name(f);
        Endpoint e;
        e.target = std::make_unique<sc::UnitTarget>((name + "_t").c_str(), arch::resolve(a), f,
                                                    sc_core::sc_time(kPeriodNs, sc_core::SC_NS));
        e.socket = std::make_unique<Socket>((name + "_s").c_str());
        e.socket->bind(e.target->socket);
        ends.push_back(std::move(e));
      }
    }
    SC_THREAD(run);
    set_stack_size(64 << 20);  // Catch and the Verilated models run on this thread's stack
  }
  void run() {
    rc = Catch::Session().run(argc, argv);
    sc_core::sc_stop();
  }
};
Bench* g_bench = nullptr;

// One transport, the delay not waited out (unlike sc::transport): the status, the delay the
// target annotated and the time that passed inside it.
struct Outcome {
  tlm::tlm_response_status status;
  sc_core::sc_time delay, waited;
};
Outcome raw(Socket& s, tlm::tlm_command cmd, std::uint64_t addr, unsigned char* data, unsigned len,
            unsigned char* byte_enable = nullptr, unsigned streaming = 0) {
  tlm::tlm_generic_payload p;
  sc::set_payload(p, cmd, addr, data, len);
  if (streaming) p.set_streaming_width(streaming);
  if (byte_enable) {
    p.set_byte_enable_ptr(byte_enable);
    p.set_byte_enable_length(4);
  }
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  const sc_core::sc_time t0 = sc_core::sc_time_stamp();
  s->b_transport(p, delay);
  return {p.get_response_status(), delay, sc_core::sc_time_stamp() - t0};
}

std::uint32_t read_reg(Socket& s, std::uint64_t addr) {
  unsigned char w[4] = {};
  REQUIRE(raw(s, tlm::TLM_READ_COMMAND, addr, w, 4).status == tlm::TLM_OK_RESPONSE);
  return map::get_word(w);
}

// Writes `in` as one block; returns its time (annotated plus waited) in cycles.
std::uint64_t write_block(Socket& s, const std::vector<sim::Vector>& in) {
  std::vector<unsigned char> buf(in.size() * map::kFragmentBytes);
  for (std::size_t k = 0; k < in.size(); ++k) map::put_fragment(&buf[k * 8], in[k]);
  const Outcome o = raw(s, tlm::TLM_WRITE_COMMAND, map::kFragments, buf.data(),
                        static_cast<unsigned>(buf.size()));
  REQUIRE(o.status == tlm::TLM_OK_RESPONSE);
  return static_cast<std::uint64_t>((o.delay + o.waited) /
                                    sc_core::sc_time(kPeriodNs, sc_core::SC_NS));
}

std::vector<UnitResult> read_results(Socket& s, std::size_t count) {
  std::vector<unsigned char> buf(count * map::kResultBytes);
  REQUIRE(
      raw(s, tlm::TLM_READ_COMMAND, map::kResults, buf.data(), static_cast<unsigned>(buf.size()))
          .status == tlm::TLM_OK_RESPONSE);
  std::vector<UnitResult> out(count);
  for (std::size_t k = 0; k < count; ++k) out[k] = map::get_result(&buf[k * 8]);
  return out;
}

}  // namespace

TEST_CASE("tlm: registers give the registry's latency and II", "[tlm]") {
  for (auto& e : g_bench->ends) {
    INFO(e.target->arch().name << " " << sc::fidelity_name(e.target->fidelity()));
    CHECK(read_reg(*e.socket, map::kId) == map::kIdValue);
    CHECK(read_reg(*e.socket, map::kLatency) == unsigned(e.target->arch().latency_cycles));
    CHECK(read_reg(*e.socket, map::kIi) == unsigned(e.target->arch().initiation_interval));
    CHECK(read_reg(*e.socket, map::kMaxBlockReg) == map::kMaxBlock);
  }
}

TEST_CASE("tlm: the loosely timed delay is the RTL's cycle count; both return the same results",
          "[tlm]") {
  const std::uint64_t seed = 17;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  auto& ends = g_bench->ends;
  for (std::size_t i = 0; i < ends.size(); i += 2) {
    Socket &lt = *ends[i].socket, &ca = *ends[i + 1].socket;
    const int w = ends[i].target->arch().cos_width;
    std::uniform_int_distribution<std::int32_t> cos(-(1 << (w - 1)), (1 << (w - 1)) - 1);
    std::uniform_int_distribution<std::uint32_t> n(0, kNCodes - 1);
    for (std::size_t count : {1u, 2u, 3u, 17u, 256u, 4096u}) {
      INFO(ends[i].target->arch().name << ", block of " << count);
      std::vector<sim::Vector> in(count);
      for (auto& v : in) v = {cos(rng), n(rng)};
      const std::uint64_t lt_cycles = write_block(lt, in);
      const std::uint64_t ca_cycles = write_block(ca, in);
      CHECK(lt_cycles == ca_cycles);
      CHECK(lt_cycles >= count);
      CHECK(read_reg(ca, map::kCount) == count);
      CHECK(read_results(lt, count) == read_results(ca, count));
    }
  }
}

TEST_CASE("tlm: a malformed payload gets an error response and changes nothing", "[tlm]") {
  using tlm::TLM_READ_COMMAND, tlm::TLM_WRITE_COMMAND, tlm::TLM_IGNORE_COMMAND;
  struct Case {
    const char* what;
    tlm::tlm_command cmd;
    std::uint64_t addr;
    unsigned len;
    tlm::tlm_response_status want;
    bool byte_enable = false;
    unsigned streaming = 0;
    bool null_data = false;
  };
  const Case cases[] = {
      {"ignore command", TLM_IGNORE_COMMAND, map::kFragments, 8, tlm::TLM_COMMAND_ERROR_RESPONSE},
      {"read of FRAGMENTS", TLM_READ_COMMAND, map::kFragments, 8, tlm::TLM_COMMAND_ERROR_RESPONSE},
      {"write of RESULTS", TLM_WRITE_COMMAND, map::kResults, 8, tlm::TLM_COMMAND_ERROR_RESPONSE},
      {"write of ID", TLM_WRITE_COMMAND, map::kId, 4, tlm::TLM_COMMAND_ERROR_RESPONSE},
      {"unmapped after the registers", TLM_READ_COMMAND, map::kRegEnd, 4,
       tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"unmapped between windows", TLM_WRITE_COMMAND, map::kFragments + map::kWindowBytes, 8,
       tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"unmapped, top of the space", TLM_READ_COMMAND, ~std::uint64_t{0}, 4,
       tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"misaligned register", TLM_READ_COMMAND, map::kLatency + 2, 4,
       tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"block not at the window's start", TLM_WRITE_COMMAND, map::kFragments + 8, 8,
       tlm::TLM_ADDRESS_ERROR_RESPONSE},
      {"register read of 8 bytes", TLM_READ_COMMAND, map::kId, 8, tlm::TLM_BURST_ERROR_RESPONSE},
      {"register read of 2 bytes", TLM_READ_COMMAND, map::kId, 2, tlm::TLM_BURST_ERROR_RESPONSE},
      {"empty block", TLM_WRITE_COMMAND, map::kFragments, 0, tlm::TLM_BURST_ERROR_RESPONSE},
      {"half a fragment", TLM_WRITE_COMMAND, map::kFragments, 12, tlm::TLM_BURST_ERROR_RESPONSE},
      {"block above MAX_BLOCK", TLM_WRITE_COMMAND, map::kFragments, unsigned(map::kWindowBytes + 8),
       tlm::TLM_BURST_ERROR_RESPONSE},
      {"more results than COUNT", TLM_READ_COMMAND, map::kResults, 5 * 8,
       tlm::TLM_BURST_ERROR_RESPONSE},
      {"streaming width below the length", TLM_WRITE_COMMAND, map::kFragments, 16,
       tlm::TLM_BURST_ERROR_RESPONSE, false, 8},
      {"byte enables on a block", TLM_WRITE_COMMAND, map::kFragments, 8,
       tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, true},
      {"byte enables on a register", TLM_READ_COMMAND, map::kId, 4,
       tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, true},
      {"no data pointer", TLM_WRITE_COMMAND, map::kFragments, 8, tlm::TLM_GENERIC_ERROR_RESPONSE,
       false, 0, true},
  };
  const std::vector<sim::Vector> good = {{16384, 1}, {8192, 64}, {-5, 3}, {20000, 1023}};
  for (std::size_t i = 0; i < 2; ++i) {  // the paper's unit, both fidelities
    Socket& s = *g_bench->ends[i].socket;
    INFO(sc::fidelity_name(g_bench->ends[i].target->fidelity()));
    write_block(s, good);
    const auto before = read_results(s, good.size());
    std::vector<unsigned char> buf(map::kWindowBytes + 64, 0);
    for (std::size_t k = 0; k < good.size(); ++k) map::put_fragment(&buf[k * 8], good[k]);
    unsigned char be[4] = {0xff, 0xff, 0xff, 0xff};
    for (const Case& c : cases) {
      INFO(c.what);
      const Outcome o = raw(s, c.cmd, c.addr, c.null_data ? nullptr : buf.data(), c.len,
                            c.byte_enable ? be : nullptr, c.streaming);
      CHECK(o.status == c.want);
      CHECK(o.delay == sc_core::SC_ZERO_TIME);
      CHECK(o.waited == sc_core::SC_ZERO_TIME);
    }
    // Codes outside the ports' ranges: cos beyond 16 bits, n beyond 10 bits.
    for (const sim::Vector bad :
         {sim::Vector{40000, 1}, sim::Vector{-40000, 1}, sim::Vector{100, 1024}}) {
      INFO("fragment " << bad.cos_code << " " << bad.n_code);
      unsigned char f[8];
      map::put_fragment(f, bad);
      CHECK(raw(s, TLM_WRITE_COMMAND, map::kFragments, f, 8).status ==
            tlm::TLM_GENERIC_ERROR_RESPONSE);
    }
    CHECK(read_reg(s, map::kCount) == good.size());
    CHECK(read_results(s, good.size()) == before);
  }
}

int sc_main(int argc, char* argv[]) {
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  Bench bench("bench", argc, argv);
  g_bench = &bench;
  sc_core::sc_start();
  return bench.rc;
}
