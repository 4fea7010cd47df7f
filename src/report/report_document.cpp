#include "report_document.hpp"

#include <sstream>

namespace tremor::report_detail {

namespace {

std::string replace_every(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

void write_data(const ResultsFolder& folder, const std::vector<Section>& sections) {
  for (const auto& s : sections)
    for (const auto& d : s.data) folder.write(d.name, d.content);
}

std::vector<std::string> render_section_figures(const std::vector<Section>& sections, const ResultsFolder& folder,
                                                const std::string& gnuplot, bool plots) {
  PlotOptions plot;
  plot.gnuplot = gnuplot;
  std::vector<Figure> figures;
  for (const auto& s : sections)
    for (const auto& b : s.blocks)
      if (b.figure) figures.push_back(b.figure->figure);
  std::vector<std::string> files;
  for (const auto& rf : render_figures(figures, folder.staging(), plot, plots)) {
    files.push_back(rf.script);
    for (const auto& i : rf.images) files.push_back(i);
  }
  return files;
}

FigureNumbers::FigureNumbers(const std::vector<Section>& sections) {
  int number = 0;
  for (const auto& s : sections)
    for (const auto& b : s.blocks)
      if (b.figure) tokens_.emplace_back("{fig:" + b.figure->figure.name + "}", "Figure " + std::to_string(++number));
}

std::string FigureNumbers::resolve(std::string text) const {
  for (const auto& [token, name] : tokens_) text = replace_every(text, token, name);
  return text;
}

std::string blocks_markdown(const Section& section, const FigureNumbers& numbers, int& figure_number, bool plots) {
  std::string md;
  for (const auto& b : section.blocks) {
    if (b.figure) md += numbers.resolve(figure_markdown(*b.figure, ++figure_number, plots));
    else md += numbers.resolve(b.markdown) + "\n\n";
  }
  return md;
}

std::string table_block(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string t = md_table(header, rows);
  t.pop_back();
  return t;
}

std::string files_markdown(const std::string& main_json, const std::string& json_description, const std::vector<Section>& sections,
                           const std::vector<std::string>& figure_files, bool plots, const std::string& gnuplot_text) {
  std::ostringstream md;
  md << "- [report.md](report.md): this report\n";
  md << "- [" << main_json << "](" << main_json << "): " << json_description << "\n";
  for (const auto& s : sections)
    for (const auto& d : s.data) md << "- [" << d.name << "](" << d.name << "): " << d.description << "\n";
  std::vector<std::string> figs;
  for (const auto& f : figure_files) figs.push_back("[" + f + "](" + f + ")");
  if (!figs.empty()) md << "- Figures and their gnuplot scripts: " << join(figs, ", ") << "\n";
  md << "\n";
  if (plots && !gnuplot_text.empty()) md << "<sub>Figures drawn by " << gnuplot_text << ".</sub>\n";
  return md.str();
}

}  // namespace tremor::report_detail
