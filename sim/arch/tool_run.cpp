#include "sim/arch/tool_run.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

namespace brdf::sim::tradeoff {
namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

const char* const kSynthDone = "brdfsim-synth-done";

CmdResult run_cmd(const std::string& cmd) {
  CmdResult r;
  const auto t0 = Clock::now();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  bool line_start = true;
  const std::string marker = std::string(kSynthDone) + "\n";
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) {
    if (line_start && marker == buf.data()) r.marker_s = seconds_since(t0);
    r.out += buf.data();
    line_start = r.out.back() == '\n';
  }
  r.rc = ::pclose(p);
  r.total_s = seconds_since(t0);
  return r;
}


}  // namespace brdf::sim::tradeoff
