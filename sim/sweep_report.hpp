// Sweep results as files and text: JSON (exactly mergeable), the per-n CSV, the summary table,
// the mismatch listing with the `brdfsim wave` command for each, and the error plots.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/sweep.hpp"

namespace brdf::sim {

nlohmann::ordered_json sweep_to_json(const SweepResult& r);
/// Throws std::invalid_argument naming the missing or malformed field.
SweepResult sweep_from_json(const nlohmann::json& j);

std::string per_n_csv(const SweepResult& r);

/// The summary table: totals and one row per range of n.
std::string summary_table(const SweepResult& r);

/// The first mismatches, each with the `brdfsim wave` command that reproduces it.
std::string mismatch_listing(const SweepResult& r);

/// max abs and max relative error against n; error against psi for each n of `psi_ns`
/// (recomputed from the golden model, which the sweep proved equal to the RTL).
/// eval: the golden model of the swept architecture (its error-against-psi curves).
void write_sweep_plots(const SweepResult& r, const std::vector<int>& psi_ns, const std::string& dir,
                       arch::VectorEval eval = &brdf::eval);

}  // namespace brdf::sim
