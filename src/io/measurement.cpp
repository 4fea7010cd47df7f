#include "tremor/io/measurement.hpp"

#include "json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tremor {

namespace {

using io_detail::Node;

constexpr double measurement_pi = 3.14159265358979323846;
constexpr double deg = measurement_pi / 180.0;

/// Most samples a time series may have (refused beyond, before its spectrum is estimated): an
/// hour at 1 kHz is 3.6 million.
constexpr std::size_t max_series_samples = 10000000;


std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string where(std::size_t line, std::size_t column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string short_text(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 37) + "..." : s) + "'"; }

std::string resolve_relative(const std::string& base_file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(base_file).parent_path() / p).lexically_normal().string();
}

TremorAmplitudes read_amplitudes(const Node& root, const std::vector<std::string>& dof_names, PhaseAssumption phases) {
  TremorAmplitudes a;
  const Node f = root.at("frequency_hz");
  a.frequency_hz = f.positive_number();
  if (a.frequency_hz > defaults::max_frequency_hz) f.fail("a frequency of at most " + defaults::max_frequency_text());
  const Node dofs = root.at("dofs");
  dofs.expect_object();
  if (dofs.json().empty()) dofs.fail("at least one measured DOF", "an empty object");
  std::vector<double> amp, ph;
  bool any_phase = false, all_phase = true;
  for (auto it = dofs.json().begin(); it != dofs.json().end(); ++it)
    if (std::find(dof_names.begin(), dof_names.end(), it.key()) == dof_names.end())
      dofs.at(it.key()).fail("a DOF of the model (" + quoted_list(dof_names) + ")", "'" + it.key() + "'");
  // In the model's order.
  for (const std::string& name : dof_names) {
    if (!dofs.has(name)) continue;
    const Node d = dofs.at(name);
    d.expect_object();
    d.allow_only({"amplitude_deg", "phase_deg"});
    a.dofs.push_back(name);
    amp.push_back(d.at("amplitude_deg").non_negative_number() * deg);
    if (auto p = d.find("phase_deg")) {
      any_phase = true;
      ph.push_back(p->number() * deg);
    } else {
      all_phase = false;
      ph.push_back(0);
    }
  }
  a.amplitude_rad = Eigen::Map<Eigen::VectorXd>(amp.data(), static_cast<Eigen::Index>(amp.size()));
  if (Eigen::VectorXd(a.amplitude_rad).maxCoeff() <= 0) dofs.fail("a positive amplitude at one DOF at least", "every amplitude 0");
  if (any_phase && !all_phase)
    for (const std::string& name : a.dofs)
      if (!dofs.at(name).has("phase_deg")) dofs.at(name).fail("a \"phase_deg\" at every DOF when any has one", "none");
  if (phases == PhaseAssumption::given && !any_phase)
    dofs.at(a.dofs.front()).fail("a \"phase_deg\" at every DOF for the given phase assumption", "none");
  if (any_phase) {
    a.phase_rad = Eigen::Map<Eigen::VectorXd>(ph.data(), static_cast<Eigen::Index>(ph.size()));
    a.reference_dof = a.dofs.front();
    if (auto r = root.find("reference_dof")) {
      a.reference_dof = r->string();
      if (std::find(a.dofs.begin(), a.dofs.end(), a.reference_dof) == a.dofs.end())
        r->fail("one of the measured DOF (" + quoted_list(a.dofs) + ")", "'" + a.reference_dof + "'");
    }
    const auto ref = std::find(a.dofs.begin(), a.dofs.end(), a.reference_dof) - a.dofs.begin();
    const double shift = a.phase_rad(ref);
    a.phase_rad.array() -= shift;
  } else if (auto r = root.find("reference_dof")) {
    r->fail("no \"reference_dof\" without phases", "\"" + r->string() + "\"");
  }
  return a;
}

}  // namespace

