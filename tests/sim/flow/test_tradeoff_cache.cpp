// The trade-off's cache (sim/flow/tradeoff_cache.hpp) is shared by every --out and by
// concurrent runs: an equal key must hit, a changed key must miss and run the tool again, and
// a failure must be kept as a failure.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/flow/tradeoff_cache.hpp"
#include "sim/util/fs.hpp"

using namespace brdf::sim::tradeoff;

namespace {
std::string fresh_dir(const std::string& name) {
  // Per process: two checkouts' tests may run at once.
  const std::string dir =
      (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  brdf::util::ensure_dir(dir);
  return dir;
}
}  // namespace

TEST_CASE("an equal key hits the tool cache and a changed key misses", "[flow][cache]") {
  const std::string dir = fresh_dir("brdfsim_test_tool_cache");
  // The command counts its own runs in a file: a hit must not run it.
  const std::string runs = dir + "/runs";
  const std::string cmd = "echo ran >> " + runs + " && echo result-text";
  const ToolRun first = run_tool(dir, "t", "rtl text A", cmd);
  CHECK_FALSE(first.cached);
  CHECK(first.ok());
  CHECK(first.text.find("result-text") != std::string::npos);
  REQUIRE(first.total_s);

  const ToolRun again = run_tool(dir, "t", "rtl text A", cmd);
  CHECK(again.cached);
  CHECK(again.text == first.text);
  CHECK(again.path == first.path);
  CHECK(brdf::util::read_file(runs) == "ran\n");

  const ToolRun changed = run_tool(dir, "t", "rtl text B", cmd);
  CHECK_FALSE(changed.cached);
  CHECK(changed.path != first.path);
  CHECK(brdf::util::read_file(runs) == "ran\nran\n");

  const ToolRun refreshed = run_tool(dir, "t", "rtl text A", cmd, true);
  CHECK_FALSE(refreshed.cached);
  CHECK(brdf::util::read_file(runs) == "ran\nran\nran\n");
  CHECK(tool_path(dir, "t", "rtl text A") == first.path);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a failed tool run is cached as a failure", "[flow][cache]") {
  const std::string dir = fresh_dir("brdfsim_test_tool_cache_fail");
  const ToolRun bad = run_tool(dir, "t", "k", "echo partial; exit 3");
  CHECK_FALSE(bad.ok());
  CHECK(bad.exit_code == 3);
  CHECK(bad.text.find("partial") != std::string::npos);
  const ToolRun hit = run_tool(dir, "t", "k", "echo partial; exit 3");
  CHECK(hit.cached);
  CHECK_FALSE(hit.ok());
  CHECK(hit.exit_code == 3);  // read back from the cache file
  std::filesystem::remove_all(dir);
}

TEST_CASE("a tool run's exit code is its own, not a number in its output", "[flow][cache]") {
  const std::string dir = fresh_dir("brdfsim_test_tool_cache_code");
  // timeout(1)'s code when the time runs out, as the ASIC step sees it, fresh and cached.
  for (int pass = 0; pass < 2; ++pass) {
    const ToolRun t = run_tool(dir, "t", "late", "timeout 0.1 sleep 5");
    CHECK(t.cached == (pass == 1));
    CHECK(t.exit_code == 124);
  }
  const ToolRun says = run_tool(dir, "t", "says", "echo 'command failed (124): not me'; exit 0");
  CHECK(says.ok());
  CHECK(says.exit_code == 0);
  const ToolRun other = run_tool(dir, "t", "other", "echo 'command failed (124)'; exit 1");
  CHECK(other.exit_code == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the tool key holds the tool versions and the cache follows XDG_CACHE_HOME",
          "[flow][cache]") {
  CHECK(tool_versions().find("Yosys") != std::string::npos);
  CHECK(tool_versions().find("nextpnr-ice40") != std::string::npos);
  const char* old = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  CHECK(brdf::util::cache_root() == "/x/cache/brdfsim");
  ::unsetenv("XDG_CACHE_HOME");
  CHECK(brdf::util::cache_root().find("/cache") != std::string::npos);
  if (old) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}
