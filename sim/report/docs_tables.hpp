// The tables and number formats of the results pages (sim/report/docs_pages.hpp): each table
// is built from named JSON files of the data folder only, so a page follows its data.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/report/docs_pages.hpp"

namespace brdf::sim::docs {

struct Table {
  std::vector<std::string> sources;  ///< the data files it read, for the stamp
  std::string markdown;              ///< header, rule and rows, each line ending in '\n'
};

/// Table `name` built from `data`; InputError for an unknown name (listing the known ones) or a
/// missing file or field.
Table build_table(const std::string& name, Data& data);

/// The line above every table: where and when its sources were measured, from their
/// "provenance" objects (distinct ones listed once; files without one are named as such).
std::string stamp(const std::vector<std::string>& sources, Data& data);

/// `v` printed by `fmt` (see docs_pages.hpp); InputError for a bad format or a value of the
/// wrong type. null prints as "-".
std::string format_value(const nlohmann::json& v, const std::string& fmt);

}  // namespace brdf::sim::docs
