// The knob figures of `brdfsim tradeoff`: how the error of exp2log2 falls as each knob (table
// sizes, fraction bits, input width) grows, and where the input's own quantisation, not the
// architecture, sets the floor.
//
// Series are found, not listed: for each knob, the rows of one family that agree on every other
// knob form a series, and the largest such group (at least three rows) is drawn. Adding a
// configuration line to model/arch_manifest.def is enough to extend a curve.
#pragma once

#include <string>
#include <vector>

#include "sim/flow/tradeoff.hpp"

namespace brdf::sim::tradeoff {

/// One knob's series: the varied knob, the rows in increasing knob value.
struct KnobSeries {
  std::string knob;
  std::vector<const Row*> rows;
};

/// Every knob series of the rows (see above), in the order the knobs first appear.
std::vector<KnobSeries> knob_series(const std::vector<Row>& rows);

/// DIR/knobs.png (max abs and rms against each knob) and, when the input width varies,
/// DIR/input_width.png (error against n per input width, against the continuous cos, with the
/// floor an ideal unit reaches). Nothing is drawn when no row has knobs.
void write_knob_plots(const std::vector<Row>& rows, const std::string& dir);

/// A markdown section with one table per knob series.
std::string knob_markdown(const std::vector<Row>& rows);

}  // namespace brdf::sim::tradeoff
