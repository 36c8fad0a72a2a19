// The cache of `brdfsim tradeoff`: tool runs (Yosys, nextpnr) and sweeps, shared by every
// output folder, so a second run into a new --out costs only the reading of files.
//
// An entry is a file DIR/<tag>-<key hash>.<ext>. The key text is given by the caller and must
// hold everything that changes the result: for a tool run the text of every RTL file and
// generated harness, the script with its paths made canonical (the folders of this checkout and
// of --out do not change a netlist), and tool_versions(); for a sweep util::self_exe_hash() (every
// Verilated model and golden model is in the executable) and the sweep's slice. A failed
// tool run is kept too (a design that does not fit stays not fitting until its key changes).
// Entries are written through a rename, so concurrent runs on one cache never see half a file.
#pragma once

#include <optional>
#include <string>

namespace brdf::sim::tradeoff {

/// `yosys -V` and `nextpnr-ice40 --version`, run once per process: part of every tool key.
const std::string& tool_versions();

struct ToolRun {
  std::string text;   ///< the command's output (stdout and stderr)
  int exit_code = 0;  ///< the command's exit code (-1: killed by a signal), cached with its output
  bool ok() const { return exit_code == 0; }
  bool cached = false;
  std::optional<double> total_s;  ///< wall s of the run that filled the cache
  std::string path;               ///< the cache file
};

/// The cache file of a tool run: DIR/<tag>-<hash of tool_versions() and key>.log.
std::string tool_path(const std::string& dir, const std::string& tag, const std::string& key);

/// Writes `script` beside the tool log `log` (its ".log" replaced by `ext`) and returns its
/// absolute path: the file a run's command gives the tool, and the one that reruns it by hand.
std::string script_beside(const std::string& log, const std::string& script,
                          const std::string& ext = ".ys");

/// Output of `cmd`, from tool_path() when present (unless `refresh`), else run now (stderr
/// folded into stdout) and stored. `key` must not depend on paths that do not change the
/// result (see above).
ToolRun run_tool(const std::string& dir, const std::string& tag, const std::string& key,
                 const std::string& cmd, bool refresh = false);

/// The cache file of a result that is not a tool's output (a sweep): DIR/<tag>-<hash>.json.
std::string entry_path(const std::string& dir, const std::string& tag, const std::string& key);

}  // namespace brdf::sim::tradeoff
