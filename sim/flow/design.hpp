// `brdfsim design`: the cheapest unit that meets an accuracy target.
//
// The search, cheapest evidence first:
// 1. candidates(): every family that can take the input width, exp2log2 and faithful over a grid
//    of their knobs (l, e, f), the knobless families as one candidate each.
// 2. A screen: the golden model on a slice of n codes. Its max abs is a lower bound of the
//    exhaustive one, so a candidate that fails it fails the target (a sound prune).
// 3. A knob family goes on only when one of its three most accurate survivors passes the
//    exhaustive golden sweep (the slice can miss the worst n by far).
// 4. The cost model (CostFit): per family, cost ~ c0 + c1 table bits + c2 f (the datapath
//    width), least squares over the configurations whose synthesis the trade-off cache holds;
//    with fewer than three, three survivors of the screen are synthesised first. Knobless
//    candidates are measured (one synthesis each): they are their own calibration.
// 5. In predicted-cost order, the golden model's exhaustive sweep of each survivor until
//    `finalists` meet the target (the rest cost more by the model: pruned).
// 6. The finalists synthesised and placed by the trade-off's flow (run_tools); the cheapest that
//    fits (and meets --min-fmax) gets the exhaustive RTL sweep: 0 mismatches or the next one.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim::design {

/// What the golden model measured of a candidate over some n codes.
struct Accuracy {
  double max_abs = 0;             ///< against cos^n of the input code
  std::uint64_t not_nearest = 0;  ///< outputs that are not the correctly rounded code
};

struct Target {
  double max_abs = 0;    ///< the bound on the max abs error against cos^n of the input code
  bool strict = false;   ///< faithful: max abs < bound (within one output LSB at every input)
  bool nearest = false;  ///< correct: every output the correctly rounded code (not_nearest = 0)
  std::string text;      ///< "max abs <= 1.22e-04 (4 LSB)" for the report
  bool met(const Accuracy& a) const {
    if (nearest && a.not_nearest != 0) return false;
    return strict ? a.max_abs < max_abs : a.max_abs <= max_abs;
  }
};

struct Options {
  Target target;
  int cos_width = 16;
  std::string device = "up5k";  ///< "generic" (Yosys cells) or a pnr::Device id
  std::optional<double> min_fmax;
  std::string out = "design-out";
  std::string cache_dir;  ///< the trade-off's cache (util::cache_root())
  int finalists = 3;      ///< how many are synthesised and placed
  unsigned jobs = 0;      ///< tool processes at once, 0: one per core
  bool progress = true;
};

struct Candidate {
  const arch::Config* arch = nullptr;
  std::optional<Accuracy> screen;   ///< on the screen's n codes: each figure a lower bound
  std::optional<Accuracy> swept;    ///< exhaustive golden sweep
  std::optional<double> predicted;  ///< the cost model's figure (LC or generic cells)
  // Measured by synthesis (and place and route on a device).
  std::optional<long> cells, lcs, dsps, rams;
  std::optional<double> fmax_mhz;
  std::string note;  ///< why it is out (does not fit, too slow, RTL mismatch)
  std::optional<std::uint64_t> rtl_vectors, rtl_mismatches;
  bool measured_cost() const { return cells.has_value(); }
};

/// exp2log2 and faithful: the families with knobs (l, e, f) besides the input width.
bool knob_family(const arch::Config& a);

/// The knob grid of every family that takes a `cos_width`-bit input (exp2log2, faithful), and
/// every knobless family at 16 bits. Knob values outside a family's legal range are left out.
std::vector<const arch::Config*> candidates(int cos_width);

/// One calibration point: a configuration and its measured cost.
struct CostPoint {
  const arch::Config* arch;
  double cost;
};

/// cost ~ c0 + c1 table_bits + c2 frac per family, least squares; with fewer points than
/// features the later features are dropped (two points: c0 + c1 table_bits; one: c0).
class CostFit {
 public:
  explicit CostFit(const std::vector<CostPoint>& points);
  /// nullopt: no point of a's family.
  std::optional<double> predict(const arch::Config& a) const;
  std::size_t points(const std::string& family) const;

 private:
  std::map<std::string, std::vector<double>> coef_;
  std::map<std::string, std::size_t> count_;
};

/// The model's features of a configuration: {1, table bits, frac}.
std::vector<double> cost_features(const arch::Config& a);

/// Indices of `order` (candidates in predicted-cost order) to sweep exhaustively: in order,
/// until `want` of them pass (`passes(i)`, called lazily) or `limit` have been swept.
template <class Pass>
std::vector<std::size_t> sweep_in_order(const std::vector<std::size_t>& order, int want,
                                        std::size_t limit, Pass passes) {
  std::vector<std::size_t> ok;
  std::size_t swept = 0;
  for (std::size_t i : order) {
    if (static_cast<int>(ok.size()) >= want || swept >= limit) break;
    ++swept;
    if (passes(i)) ok.push_back(i);
  }
  return ok;
}

/// Lexicographic cost of a measured candidate: LCs, then DSPs, then block RAMs (a device), or
/// generic cells. Lower is cheaper.
std::vector<long> cost_key(const Candidate& c, bool device);

/// Calibration points of one family when the cache holds fewer than three: its candidates that
/// passed the screen at the quartiles of (table bits, frac), where the search will look, spread
/// over the features the fit needs.
std::vector<const arch::Config*> calibration_specs(std::vector<const arch::Config*> survivors);

/// BRDF_CONFIG("name", Family, W, L, E, F): the manifest line that names `a`.
std::string manifest_line(const arch::Config& a);

struct Result {
  std::vector<Candidate> ranked;  ///< finalists, cheapest first; ranked[0] the winner if any
  std::optional<std::size_t> winner;
  std::size_t screened = 0, screen_passed = 0, swept = 0, calibrated = 0;
  std::string why_none;              ///< when no winner
  std::vector<std::string> dropped;  ///< knob families left out before calibration, and why
  double wall_s = 0;
};

Result run(const Options& opts);
nlohmann::ordered_json to_json(const Result& r, const Options& opts);
std::string to_table(const Result& r, const Options& opts);

}  // namespace brdf::sim::design
