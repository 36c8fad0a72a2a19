// A small gnuplot front end for the reports: a figure is described as data (panels, series,
// marker lines) and rendered to PNG by one gnuplot run. The data travel inline in the script as
// `$name << EOD` datablocks, so no data files are left behind.
//
// Not guaranteed: gnuplot's own layout (tick choice, key size). Non-finite y values are written
// as NaN (gnuplot skips them); on a log axis gnuplot also skips values <= 0.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace brdf::report {

enum class Style {
  kLines,        ///< solid line
  kDashed,       ///< dashed line
  kDotted,       ///< dotted line
  kPoints,       ///< points only
  kLinesPoints,  ///< solid line with points
};

/// One curve: y[i] at x[i]; x and y must have the same, non-zero length.
struct Series {
  std::string name;  ///< legend entry; empty: not listed in the key
  std::vector<double> x;
  std::vector<double> y;
  Style style = Style::kLines;
  std::string color;   ///< "#rrggbb" or a gnuplot colour name; empty: the palette by index
  double width = 2.0;  ///< line width (or point size scale for kPoints)
};

/// A straight marker line across the panel at a data coordinate, with an optional label.
struct MarkerLine {
  double at;
  std::string label;
  std::string color = "gray40";
  /// Where the label sits along the line, as a fraction of the panel (0 bottom or left, 1 top
  /// or right). NaN: near the top (vertical lines, neighbours staggered) or the left end.
  double label_pos = std::nan("");
};

struct Range {
  double lo;
  double hi;
};

/// One set of axes.
struct Plot {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool logx = false;
  bool logy = false;
  std::optional<Range> xrange;  ///< unset: autoscale
  std::optional<Range> yrange;
  /// gnuplot key position ("top right", "bottom left", "outside right top", ...) or "off".
  std::string key = "top right";
  std::vector<Series> series;
  std::vector<MarkerLine> vlines;  ///< vertical lines at x = at
  std::vector<MarkerLine> hlines;  ///< horizontal lines at y = at
};

/// A PNG: one panel, or several in a rows x cols grid (filled row by row).
struct Figure {
  std::string title;  ///< overall title (multi-panel figures); empty: none
  int rows = 1;
  int cols = 1;
  std::vector<Plot> panels;
  int width_px = 1000;
  int height_px = 700;
  int font_pt = 13;
  /// gnuplot enhanced text: ^ and _ make super/subscripts, {} groups, @ & are markup too.
  /// Off by default so that names such as "paper_fit" print as written.
  bool enhanced = false;
};

/// `s` as a gnuplot single-quoted string (no backslash escapes, '' stands for '; a newline,
/// which would end the command, becomes a blank).
std::string gp_quote(const std::string& s);

/// The gnuplot script that draws `fig` into `png_path` (exposed for tests and debugging).
std::string gnuplot_script(const Figure& fig, const std::string& png_path);

/// Renders `fig` to `png_path`: gnuplot draws into a temporary file in the same directory,
/// which is renamed over `png_path` only when gnuplot succeeded, so a failure leaves no partial
/// PNG. Throws std::invalid_argument for a malformed figure and std::runtime_error (with
/// gnuplot's message) when gnuplot is missing or fails.
void render_png(const Figure& fig, const std::string& png_path);

/// Shorthand for a one-panel figure of the default size.
void render_png(const Plot& plot, const std::string& png_path);

}  // namespace brdf::report
