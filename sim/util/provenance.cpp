#include "sim/util/provenance.hpp"

#include <unistd.h>

#include <ctime>
#include <exception>
#include <fstream>
#include <string>
#include <thread>

#include "sim/util/process.hpp"

namespace brdf::util {
namespace {

// At run time, not only at configure time: a build reused across commits would stamp the old one.
// Never throws: a report at the end of a long run must not be lost to a missing shell or git.
std::string commit() {
  try {
    const CmdResult r = run_cmd("git -C " + shell_quote(BRDF_SOURCE_DIR) +
                                " describe --always --dirty 2>/dev/null");
    const std::string out = r.out.substr(0, r.out.find('\n'));
    if (r.status == 0 && !out.empty()) return out;
  } catch (const std::exception&) {
  }
  return std::string(BRDF_BUILD_COMMIT).empty() ? "unknown" : BRDF_BUILD_COMMIT;
}

std::string host() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

std::string cpu() {
  std::ifstream in("/proc/cpuinfo");
  const std::string key = "model name";
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, key.size(), key) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

nlohmann::ordered_json provenance() {
  static const std::string c = commit(), h = host(), p = cpu();
  return {{"commit", c},
          {"host", h},
          {"cpu", p},
          {"threads", std::thread::hardware_concurrency()},
          {"date", utc_now()}};
}

}  // namespace brdf::util