TremorTimeSeries parse_time_series_csv(const std::string& text, const std::string& source, const std::vector<std::string>& dof_names) {
  TremorTimeSeries s;
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  std::size_t header_line = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;  // blank lines and comments
    std::vector<std::string> fields = split_fields(t);
    if (header.empty()) {
      header = fields;
      header_line = line_no;
      if (header.size() < 2)
        throw InputError(source, where(line_no, 1), "a header of a time column and one column per DOF (for example time_s,FPS,WFE)",
                         short_text(t));
      if (header[0] != "time_s" && header[0] != "time")
        throw InputError(source, where(line_no, 1), "the time column (\"time_s\" or \"time\", in s) first", short_text(header[0]));
      for (std::size_t c = 1; c < header.size(); ++c) {
        if (std::find(dof_names.begin(), dof_names.end(), header[c]) == dof_names.end())
          throw InputError(source, where(line_no, c + 1), "a DOF of the model (" + quoted_list(dof_names) + ")", short_text(header[c]));
        if (std::find(header.begin() + 1, header.begin() + static_cast<long>(c), header[c]) != header.begin() + static_cast<long>(c))
          throw InputError(source, where(line_no, c + 1), "each DOF's column once", "'" + header[c] + "' again");
      }
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(source, where(line_no, 1), std::to_string(header.size()) + " fields, as in the header", std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const char* b = fields[c].c_str();
      char* e = nullptr;
      errno = 0;
      const double v = std::strtod(b, &e);
      if (fields[c].empty() || e == b || *e != '\0' || !std::isfinite(v) || errno == ERANGE)
        throw InputError(source, where(line_no, c + 1), c == 0 ? "a finite time (s)" : "a finite angle (degrees)", short_text(fields[c]));
      row[c] = v;
    }
    if (rows.size() >= max_series_samples)
      throw InputError(source, where(line_no, 1), "at most " + std::to_string(max_series_samples) + " samples", "more");
    if (!rows.empty() && !(row[0] > rows.back()[0]))
      throw InputError(source, where(line_no, 1), "times increasing from row to row", std::to_string(row[0]) + " s after " +
                                                                                       std::to_string(rows.back()[0]) + " s");
    rows.push_back(std::move(row));
  }
  if (header.empty()) throw InputError(source, "", "a CSV time series (a header time_s,DOF,... and rows of numbers)", "no header");
  if (rows.size() < 16)
    throw InputError(source, where(header_line, 1), "at least 16 samples", std::to_string(rows.size()));
  const auto n = static_cast<Eigen::Index>(rows.size());
  s.time_s.resize(n);
  s.angle_rad.resize(n, static_cast<Eigen::Index>(header.size() - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    s.time_s(i) = rows[static_cast<std::size_t>(i)][0];
    for (Eigen::Index c = 0; c + 1 < static_cast<Eigen::Index>(header.size()); ++c)
      s.angle_rad(i, c) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(c + 1)] * deg;
  }
  s.dofs.assign(header.begin() + 1, header.end());
  // Uniform sampling: every step within 1% of the mean step (text rounding of the times allowed).
  const double mean_step = (s.time_s(n - 1) - s.time_s(0)) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i) {
    const double step = s.time_s(i) - s.time_s(i - 1);
    if (std::abs(step - mean_step) > 0.01 * mean_step) {
      // The data line of sample i: count the lines again (comments and blank lines skipped).
      std::istringstream again(text);
      std::size_t ln = 0, data = 0, found_line = 0;
      while (std::getline(again, line)) {
        ++ln;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#' || ln == header_line) continue;
        if (static_cast<Eigen::Index>(data++) == i) {
          found_line = ln;
          break;
        }
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "a uniform time column (every step within 1%% of the mean step, %.6g s)", mean_step);
      char got[96];
      std::snprintf(got, sizeof got, "a step of %.6g s", step);
      throw InputError(source, where(found_line, 1), buf, got);
    }
  }
  return s;
}

TremorMeasurement load_measurement(const std::string& path, const std::vector<std::string>& dof_names,
                                   const std::vector<std::string>& muscle_names) {
  const std::string text = io_detail::read_text_file(path);
  TremorMeasurement m;
  m.path = path;
  m.name = std::filesystem::path(path).stem().string();
  m.input_files = {path};
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') {
    m.series = parse_time_series_csv(text, path, dof_names);
    return m;
  }
  const nlohmann::json doc = io_detail::parse_json_text(text, path);
  const Node root(doc, path, "");
  root.expect_object();
  root.allow_only({"format", "name", "description", "notes", "phases", "tolerance_deg", "frequency_hz", "dofs", "reference_dof",
                   "input_phases_deg", "time_series"});
  const Node format = root.at("format");
  if (format.string() != "tremor-measurement/1") format.fail("\"tremor-measurement/1\"");
  if (auto n = root.find("name")) m.name = n->string();
  if (auto d = root.find("description")) m.description = d->string();
  if (auto p = root.find("phases")) {
    try {
      m.phases = parse_phase_assumption(p->string());
    } catch (const std::invalid_argument&) {
      p->fail("one of sum, rms, given");
    }
  }
  if (auto t = root.find("tolerance_deg")) m.tolerance_rad = t->non_negative_number() * deg;
  if (auto ip = root.find("input_phases_deg")) {
    ip->expect_object();
    if (m.phases != PhaseAssumption::given) ip->fail("no \"input_phases_deg\" unless \"phases\" is \"given\"", "input phases");
    for (auto it = ip->json().begin(); it != ip->json().end(); ++it) {
      const Node item = ip->at(it.key());
      if (std::find(muscle_names.begin(), muscle_names.end(), it.key()) == muscle_names.end())
        item.fail("a muscle of the model (" + quoted_list(muscle_names) + ")", "'" + it.key() + "'");
      m.input_phase_rad.emplace_back(it.key(), item.number() * deg);
    }
  }
  if (auto ts = root.find("time_series")) {
    for (const char* key : {"frequency_hz", "dofs", "reference_dof"})
      if (root.has(key))
        root.at(key).fail(std::string("no \"") + key + "\" beside \"time_series\" (the series gives the frequency and the DOF)",
                          std::string("\"") + key + "\"");
    const std::string csv = resolve_relative(path, ts->string());
    if (csv == path) ts->fail("a CSV file other than this one", "'" + ts->string() + "'");
    m.series = parse_time_series_csv(io_detail::read_text_file(csv), csv, dof_names);
    m.input_files.push_back(csv);
    return m;
  }
  if (!root.has("dofs") && !root.has("frequency_hz"))
    throw InputError(path, "", "\"frequency_hz\" and \"dofs\" (amplitudes per DOF), or \"time_series\" (a CSV file)", "neither");
  m.amplitudes = read_amplitudes(root, dof_names, m.phases);
  return m;
}

}  // namespace tremor
