#include "report_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace tremor::report_detail {

std::string sig(double v, int digits) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  if (v == 0) return "0";
  char buf[64];
  const double a = std::fabs(v);
  if (a >= 1e-3 && a < 1e6) {
    const int e = static_cast<int>(std::floor(std::log10(a)));
    const int decimals = std::max(0, digits - 1 - e);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    // Rounding may carry into a new digit (9.996 -> "10.00"): drop the extra decimal.
    std::string s = buf;
    const double shown = std::fabs(std::strtod(buf, nullptr));
    if (decimals > 0 && shown >= std::pow(10.0, e + 1)) {
      std::snprintf(buf, sizeof buf, "%.*f", decimals - 1, v);
      s = buf;
    }
    return s;
  }
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, digits - 1), v);
  return buf;
}

std::string plain(double v) {
  if (!std::isfinite(v)) return sig(v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string percent(double fraction, int decimals) {
  if (!std::isfinite(fraction)) return "–";
  return fixed(100.0 * fraction, decimals) + "%";
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string join_and(const std::vector<std::string>& items) {
  if (items.empty()) return "";
  if (items.size() == 1) return items[0];
  std::vector<std::string> head(items.begin(), items.end() - 1);
  return join(head) + " and " + items.back();
}

std::string md_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto cell = [](const std::string& s) {
    std::string out;
    for (char ch : s) {
      if (ch == '|') out += "\\|";
      else if (ch == '\n') out += ' ';
      else out += ch;
    }
    return out;
  };
  // Columns of numbers are right-aligned, text columns (and the first) left-aligned.
  auto numeric = [](std::string v) {
    for (const char* strip : {"**", "–", "−", "∞", "%", "°", "> ", " "})
      for (std::size_t pos; (pos = v.find(strip)) != std::string::npos;) v.erase(pos, std::strlen(strip));
    return v.find_first_not_of("0123456789.+-e") == std::string::npos;
  };
  std::string s = "|";
  for (const auto& h : header) s += " " + cell(h) + " |";
  s += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) {
    bool right = i > 0;
    for (const auto& r : rows) right = right && (i >= r.size() || numeric(r[i]));
    s += right ? " ---: |" : " :--- |";
  }
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (std::size_t i = 0; i < header.size(); ++i) s += " " + (i < r.size() ? cell(r[i]) : std::string()) + " |";
    s += "\n";
  }
  return s;
}

std::string csv_label(const std::string& label) {
  std::string s = label;
  for (char& ch : s)
    if (ch == ',') ch = ';';
    else if (ch == '"') ch = '\'';
  return s;
}

std::string count_of(std::size_t count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

std::string figure_markdown(const ReportFigure& f, int number, bool plots) {
  std::ostringstream s;
  const std::string& stem = f.figure.name;
  if (plots) s << "![Figure " << number << ": " << f.title << "](" << stem << ".svg)\n\n";
  s << "**Figure " << number << ".** " << f.caption;
  if (!plots) s << " *(Not drawn: figures were skipped; `gnuplot " << stem << ".gp` draws it.)*";
  s << "\n\n";
  std::vector<std::string> links;
  if (plots) links.push_back("[PNG](" + stem + ".png)");
  for (const auto& d : f.figure.data_files) links.push_back("[" + d + "](" + d + ")");
  links.push_back("[" + stem + ".gp](" + stem + ".gp)");
  s << "<sub>Files: " << join(links, " · ") << "</sub>\n\n";
  return s.str();
}

}  // namespace tremor::report_detail
