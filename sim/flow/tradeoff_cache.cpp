#include "sim/flow/tradeoff_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <regex>

#include "sim/flow/template.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {
namespace {

const char* const kFailed = "FAILED\n";
const char* const kFailedCode = "command failed (";  // the next line of a failed run: its exit code
const char* const kTime = "brdfsim-time:";

// The exit code a cache entry records: 0 unless it starts with kFailed, then the code on the
// line after it (-1 where that line does not hold one).
int recorded_exit_code(const std::string& text) {
  const std::size_t failed = std::char_traits<char>::length(kFailed);
  const std::size_t at = failed + std::char_traits<char>::length(kFailedCode);
  if (text.compare(0, failed, kFailed) != 0) return 0;
  if (text.compare(failed, at - failed, kFailedCode) != 0) return -1;
  const std::size_t close = text.find(')', at);
  const std::string code = text.substr(at, close == std::string::npos ? 0 : close - at);
  if (code.empty() || code.find_first_not_of("-0123456789") != std::string::npos) return -1;
  return std::stoi(code);
}

std::string first_line(const std::string& cmd) {
  const std::string out = util::run_cmd(cmd + " 2>&1").out;
  return out.substr(0, out.find('\n'));
}

}  // namespace

const std::string& tool_versions() {
  static const std::string v =
      first_line("yosys -V") + "\n" + first_line("nextpnr-ice40 --version");
  return v;
}

std::string entry_path(const std::string& dir, const std::string& tag, const std::string& key) {
  return dir + "/" + tag + "-" + util::hash_hex(key) + ".json";
}

std::string tool_path(const std::string& dir, const std::string& tag, const std::string& key) {
  return dir + "/" + tag + "-" + util::hash_hex(tool_versions() + "\n" + key) + ".log";
}

std::string script_beside(const std::string& log, const std::string& script,
                          const std::string& ext) {
  const std::string stem = log.size() > 4 && log.compare(log.size() - 4, 4, ".log") == 0
                               ? log.substr(0, log.size() - 4)
                               : log;
  const std::filesystem::path path = std::filesystem::absolute(stem + ext);
  util::ensure_dir(path.parent_path().string());
  return write_script(path.string(), script);
}

ToolRun run_tool(const std::string& dir, const std::string& tag, const std::string& key,
                 const std::string& cmd, bool refresh) {
  ToolRun c;
  c.path = tool_path(dir, tag, key);
  std::string text;
  if (!refresh && util::exists(c.path)) {
    text = util::read_file(c.path);
    c.cached = true;
  } else {
    const util::CmdResult r = util::run_cmd(cmd + " 2>&1");
    char times[64];
    std::snprintf(times, sizeof times, "%s total_s=%.3f\n", kTime, r.total_s);
    std::string out = r.out;
    if (!out.empty() && out.back() != '\n') out += '\n';
    const std::string code = std::to_string(r.exit_code());
    const std::string head =
        r.status == 0 ? "" : kFailed + (kFailedCode + code + "): " + cmd + "\n");
    text = head + out + times;
    util::write_file_atomic(c.path, text);
  }
  c.exit_code = recorded_exit_code(text);
  const std::regex tre(std::string(kTime) + R"( total_s=([0-9.]+))");
  std::smatch m;
  if (std::regex_search(text, m, tre)) c.total_s = std::stod(m[1]);
  c.text = std::move(text);
  return c;
}

}  // namespace brdf::sim::tradeoff
