#include "sim/sweep_merge.hpp"

#include <stdexcept>

#include "sim/sweep_report.hpp"
#include "sim/util/error.hpp"

namespace brdf::sim {
namespace {

// The report's architecture: its "arch" field, "paper" for a report from before the field was
// always written.
std::string arch_of(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("arch")) return "paper";
  if (!j["arch"].is_string()) throw std::invalid_argument("field 'arch' is not a string");
  return j["arch"].get<std::string>();
}

}  // namespace

nlohmann::ordered_json MergedSweep::to_json() const {
  auto j = sweep_to_json(result);
  j["arch"] = arch;  // as `brdfsim sweep` records it
  if (!provenance.is_null()) j["provenance"] = provenance;
  return j;
}

MergedSweep merge_shard_reports(const std::vector<ShardReport>& shards) {
  MergedSweep m;
  std::string first_path;  // the file whose architecture the others must share
  for (const ShardReport& s : shards) {
    SweepResult r;
    try {
      const nlohmann::json j = nlohmann::json::parse(s.text);
      const std::string a = arch_of(j);
      if (first_path.empty()) {
        m.arch = a;
        if (j.contains("provenance")) m.provenance = j["provenance"];
      } else if (a != m.arch) {
        throw InputError("cannot merge sweeps of different architectures: '" + first_path +
                         "' is arch '" + m.arch + "', '" + s.path + "' is arch '" + a + "'");
      }
      r = sweep_from_json(j);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError("'" + s.path + "' is not valid JSON (truncated?): " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError("'" + s.path + "': " + e.what());
    }
    try {
      if (first_path.empty()) {
        m.result = r;
      } else {
        m.result.merge(r);
      }
    } catch (const std::invalid_argument& e) {
      throw InputError("cannot merge '" + s.path + "': " + e.what());
    }
    if (first_path.empty()) first_path = s.path;
  }
  return m;
}

}  // namespace brdf::sim
