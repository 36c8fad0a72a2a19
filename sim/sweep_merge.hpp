// The join of sweep shard reports (`brdfsim merge`): each shard's JSON read back, checked to be
// of one architecture and joined exactly (SweepResult::merge), so a sweep spread over processes
// or machines gives the report of one run.
#pragma once

#include <string>
#include <vector>

#include "sim/sweep.hpp"

namespace brdf::sim {

/// One shard's report: the file it came from (named in errors) and its text.
struct ShardReport {
  std::string path;
  std::string text;
};

/// Joins `shards` in order into one result: its arch every shard's, its provenance the first
/// shard's (where the shards ran, not where they merged). InputError naming the file for a
/// report that is not JSON, lacks a field, is of another architecture than the first, or covers
/// vectors another shard covers.
SweepResult merge_shard_reports(const std::vector<ShardReport>& shards);

}  // namespace brdf::sim
