#include "sim/sweep_merge.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/sweep_report.hpp"
#include "sim/util/error.hpp"

namespace brdf::sim {

SweepResult merge_shard_reports(const std::vector<ShardReport>& shards) {
  SweepResult all;
  std::string first_path;  // the file whose architecture the others must share
  for (const ShardReport& s : shards) {
    SweepResult r;
    try {
      r = sweep_from_json(nlohmann::json::parse(s.text));
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError("'" + s.path + "' is not valid JSON (truncated?): " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError("'" + s.path + "': " + e.what());
    }
    if (first_path.empty()) {
      all = r;
      first_path = s.path;
      continue;
    }
    if (r.arch != all.arch) {  // merge() refuses it too; this names both files
      throw InputError("cannot merge sweeps of different architectures: '" + first_path +
                       "' is arch '" + all.arch + "', '" + s.path + "' is arch '" + r.arch + "'");
    }
    try {
      all.merge(r);
    } catch (const std::invalid_argument& e) {
      throw InputError("cannot merge '" + s.path + "': " + e.what());
    }
  }
  return all;
}

}  // namespace brdf::sim
