#include "sim/report/plot.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::report {
namespace {

// Matplotlib's tab10: distinct, and readable on white at 2 px.
const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string style_spec(const Series& s, int index) {
  const std::string color = s.color.empty() ? kPalette[index % kPaletteSize] : s.color;
  std::ostringstream o;
  switch (s.style) {
    case Style::kLines:
      o << "with lines lw " << num(s.width) << " dt 1";
      break;
    case Style::kDashed:
      o << "with lines lw " << num(s.width) << " dt (10,6)";
      break;
    case Style::kDotted:
      o << "with lines lw " << num(s.width) << " dt (2,4)";
      break;
    case Style::kPoints:
      o << "with points pt 7 ps " << num(0.5 * s.width);
      break;
    case Style::kLinesPoints:
      o << "with linespoints lw " << num(s.width) << " pt 7 ps " << num(0.5 * s.width);
      break;
  }
  o << " lc rgb " << gp_quote(color);
  o << (s.name.empty() ? " notitle" : " title " + gp_quote(s.name));
  return o.str();
}

void check_range(const std::optional<Range>& r, bool log, const char* axis, const Plot& p) {
  if (!r) return;
  if (!(r->lo < r->hi) || !std::isfinite(r->lo) || !std::isfinite(r->hi)) {
    throw std::invalid_argument("plot '" + p.title + "': empty or non-finite " + axis + "range");
  }
  if (log && r->lo <= 0) {
    throw std::invalid_argument("plot '" + p.title + "': log " + axis + "range starts at <= 0");
  }
}

void validate(const Figure& fig) {
  if (fig.panels.empty()) throw std::invalid_argument("figure '" + fig.title + "' has no panels");
  if (fig.rows < 1 || fig.cols < 1 ||
      static_cast<size_t>(fig.rows) * static_cast<size_t>(fig.cols) < fig.panels.size()) {
    throw std::invalid_argument("figure '" + fig.title + "': " + std::to_string(fig.panels.size()) +
                                " panels do not fit a " + std::to_string(fig.rows) + "x" +
                                std::to_string(fig.cols) + " layout");
  }
  if (fig.width_px < 100 || fig.height_px < 100 || fig.font_pt < 4) {
    throw std::invalid_argument("figure '" + fig.title + "': size or font too small");
  }
  for (const Plot& p : fig.panels) {
    if (p.series.empty()) throw std::invalid_argument("plot '" + p.title + "' has no series");
    for (const Series& s : p.series) {
      if (s.x.empty() || s.x.size() != s.y.size()) {
        throw std::invalid_argument("plot '" + p.title + "', series '" + s.name +
                                    "': " + std::to_string(s.x.size()) + " x values and " +
                                    std::to_string(s.y.size()) + " y values");
      }
    }
    check_range(p.xrange, p.logx, "x", p);
    check_range(p.yrange, p.logy, "y", p);
  }
}

/// `panel_chars`: the panel's width in average characters of the figure's font.
void emit_panel(std::ostringstream& o, const Plot& p, size_t pi, const std::string& title,
                bool multi, double panel_chars) {
  // Clear whatever the previous panel set: multiplot panels share gnuplot's state.
  o << "unset arrow\nunset label\nunset logscale\nunset title\nset autoscale xy\n";
  // Fixed side margins line up the axes of panels whose tick labels differ in width.
  if (multi) o << "set lmargin 11\nset rmargin 3\n";
  o << "set title " << gp_quote(title) << "\n";
  o << "set xlabel " << gp_quote(p.xlabel) << "\n";
  o << "set ylabel " << gp_quote(p.ylabel) << "\n";
  o << "set grid xtics ytics lc rgb '#c8c8c8' lw 1 dt 1\nset mxtics\nset mytics\n";
  if (p.key == "off") {
    o << "unset key\n";
  } else {
    o << "set key " << p.key << " box opaque samplen 3 spacing 1.15 width 1\n";
  }
  if (p.logx) o << "set logscale x 10\n";
  if (p.logy) o << "set logscale y 10\n";
  o << "set xrange [" << (p.xrange ? num(p.xrange->lo) : "*") << ":"
    << (p.xrange ? num(p.xrange->hi) : "*") << "]\n";
  o << "set yrange [" << (p.yrange ? num(p.yrange->lo) : "*") << ":"
    << (p.yrange ? num(p.yrange->hi) : "*") << "]\n";
  for (size_t i = 0; i < p.vlines.size(); ++i) {
    const MarkerLine& m = p.vlines[i];
    o << "set arrow from first " << num(m.at) << ", graph 0 to first " << num(m.at)
      << ", graph 1 nohead back lw 1.5 dt (6,4) lc rgb " << gp_quote(m.color) << "\n";
    // Stagger neighbouring labels vertically so that close lines keep readable labels.
    if (!m.label.empty()) {
      const double pos =
          std::isnan(m.label_pos) ? 0.955 - 0.065 * static_cast<double>(i % 3) : m.label_pos;
      // A label that would run past the right edge of a known x range goes left of its line
      // (the width estimate allows about 14 characters of tick labels and margins).
      bool left_of_line = false;
      if (p.xrange) {
        const double lo = p.xrange->lo, hi = p.xrange->hi;
        const double f = p.logx ? std::log(m.at / lo) / std::log(hi / lo) : (m.at - lo) / (hi - lo);
        const double room = (1.0 - f) * (panel_chars - 14.0);
        left_of_line = f > 0.5 && room < static_cast<double>(m.label.size()) + 1.0;
      }
      o << "set label " << gp_quote(m.label) << " at first " << num(m.at) << ", graph " << num(pos)
        << (left_of_line ? " offset char -0.4,0 right" : " offset char 0.4,0 left")
        << " front textcolor rgb " << gp_quote(m.color) << "\n";
    }
  }
  for (const MarkerLine& m : p.hlines) {
    o << "set arrow from graph 0, first " << num(m.at) << " to graph 1, first " << num(m.at)
      << " nohead back lw 1.5 dt (6,4) lc rgb " << gp_quote(m.color) << "\n";
    if (!m.label.empty()) {
      const double pos = std::isnan(m.label_pos) ? 0.01 : m.label_pos;
      o << "set label " << gp_quote(m.label) << " at graph " << num(pos) << ", first " << num(m.at)
        << " offset char 0,0.6 left front textcolor rgb " << gp_quote(m.color) << "\n";
    }
  }
  o << "plot ";
  for (size_t si = 0; si < p.series.size(); ++si) {
    if (si) o << ", \\\n     ";
    o << "$p" << pi << "s" << si << " using 1:2 " << style_spec(p.series[si], static_cast<int>(si));
  }
  o << "\n";
}

std::atomic<unsigned> g_script_counter{0};

}  // namespace

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\n') {
      out += ' ';  // a newline would end the command
    } else {
      out += c;
      if (c == '\'') out += '\'';
    }
  }
  return out + "'";
}

