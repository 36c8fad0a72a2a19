#include "sim/util/process.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "sim/util/timer.hpp"

namespace brdf::util {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int CmdResult::exit_code() const {
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

CmdResult run_cmd(const std::string& cmd, const std::string& marker) {
  CmdResult r;
  const Stopwatch clock;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  bool line_start = true;
  const std::string marker_line = marker + "\n";
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) {
    if (!marker.empty() && line_start && marker_line == buf.data()) r.marker_s = clock.seconds();
    r.out += buf.data();
    line_start = r.out.back() == '\n';
  }
  r.status = ::pclose(p);
  r.total_s = clock.seconds();
  return r;
}

void run_or_throw(const std::string& what, const std::string& cmd, const std::string& log) {
  const CmdResult r = run_cmd("(" + cmd + ") > " + shell_quote(log) + " 2>&1");
  if (r.exit_code() == 0) return;
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t tail = text.size() > 2000 ? text.size() - 2000 : 0;
  throw std::runtime_error(what + " failed (exit " + std::to_string(r.exit_code()) + ", log " +
                           log + "):\n" + text.substr(tail));
}

}  // namespace brdf::util
