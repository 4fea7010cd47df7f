// Private to the report layer: the one mechanism every report is built on. A report is a list of
// Sections: Markdown prose and tables, figures (gnuplot, with captions) and the data files behind
// them. write_data() writes the data, render_section_figures() draws every figure of every
// section in one parallel batch, figure numbers follow report order ("{fig:<name>}" in prose reads
// "Figure N"), and files_markdown() lists what the folder holds.
#pragma once

#include "report_text.hpp"
#include "tremor/report/files.hpp"
#include "tremor/report/plot.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tremor::report_detail {

/// A data file of a report: its name in the results folder, its content (CSV text) and a
/// sentence on its columns and units.
struct DataFile {
  std::string name;
  std::string content;
  std::string description;
};

/// One Markdown chunk, or a figure placed there.
struct Block {
  std::string markdown;
  std::optional<ReportFigure> figure;
};

struct Section {
  std::string title;  ///< heading without number (may be empty for a report without headings)
  std::vector<Block> blocks;
  std::vector<DataFile> data;
  void text(const std::string& markdown) { blocks.push_back({markdown, std::nullopt}); }
  void add_figure(ReportFigure f) { blocks.push_back({"", std::move(f)}); }
  void add_data(std::string name, std::string content, std::string description) {
    data.push_back({std::move(name), std::move(content), std::move(description)});
  }
};

/// Writes every section's data files into the folder's staging area (before the figures, which
/// read them).
void write_data(const ResultsFolder& folder, const std::vector<Section>& sections);

/// Renders every figure of the sections, in report order, as one parallel batch (or writes only
/// their scripts when `plots` is false); returns the files written (each script, then its images).
std::vector<std::string> render_section_figures(const std::vector<Section>& sections, const ResultsFolder& folder,
                                                const std::string& gnuplot, bool plots);

/// Numbers the figures of the sections in report order and resolves "{fig:<name>}" tokens.
class FigureNumbers {
 public:
  explicit FigureNumbers(const std::vector<Section>& sections);
  /// `text` with every "{fig:<name>}" replaced by "Figure N".
  std::string resolve(std::string text) const;

 private:
  std::vector<std::pair<std::string, std::string>> tokens_;
};

/// The Markdown of a section's blocks: prose (each followed by a blank line) and figures numbered
/// on from `figure_number` (which is advanced), tokens resolved.
std::string blocks_markdown(const Section& section, const FigureNumbers& numbers, int& figure_number, bool plots);

/// md_table() without its last newline, as a block's Markdown (blocks_markdown() ends every block
/// with a blank line).
std::string table_block(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// The list of files in the folder: report.md, the main JSON file, every data file of the
/// sections, the figures and their scripts; then the gnuplot version when figures were drawn.
std::string files_markdown(const std::string& main_json, const std::string& json_description, const std::vector<Section>& sections,
                           const std::vector<std::string>& figure_files, bool plots, const std::string& gnuplot_text);

}  // namespace tremor::report_detail
