// A small gnuplot driver for the reports. A figure is a gnuplot script and the data files it reads
// (CSV files beside it in the results folder); it is rendered to SVG (terminal svg) and PNG
// (terminal pngcairo) by running the gnuplot executable in that folder. The script written beside
// the images is standalone: `gnuplot fig_x.gp` in the folder redraws fig_x.svg and fig_x.png.
//
// Scripts are composed from panels (one `plot` each, axes, labels, extra settings), laid out alone
// or in a multiplot grid; helpers build the usual panels (lines from CSV columns, clustered bars,
// heatmaps of a CSV matrix) and quote text and colours for gnuplot. Text is drawn literally
// (terminal option noenhanced): names such as "squared_sine" keep their underscores.
#pragma once

#include "tremor/report/files.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace tremor {

struct PlotOptions {
  std::string gnuplot = "gnuplot";  ///< executable (looked up on PATH unless it contains a '/')
  bool svg = true;                  ///< terminal svg
  bool png = true;                  ///< terminal pngcairo
  std::string font = "Arial";       ///< font family of both terminals (fontconfig maps it for PNG)
  int font_size = 11;               ///< points (SVG); the PNG uses one point less (its text renders larger)
  int jobs = 0;                     ///< gnuplot processes at a time in render_figures (0: one per CPU)
};

/// A figure: gnuplot commands (no `set terminal`/`set output`) that draw it from data files named
/// relative to the folder it is rendered in.
struct Figure {
  std::string name;                     ///< file stem: <name>.gp, <name>.svg, <name>.png
  int width_px = 900, height_px = 600;  ///< size of both images
  std::string body;                     ///< the commands drawing the figure
  std::vector<std::string> data_files;  ///< files the body reads; checked to exist before rendering
  std::string description;              ///< one line, written as a comment at the top of the script
};

struct RenderedFigure {
  std::string script;               ///< <name>.gp
  std::vector<std::string> images;  ///< <name>.svg and/or <name>.png, as rendered
  std::string warnings;             ///< gnuplot's standard error when it succeeded anyway
};

/// The standalone script: a comment header, then the body once per wanted terminal.
std::string figure_script(const Figure& figure, const PlotOptions& options);

/// Writes <name>.gp into `folder` and, when `draw`, runs gnuplot on it there. Throws OutputError
/// naming the executable or the script (with gnuplot's standard error) when gnuplot cannot be run
/// or fails, or a data file is missing, or an image was not produced.
RenderedFigure render_figure(const Figure& figure, const std::filesystem::path& folder, const PlotOptions& options,
                             bool draw = true);

/// The same for several figures, up to options.jobs gnuplot processes at a time; every process is
/// waited for before the first failure is thrown.
std::vector<RenderedFigure> render_figures(const std::vector<Figure>& figures, const std::filesystem::path& folder,
                                           const PlotOptions& options, bool draw = true);

/// Runs `<gnuplot> --version` and returns its output ("gnuplot 5.4 patchlevel 4"). Throws
/// OutputError with a clear message (install gnuplot, or pass another executable, or skip the
/// figures) when it cannot be run.
std::string gnuplot_version(const std::string& executable);

// ---- composing scripts --------------------------------------------------------------------

/// A gnuplot double-quoted string literal of `text` (backslashes and quotes escaped).
std::string gp_quote(const std::string& text);
/// column("name") for a CSV column, optionally scaled: "(column(\"x\")*1000)".
std::string gp_column(const std::string& name, double scale = 1.0);
/// A colour "#rrggbb" as a gnuplot integer literal 0xrrggbb (for `lc rgb variable`).
std::string gp_colour_int(const std::string& hex);
/// `array <name>[N] = [0x..., ...]` of colours (1-based in gnuplot), for `lc rgb variable`.
std::string gp_colour_array(const std::string& name, const std::vector<std::string>& hex_colours);
/// A gnuplot function `<name>(s)` mapping each of `keys` to its colour (else grey), as an integer.
std::string gp_colour_lookup(const std::string& name, const std::vector<std::string>& keys,
                             const std::vector<std::string>& hex_colours);
/// `set xtics (...)` / `set ytics (...)` placing `labels` at 0, 1, 2, ...
std::string gp_tics(const std::string& axis, const std::vector<std::string>& labels, const std::string& options = "");

