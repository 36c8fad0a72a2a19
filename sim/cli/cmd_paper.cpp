// brdfsim paper: the paper's figures recomputed from the model, and where its fits miss 2 %.
#include <memory>
#include <string>

#include "sim/cli/command.hpp"
#include "sim/report/paper_report.hpp"

namespace brdf::cli {

Runner add_paper(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "paper",
      "Recompute the figures of Romanyuk et al. (2022) from the model (b(n) and eq. 3.5 for "
      "n = 1..1000, a few seconds) and measure the published fits against the 2 % claim");
  sub->footer(
      "Writes into DIR (created if missing; existing files of the same names are replaced):\n"
      "  fig1_cosn.png      cos^n(psi) on [0, pi/2], n = 1, 2, 5 ... 1000     (paper Fig. 1)\n"
      "  fig3_A.png         A(n) exact eq. 3.5 vs the fit -0.272n - 0.16     (Fig. 3)\n"
      "  fig4_B.png         B(n) exact vs the 4-piece fit, borders 32/64/256 (Fig. 4)\n"
      "  fig5_C.png         C(n) exact vs the fit C = 1                      (Fig. 5)\n"
      "  fig6_parabola.png  both parabolas vs cos^n, n = 1, 10, 100, 1000    (Fig. 6)\n"
      "  fig7_relerr.png    relative error over [0, b(n)], both parabolas    (Fig. 7)\n"
      "  maxrel_vs_n.png    max relative error in [0, b(n)] vs n, both parabolas\n"
      "  summary.md         the fits' misses by range of n, b(n) and the coefficients at a\n"
      "                     few n, and this command line\n"
      "Each file is written whole or not at all. Needs gnuplot with the pngcairo terminal\n"
      "(Debian: gnuplot-nox).");
  auto out = std::make_shared<std::string>();
  sub->add_option("--out", *out, "Output directory")->required()->type_name("DIR");
  return [out] {
    if (out->empty()) throw InputError("paper: --out needs a directory, got ''");
    report::write_paper_report(*out);
    return 0;
  };
}

}  // namespace brdf::cli
