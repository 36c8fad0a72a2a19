// The trade-off's cache (sim/flow/tradeoff_cache.hpp) is shared by every --out and by
// concurrent runs: an equal key must hit, a changed key must miss and run the tool again, and
// a failure must be kept as a failure.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "sim/flow/tradeoff_cache.hpp"
#include "sim/util/fs.hpp"

using namespace brdf::sim::tradeoff;

namespace {
std::string fresh_dir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() / name).string();
  std::filesystem::remove_all(dir);
  brdf::util::ensure_dir(dir);
  return dir;
}
}  // namespace

TEST_CASE("an equal key hits the tool cache and a changed key misses", "[arch][cache]") {
  const std::string dir = fresh_dir("brdfsim_test_tool_cache");
  // The command counts its own runs in a file: a hit must not run it.
  const std::string runs = dir + "/runs";
  const std::string cmd = "echo ran >> " + runs + " && echo result-text";
  const ToolRun first = run_tool(dir, "t", "rtl text A", cmd);
  CHECK_FALSE(first.cached);
  CHECK(first.ok);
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

TEST_CASE("a failed tool run is cached as a failure", "[arch][cache]") {
  const std::string dir = fresh_dir("brdfsim_test_tool_cache_fail");
  const ToolRun bad = run_tool(dir, "t", "k", "echo partial; exit 3");
  CHECK_FALSE(bad.ok);
  CHECK(bad.text.find("partial") != std::string::npos);
  const ToolRun hit = run_tool(dir, "t", "k", "echo partial; exit 3");
  CHECK(hit.cached);
  CHECK_FALSE(hit.ok);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the tool key holds the tool versions and the cache follows XDG_CACHE_HOME", "[arch][cache]") {
  CHECK(tool_versions().find("Yosys") != std::string::npos);
  CHECK(tool_versions().find("nextpnr-ice40") != std::string::npos);
  CHECK(self_hash().size() == 16);
  const char* old = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  CHECK(brdf::util::cache_root() == "/x/cache/brdfsim");
  ::unsetenv("XDG_CACHE_HOME");
  CHECK(brdf::util::cache_root().find("/cache") != std::string::npos);
  if (old) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}
