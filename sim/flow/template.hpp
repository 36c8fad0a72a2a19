// The flows' committed scripts (sim/flow/templates/): Yosys (.ys), OpenSTA (.tcl) and Verilog
// (.sv, .v) texts with @NAME@ fields, compiled into the binary at build time
// (embed_templates.cmake), so an installed brdfsim carries them too. Each flow writes the filled
// script beside its log, where `yosys -s` or `sta` reruns that one step by hand.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim {

/// A template's fields: NAME (without the @s) and its text.
using Fields = std::vector<std::pair<std::string, std::string>>;

/// sim/flow/templates/`name` as committed, except that a .ys loses its final newline: a Yosys
/// template is one command line, the very string the flows passed to `yosys -p` before it was a
/// file, and the tool caches are keyed by it. std::logic_error for an unknown name.
const std::string& template_text(const std::string& name);

/// `text` with every @NAME@ replaced by its field (in one pass: a field's text is not searched).
/// std::logic_error naming a @NAME@ no field fills, a field `text` never uses, or a field given
/// twice.
std::string fill(const std::string& text, const Fields& fields);

/// fill(template_text(name), fields), the error naming the template.
std::string fill_template(const std::string& name, const Fields& fields);

/// The files space-separated, as a tool's command line lists them.
std::string space_joined(const std::vector<std::string>& files);

/// The fields every Yosys template that reads a configuration's RTL shares: FILES (the sources,
/// space-separated, in compile order), SETS (" -set Arch 2 -set CosWidth 16": `a`'s parameters for
/// chparam) and TOP (its top module).
Fields rtl_fields(const std::vector<std::string>& files, const arch::Config& a);

/// The ABC field of the mapping templates (asic_osu018.ys with `sized`, gates_generic.ys): empty
/// (Yosys's default ABC script) but for correct, whose SAT sweeping (&fraig -x, at most 10^6
/// conflicts at a node) ran for hours on its six wide multipliers. " -script +..." then is Yosys's
/// default script of that mapping with &fraig bounded at 10^3 conflicts, as &dch's own default:
/// a pair it cannot prove in time is left unmerged, so the netlist stays equivalent.
std::string abc_script_option(const arch::Config& a, bool sized);

/// Writes a filled script to `path`, a Yosys one-liner with the newline it lacks, and returns
/// `path`.
std::string write_script(const std::string& path, const std::string& text);

}  // namespace brdf::sim
