// `brdfsim paper`: the paper's figures (Romanyuk et al. 2022, Figs. 1 and 3-7) recomputed from the
// model, an extra figure of the per-n maximum relative error, and summary.md measuring where the
// published fits A(n), B(n), C = 1 miss the paper's 2 % claim.
#pragma once

#include <string>
#include <vector>

#include "model/coeff_table.hpp"

namespace brdf::report {

/// The published fit's and the exact eq. 3.5 parabola's worst relative error inside [0, b(n)]
/// over the n of one range [lo, hi].
struct RangeMiss {
  int lo, hi;
  int count;          ///< n of the range present in the rows
  double paper_max;   ///< max over n of CoeffRow::paper_max_rel
  int paper_worst_n;  ///< the n where it occurs
  double paper_min;   ///< min over n of CoeffRow::paper_max_rel (the best n of the range)
  int paper_over;     ///< how many n exceed the target
  double cheb_max;    ///< max over n of CoeffRow::cheb_max_rel
  int cheb_worst_n;
};

/// The ranges summary.md reports: n = 1, 2, 3..10, 11..31, then the paper's B(n) intervals.
std::vector<RangeMiss> fit_misses(const std::vector<CoeffRow>& rows, double target = 0.02);

/// summary.md for rows over n = 1..1000 (the rows of coeff_table, any order); `command` is the
/// command line quoted as the report's origin.
std::string paper_summary_markdown(const std::vector<CoeffRow>& rows, const std::string& command);

/// Creates `out_dir` if needed and writes into it fig1_cosn.png, fig3_A.png, fig4_B.png,
/// fig5_C.png, fig6_parabola.png, fig7_relerr.png, maxrel_vs_n.png and summary.md, each file
/// atomically. Progress goes to stderr. Needs gnuplot (pngcairo); throws std::runtime_error
/// when it is missing or fails, InputError when `out_dir` cannot be created or written.
void write_paper_report(const std::string& out_dir);

}  // namespace brdf::report