std::string gnuplot_script(const Figure& fig, const std::string& png_path) {
  validate(fig);
  std::ostringstream o;
  o << "set encoding utf8\n";
  o << "set terminal pngcairo size " << fig.width_px << "," << fig.height_px
    << (fig.enhanced ? " enhanced" : " noenhanced") << " font "
    << gp_quote("DejaVu Sans," + std::to_string(fig.font_pt)) << " linewidth 1\n";
  o << "set output " << gp_quote(png_path) << "\n";
  for (size_t pi = 0; pi < fig.panels.size(); ++pi) {
    const Plot& p = fig.panels[pi];
    for (size_t si = 0; si < p.series.size(); ++si) {
      const Series& s = p.series[si];
      o << "$p" << pi << "s" << si << " << EOD\n";
      for (size_t i = 0; i < s.x.size(); ++i) o << num(s.x[i]) << " " << num(s.y[i]) << "\n";
      o << "EOD\n";
    }
  }
  const bool multi = fig.panels.size() > 1;
  if (multi) {
    o << "set multiplot layout " << fig.rows << "," << fig.cols << " rowsfirst";
    if (!fig.title.empty())
      o << " title " << gp_quote(fig.title) << " font "
        << gp_quote("DejaVu Sans," + std::to_string(fig.font_pt + 1));
    o << "\n";
  }
  // pngcairo draws DejaVu Sans at about 0.7 px of average character width per point of size.
  const double panel_chars = fig.width_px / static_cast<double>(fig.cols) / (0.7 * fig.font_pt);
  for (size_t pi = 0; pi < fig.panels.size(); ++pi) {
    const Plot& p = fig.panels[pi];
    const std::string title = (!multi && p.title.empty()) ? fig.title : p.title;
    emit_panel(o, p, pi, title, multi, panel_chars);
  }
  if (multi) o << "unset multiplot\n";
  o << "set output\n";
  return o.str();
}

void render_png(const Figure& fig, const std::string& png_path) {
  namespace fs = std::filesystem;
  const std::string pid = std::to_string(::getpid());
  const std::string tag = pid + "_" + std::to_string(g_script_counter++);
  // gnuplot draws into a sibling temporary (same file system, so the rename is atomic).
  const std::string tmp_png = png_path + ".tmp." + tag + ".png";
  const std::string script = gnuplot_script(fig, tmp_png);

  std::error_code ec;
  fs::path tmp_dir = fs::temp_directory_path(ec);
  if (ec) tmp_dir = "/tmp";
  const std::string script_path = (tmp_dir / ("brdf_plot_" + tag + ".gp")).string();
  {
    std::ofstream out(script_path, std::ios::binary | std::ios::trunc);
    out << script;
    out.flush();
    if (!out) {
      std::remove(script_path.c_str());
      throw std::runtime_error("cannot write gnuplot script '" + script_path +
                               "': " + std::strerror(errno));
    }
  }
  // gnuplot's messages go to stderr: keep those, drop its stdout.
  util::CmdResult r;
  try {
    r = util::run_cmd("gnuplot " + util::shell_quote(script_path) + " 2>&1 >/dev/null");
  } catch (const std::runtime_error&) {
    r.status = -1;  // no shell: reported as a failed gnuplot below
  }
  std::remove(script_path.c_str());
  std::string err_text = r.out;
  while (!err_text.empty() && (err_text.back() == '\n' || err_text.back() == ' ')) {
    err_text.pop_back();
  }
  err_text.erase(0, err_text.find_first_not_of("\n "));
  if (err_text.size() > 2000) err_text = "..." + err_text.substr(err_text.size() - 2000);

  const int code = r.exit_code();
  if (code != 0) {
    std::remove(tmp_png.c_str());
    if (code == 127) {
      throw std::runtime_error(
          "gnuplot not found: install gnuplot (with the pngcairo terminal, "
          "e.g. Debian's gnuplot-nox) and put it on PATH to write '" +
          png_path + "'");
    }
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(code) + ") drawing '" +
                             png_path + "': " + (err_text.empty() ? "no message" : err_text));
  }
  if (fs::file_size(tmp_png, ec) == 0 || ec) {
    std::remove(tmp_png.c_str());
    throw std::runtime_error("gnuplot wrote no image for '" + png_path + "'" +
                             (err_text.empty() ? "" : ": " + err_text));
  }
  util::replace_file(tmp_png, png_path);
}

void render_png(const Plot& plot, const std::string& png_path) {
  Figure fig;
  fig.panels.push_back(plot);
  render_png(fig, png_path);
}

}  // namespace brdf::report