/// Categorical palettes: Okabe & Ito's colour-blind-safe set (without yellow) then more; and a
/// 20-colour set for longer lists (15 saturated colours first, legible as thin lines on white,
/// then light ones). Both cycle.
enum class Palette { okabe_ito, twenty };
std::string palette_colour(Palette palette, std::size_t index);
std::vector<std::string> palette_colours(Palette palette, std::size_t count);
/// A light-to-dark sequential colour map for heatmaps, as `set palette defined (...)`.
std::string sequential_palette();

struct Axis {
  std::string label;
  bool log = false;
  std::string range;   ///< "[lo:hi]" or empty for autoscale
  std::string format;  ///< tic label format ("%g"); "" for none when `hide_tic_labels`
  bool hide_tic_labels = false;
};

/// One `plot` command with its axes. `settings` go after the standard preamble and before the
/// plot (ranges, tics, labels, arrows, objects...). `plots` are the plot clauses ("'f.csv' using
/// 1:2 with lines ..."), joined with commas.
struct Panel {
  std::string title;
  Axis x, y;
  std::string settings;
  std::vector<std::string> plots;
  std::string key = "off";  ///< "off" or the options of `set key` ("top right", "outside right"...)
};

/// The commands of one panel: `reset`, the preamble (CSV separator, border, grid, literal text),
/// the axes and the plot. Works inside a multiplot.
std::string panel_script(const Panel& panel);

/// `set lmargin at screen ...` and the other three: a panel placed by hand in a multiplot.
std::string screen_margins(double left, double right, double bottom, double top);

/// Panels in a rows x columns grid (filled row by row), with margins and spacing in screen
/// fractions; `after` runs before `unset multiplot` (legends at screen positions, for example).
/// With rows = 0 there is no grid: each panel places itself (screen_margins in its settings).
struct Multiplot {
  std::string title;
  int rows = 1, columns = 1;
  double left = 0.08, right = 0.98, bottom = 0.08, top = 0.93, x_spacing = 0.05, y_spacing = 0.08;
  std::vector<Panel> panels;
  std::string after;
};
std::string multiplot_script(const Multiplot& multiplot);

/// A panel that draws only a key, in a strip at screen fractions (for a legend shared by the panels
/// of a multiplot): one entry per {title, style} ("lines lw 2 lc rgb \"#E69F00\""), at most
/// `per_row` entries per row (0: all in one row).
Panel legend_panel(const std::vector<std::pair<std::string, std::string>>& entries, double left, double right, double bottom,
                   double top, int per_row = 0);

/// A panel of lines (or points) from CSV columns: one series per y column, x from `x_column`.
struct LineSeries {
  std::string file, x_column, y_column, title, colour;
  double x_scale = 1.0, y_scale = 1.0;
  std::string style = "lines";  ///< "lines", "linespoints", "points"
  double width = 1.5;
  int dash = 1;          ///< gnuplot dash type, 1 solid
  int point_type = 7;    ///< for points and linespoints
};
std::string line_clause(const LineSeries& series);

/// Clustered bars from a CSV file: one cluster per row (labelled by `label_column`), one bar per
/// value column (scaled by `scale`), coloured in order.
struct BarChart {
  std::string file, label_column;
  std::vector<std::string> value_columns, titles, colours;
  double scale = 1.0;
  double bar_width = 0.8;  ///< fraction of the cluster width taken by the bars
};
Panel bar_chart_panel(const BarChart& chart, const std::string& title, const Axis& y);

/// A heatmap of a CSV matrix whose first row names the columns and first column the rows (rows
/// drawn top to bottom), values scaled by `scale`, optional log colour scale (non-positive
/// values drawn empty) and the values printed in the cells with `label_format`.
struct Heatmap {
  std::string file;
  std::size_t rows = 0, columns = 0;
  double scale = 1.0;
  bool log_colour = false;
  std::string colour_label;
  std::string label_format = "%.3g";  ///< empty: no labels
  double label_threshold = 0.0;       ///< labels in white above this (scaled) value
  double colour_min = 0.0, colour_max = 0.0;  ///< colour range (scaled); both 0: autoscale
};
Panel heatmap_panel(const Heatmap& heatmap, const std::string& title);

}  // namespace tremor
