// Where and when a result was measured: every JSON report a results page reads (sweep, bench,
// trade-off, scene, formal, mutation, design) carries this object as "provenance", and
// `brdfsim docs` stamps each table with it.
#pragma once

#include <nlohmann/json.hpp>

namespace brdf::util {

/// {commit, host, cpu, threads, date}: the source tree's `git describe --always --dirty` (the
/// configure-time value when git or the tree is gone, "unknown" without either), the host name,
/// the CPU model of /proc/cpuinfo, the hardware threads and the current UTC time (ISO 8601).
/// Commit, host and CPU are looked up once per process.
nlohmann::ordered_json provenance();

}  // namespace brdf::util
