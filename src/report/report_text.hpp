// Private helper of the report layer: numbers and tables as text for the Markdown reports.
#pragma once

#include "tremor/report/plot.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace tremor::report_detail {

/// `digits` significant digits in fixed notation for 1e-3 <= |v| < 1e6, else scientific; "–" for
/// NaN, "∞" for infinity.
std::string sig(double v, int digits = 3);
std::string fixed(double v, int decimals);
/// Up to 4 significant digits, no trailing zeros ("5", "0.11", "12.25"): settings and frequencies.
std::string plain(double v);
std::string percent(double fraction, int decimals = 1);
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");
/// "a", "a and b", "a, b and c".
std::string join_and(const std::vector<std::string>& items);
std::string md_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
/// CSV-safe label for a data column gnuplot reads (commas become semicolons).
std::string csv_label(const std::string& label);
/// Plural helper: "1 curve", "3 curves".
std::string count_of(std::size_t count, const std::string& singular, const std::string& plural);

/// A principle of the paper checked by a study, in words: the statement and the numbers behind
/// the verdict (the study supplies the verdict and the numbers, the report the words).
struct PrincipleText {
  int id = 0;
  std::string statement;
  bool holds = false;
  std::string evidence;
};

/// A figure as a report places it: the gnuplot figure, its alt text and its caption.
struct ReportFigure {
  Figure figure;        ///< figure.name is the file stem (fig_<name>)
  std::string title;    ///< short, for the image's alt text
  std::string caption;  ///< what to read from it (without "Figure N.")
};

/// The Markdown of a numbered figure: the SVG (when drawn), the caption, and links to the PNG,
/// the figure's data files and its gnuplot script.
std::string figure_markdown(const ReportFigure& figure, int number, bool plots);

}  // namespace tremor::report_detail
