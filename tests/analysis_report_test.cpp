// The results folder of `tremor analyse`: report.md with its contents and figures, the CSV behind
// every figure, the gnuplot driver, and the refusals (missing gnuplot, existing folder).
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/report/plot.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

using namespace tremor;
namespace fs = std::filesystem;

namespace {

/// RFC 4180 CSV (quoted cells may hold commas, quotes and newlines).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cell += ch;
      }
    } else if (ch == '"') {
      quoted = true;
      any = true;
    } else if (ch == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (ch == '\n') {
      row.push_back(cell);
      rows.push_back(row);
      row.clear();
      cell.clear();
      any = false;
    } else {
      cell += ch;
      any = true;
    }
  }
  if (any) {
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

/// Every CSV in the folder: parses, has a header and rows of the header's width. Returns the
/// number of data rows per file.
std::map<std::string, std::size_t> check_csvs(const fs::path& folder) {
  std::map<std::string, std::size_t> rows;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() != ".csv") continue;
    const auto table = parse_csv(test::read_text(e.path().string()));
    const std::string name = e.path().filename().string();
    INFO(name);
    REQUIRE(table.size() >= 2);
    const std::size_t width = table[0].size();
    CHECK(width >= 2);
    for (const auto& h : table[0]) CHECK_FALSE(h.empty());
    for (std::size_t r = 1; r < table.size(); ++r) {
      INFO("row " << r);
      CHECK(table[r].size() == width);
    }
    rows[name] = table.size() - 1;
  }
  return rows;
}

std::set<std::string> files_with(const fs::path& folder, const std::string& extension) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == extension) out.insert(e.path().filename().string());
  return out;
}

/// Links of the report: image targets and in-page anchors, and the anchors it defines.
struct ReportLinks {
  std::set<std::string> images, files, anchors_linked, anchors_defined;
};
ReportLinks links_of(const std::string& md) {
  ReportLinks l;
  const std::regex image(R"re(!\[[^\]]*\]\(([^)]+)\))re"), link(R"re([^!]\[[^\]]*\]\(([^)#]+)\))re"),
      anchor(R"re(\]\(#([^)]+)\))re"), defined(R"re(<a id="([^"]+)"></a>)re");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it) l.images.insert((*it)[1]);
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it) l.files.insert((*it)[1]);
  for (auto it = std::sregex_iterator(md.begin(), md.end(), anchor); it != std::sregex_iterator(); ++it) l.anchors_linked.insert((*it)[1]);
  for (auto it = std::sregex_iterator(md.begin(), md.end(), defined); it != std::sregex_iterator(); ++it) l.anchors_defined.insert((*it)[1]);
  return l;
}

/// The two-DOF test model as a problem file in `dir`: every analysis, a short record.
std::string two_dof_problem(const std::string& dir, const std::string& extra = "") {
  test::write_text(dir + "/two_dof.json", model_to_json(test::two_dof_model()));
  const std::string problem = dir + "/problem.json";
  test::write_text(problem, R"({
  "format": "tremor-analysis-problem/1",
  "name": "two_dof",
  "description": "A two-DOF, three-muscle test model.",
  "model": "two_dof.json",
  "band_hz": {"low": 4, "high": 12, "step": 1},
  "reference_frequency_hz": 8,
  "distal_dofs": ["Q"],
  "forearm_muscles": ["C"],
  "time_domain": {"input": "A", "shape": "triangle", "frequency_hz": 5, "width_s": 0.11, "duration_s": 1.5, "dt_s": 0.002},
  "impulse": {"dt_s": 0.002, "duration_s": 4},
  "sensitivity": {"time_constants_ms": [[15, 40], [30, 80]], "impedance_scales": [0.5, 2],
                  "pulse_widths_s": [0.05, 0.11, 0.2], "harmonics": 6}
  )" + extra + "}\n");
  return problem;
}

const std::vector<std::string> every_figure{"fig_time_domain",  "fig_impulse_responses",    "fig_magnitude_ratios",
                                            "fig_phasors",      "fig_magnitude_table",      "fig_top_contributors",
                                            "fig_coupling",     "fig_sensitivity_variants", "fig_sensitivity_pulses"};
const std::vector<std::string> every_csv{
    "time_domain.csv",       "time_domain_steady_state.csv", "impulse_responses.csv",   "settling_times.csv",
    "magnitude_ratios.csv",  "magnitude_curves.csv",         "phasors.csv",             "magnitude_table.csv",
    "magnitude_row_means.csv", "magnitude_column_means.csv", "top_dof_per_input.csv",   "top_input_per_dof.csv",
    "coupling.csv",          "coupling_summary.csv",         "sensitivity_variants.csv", "sensitivity_pulses.csv",
    "principles.csv"};

/// The checks shared by every complete results folder.
void check_complete_folder(const fs::path& out, std::size_t n, std::size_t p, std::size_t band, bool plots) {
  REQUIRE(fs::is_directory(out));
  CHECK(fs::exists(out / "analysis.json"));
  REQUIRE(fs::exists(out / "report.md"));
  for (const auto& f : every_figure) {
    INFO(f);
    CHECK(fs::exists(out / (f + ".gp")));
    CHECK(fs::exists(out / (f + ".svg")) == plots);
    CHECK(fs::exists(out / (f + ".png")) == plots);
  }
  const auto rows = check_csvs(out);
  for (const auto& c : every_csv) {
    INFO(c);
    CHECK(rows.count(c) == 1);
  }
  CHECK(rows.at("magnitude_ratios.csv") == band);
  CHECK(rows.at("top_dof_per_input.csv") == band);
  CHECK(rows.at("top_input_per_dof.csv") == band);
  CHECK(rows.at("magnitude_curves.csv") == n * p);
  CHECK(rows.at("coupling.csv") == n * p);
  CHECK(rows.at("settling_times.csv") == n);
  CHECK(rows.at("magnitude_table.csv") == n);
  CHECK(rows.at("magnitude_row_means.csv") == n);
  CHECK(rows.at("magnitude_column_means.csv") == p);
  CHECK(rows.at("phasors.csv") == p);
  CHECK(rows.at("time_domain_steady_state.csv") == n);
  CHECK(rows.at("principles.csv") == 4);
  CHECK(rows.at("sensitivity_variants.csv") % n == 0);
  CHECK(rows.at("impulse_responses.csv") <= 301);
  CHECK(rows.at("time_domain.csv") <= 1001);

  const std::string md = test::read_text((out / "report.md").string());
  CHECK_THAT(md, Catch::StartsWith("# Tremor propagation study: "));
  CHECK_THAT(md, Catch::Contains("## Contents"));
  CHECK_THAT(md, Catch::Contains("## How to read this report"));
  CHECK_THAT(md, Catch::Contains("## What the problem asked"));
  const ReportLinks l = links_of(md);
  // The contents link every section, and every section is linked.
  for (const auto& a : l.anchors_linked) {
    INFO(a);
    CHECK(l.anchors_defined.count(a) == 1);
  }
  CHECK(l.anchors_defined.size() == 10);  // nine analyses and the file list
  CHECK(l.anchors_linked == l.anchors_defined);
  // Every figure that exists is embedded (as SVG) and linked (PNG), and every link resolves.
  CHECK(l.images == (plots ? files_with(out, ".svg") : std::set<std::string>{}));
  for (const auto& png : files_with(out, ".png")) CHECK(l.files.count(png) == 1);
  for (const auto& f : l.files) {
    INFO(f);
    CHECK(fs::exists(out / f));
  }
  for (const auto& c : every_csv) CHECK(l.files.count(c) == 1);
  for (int fig = 1; fig <= static_cast<int>(every_figure.size()); ++fig)
    CHECK_THAT(md, Catch::Contains("**Figure " + std::to_string(fig) + ".**"));
  CHECK_THAT(md, Catch::Contains("| DOF \\ "));  // the settling-time and magnitude tables
  if (!plots) CHECK_THAT(md, Catch::Contains("Figures were skipped"));
}

std::size_t folder_bytes(const fs::path& folder) {
  std::size_t total = 0;
  for (const auto& e : fs::directory_iterator(folder)) total += fs::file_size(e.path());
  return total;
}

bool staging_left_in(const fs::path& parent) {
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename().string().find(".staging-") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("analyse writes the full report for a small synthetic model", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-two-dof");
  const std::string problem = two_dof_problem(dir);
  const fs::path out = fs::path(dir) / "results";
  const auto r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_complete_folder(out, 2, 3, 9, true);
  const std::string md = test::read_text((out / "report.md").string());
  CHECK_THAT(md, Catch::Contains("Model **two_dof**"));
  CHECK_THAT(md, Catch::Contains("A two-DOF, three-muscle test model."));
  CHECK_THAT(md, Catch::Contains("The 1 distal DOF (Q) carry"));
  CHECK_THAT(md, Catch::Contains("The 1 forearm muscle (C) contribute"));
  // The scripts are standalone: gnuplot redraws a figure from the folder's files.
  fs::remove(out / "fig_phasors.svg");
  const int status = std::system(("cd " + out.string() + " && gnuplot fig_phasors.gp 2>/dev/null").c_str());
  CHECK(status == 0);
  CHECK(fs::exists(out / "fig_phasors.svg"));
  fs::remove_all(dir);
}

TEST_CASE("analyse problems/corie2019.json: every figure of the paper, a folder small enough to commit", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-corie");
  const fs::path out = fs::path(dir) / "corie2019";
  const auto r = test::run_cli("analyse " + test::source_path("problems/corie2019.json") + " --out " + out.string() + " --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_complete_folder(out, 7, 15, 33, true);
  CHECK(folder_bytes(out) < 5'000'000);
  const std::string md = test::read_text((out / "report.md").string());
  // Prose drawn from the numbers of this model.
  CHECK_THAT(md, Catch::Contains("Every curve falls across the band"));
  CHECK_THAT(md, Catch::Contains("The 3 distal DOF (FPS, WFE, WRUD) carry 83.5% of the summed magnitude"));
  CHECK_THAT(md, Catch::Contains("Inertial coupling is therefore the main route"));
  CHECK_THAT(md, Catch::Contains("| 1 | The distribution of tremor depends strongly on musculoskeletal dynamics"));
  CHECK_THAT(md, Catch::Contains("| DOF \\ muscle | DELT1 | DELT2 |"));
  fs::remove_all(dir);
}

TEST_CASE("analyse --no-plots writes everything but the images", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-no-plots");
  const fs::path out = fs::path(dir) / "results";
  // No gnuplot is needed without figures.
  const auto r = test::run_cli("analyse " + two_dof_problem(dir) + " --out " + out.string() + " --quiet --no-plots --gnuplot /nonexistent/gnuplot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_complete_folder(out, 2, 3, 9, false);
  CHECK(files_with(out, ".svg").empty());
  CHECK(files_with(out, ".png").empty());
  const std::string md = test::read_text((out / "report.md").string());
  CHECK(md.find("![") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("analyse with a missing gnuplot fails cleanly and leaves no results folder", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-no-gnuplot");
  const fs::path out = fs::path(dir) / "results";
  const auto r = test::run_cli("analyse " + two_dof_problem(dir) + " --out " + out.string() + " --quiet --gnuplot /nonexistent/gnuplot");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::StartsWith("tremor: error: cannot run gnuplot '/nonexistent/gnuplot': No such file or directory"));
  CHECK_THAT(r.err, Catch::Contains("--no-plots"));
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(staging_left_in(dir));
  fs::remove_all(dir);
}

TEST_CASE("analyse refuses an existing results folder unless --force", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-existing");
  const std::string problem = two_dof_problem(dir);
  const fs::path out = fs::path(dir) / "results";
  fs::create_directories(out);
  test::write_text((out / "keep.txt").string(), "previous results\n");
  auto r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet --no-plots");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(out.string() + " exists; choose another --out or pass --force to replace it"));
  CHECK(test::read_text((out / "keep.txt").string()) == "previous results\n");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(out)) entries += e.path().filename() != "";
  CHECK(entries == 1);
  CHECK_FALSE(staging_left_in(dir));

  // --force replaces only a folder this tool wrote: this one, made by hand, is kept.
  r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet --no-plots --force");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(out.string() + " exists and is not a results folder written by tremor"));
  CHECK(test::read_text((out / "keep.txt").string()) == "previous results\n");

  fs::remove_all(out);
  r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet --no-plots");
  REQUIRE(r.exit_code == 0);
  test::write_text((out / "keep.txt").string(), "previous results\n");
  r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet --no-plots --force");
  CHECK(r.exit_code == 0);
  CHECK_FALSE(fs::exists(out / "keep.txt"));
  CHECK(fs::exists(out / "report.md"));
  CHECK_FALSE(staging_left_in(dir));
  fs::remove_all(dir);
}

TEST_CASE("a torque-input study with some analyses reports only those", "[report][cli]") {
  const std::string dir = test::temp_dir("analysis-report-torque");
  const std::string problem = dir + "/torque.json";
  test::write_text(problem, R"({
  "format": "tremor-analysis-problem/1",
  "name": "torque_subset",
  "model": ")" + test::source_path("problems/models/corie2019_default.json") + R"(",
  "input": "torque",
  "band_hz": {"low": 4, "high": 12, "step": 2},
  "analyses": ["magnitude", "phasors", "principles"]
})");
  const fs::path out = fs::path(dir) / "results";
  const auto r = test::run_cli("analyse " + problem + " --out " + out.string() + " --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(files_with(out, ".svg") == std::set<std::string>{"fig_magnitude_ratios.svg", "fig_phasors.svg"});
  CHECK(files_with(out, ".png") == std::set<std::string>{"fig_magnitude_ratios.png", "fig_phasors.png"});
  const auto rows = check_csvs(out);
  CHECK(rows.at("magnitude_ratios.csv") == 5);
  CHECK(rows.at("phasors.csv") == 7);
  CHECK(rows.at("principles.csv") == 4);
  CHECK(rows.count("impulse_responses.csv") == 0);
  CHECK(rows.count("coupling.csv") == 0);
  const std::string md = test::read_text((out / "report.md").string());
  const ReportLinks l = links_of(md);
  CHECK(l.anchors_defined == std::set<std::string>{"1-magnitude-ratios-over-the-band", "2-phasors-at-8-hz",
                                                    "3-principles-of-tremor-propagation", "files-in-this-folder"});
  CHECK(l.anchors_linked == l.anchors_defined);
  CHECK(l.images == files_with(out, ".svg"));
  CHECK_THAT(md, Catch::Contains("torque input"));
  CHECK_THAT(md, Catch::Contains("mrad/(N m)"));
  CHECK_THAT(md, Catch::Contains("not run: time_domain, impulse, magnitude_table, top_contributors, coupling, sensitivity"));
  CHECK_THAT(md, Catch::Contains("one panel per torque input"));
  CHECK(md.find("a.u.") == std::string::npos);
  CHECK(md.find("forearm muscle") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the gnuplot driver renders SVG and PNG and reports failures with gnuplot's words", "[report][plot]") {
  const fs::path dir = test::temp_dir("plot-driver");
  test::write_text((dir / "line.csv").string(), "x,y\n0,1\n1,3\n2,2\n");
  Figure f;
  f.name = "fig_line";
  f.width_px = 400;
  f.height_px = 300;
  Panel p;
  p.title = "a line_with_underscores";
  p.x.label = "x";
  p.y.label = "y";
  p.plots.push_back(line_clause({"line.csv", "x", "y", "y", palette_colour(Palette::okabe_ito, 0)}));
  p.key = "top left";
  f.body = panel_script(p);
  f.data_files = {"line.csv"};
  PlotOptions o;
  const RenderedFigure r = render_figure(f, dir, o);
  CHECK(r.script == "fig_line.gp");
  CHECK(r.images == std::vector<std::string>{"fig_line.svg", "fig_line.png"});
  CHECK(r.warnings.empty());
  CHECK_THAT(test::read_text((dir / "fig_line.svg").string()), Catch::Contains("a line_with_underscores"));
  const std::string png = test::read_text((dir / "fig_line.png").string());
  CHECK(png.substr(1, 3) == "PNG");

  // Several at once, and only the scripts when not drawing.
  Figure g = f;
  g.name = "fig_line_2";
  const auto both = render_figures({f, g}, dir, o);
  CHECK(both.size() == 2);
  CHECK(fs::exists(dir / "fig_line_2.png"));
  Figure h = f;
  h.name = "fig_script_only";
  CHECK(render_figure(h, dir, o, false).images.empty());
  CHECK(fs::exists(dir / "fig_script_only.gp"));
  CHECK_FALSE(fs::exists(dir / "fig_script_only.svg"));

  // A failing script: OutputError naming the script, with gnuplot's message.
  Figure bad = f;
  bad.name = "fig_bad";
  bad.body = "plot 'line.csv' using 1:2 with nonsense\n";
  const std::string e = test::message_of<OutputError>([&] { render_figure(bad, dir, o); });
  CHECK_THAT(e, Catch::Contains("fig_bad.gp"));
  CHECK_THAT(e, Catch::Contains("gnuplot ('gnuplot') failed"));
  CHECK_THAT(e, Catch::Contains("unrecognized plot type"));  // gnuplot's own words
  CHECK_FALSE(fs::exists(dir / "fig_bad.svg"));

  // A missing data file, and a missing executable.
  Figure missing = f;
  missing.name = "fig_missing";
  missing.data_files = {"absent.csv"};
  CHECK_THAT(test::message_of<OutputError>([&] { render_figure(missing, dir, o); }), Catch::Contains("absent.csv"));
  PlotOptions none;
  none.gnuplot = "/nonexistent/gnuplot";
  CHECK_THAT(test::message_of<OutputError>([&] { render_figure(f, dir, none); }),
             Catch::StartsWith("cannot run gnuplot '/nonexistent/gnuplot': No such file or directory"));
  CHECK_THAT(test::message_of<OutputError>([&] { gnuplot_version("/nonexistent/gnuplot"); }), Catch::Contains("/nonexistent/gnuplot"));
  CHECK_THAT(gnuplot_version("gnuplot"), Catch::StartsWith("gnuplot "));
  fs::remove_all(dir);
}

TEST_CASE("gnuplot text helpers quote and place labels", "[report][plot]") {
  CHECK(gp_quote("a \"b\" \\c") == "\"a \\\"b\\\" \\\\c\"");
  CHECK(gp_column("x") == "(column(\"x\"))");
  CHECK(gp_column("x", 1000) == "(column(\"x\")*1000)");
  CHECK(gp_colour_int("#0072B2") == "0x0072B2");
  CHECK(gp_tics("x", {"SFE", "SAA"}) == "set xtics (\"SFE\" 0, \"SAA\" 1)\n");
  CHECK(palette_colour(Palette::okabe_ito, 0) == palette_colour(Palette::okabe_ito, 12));
  const auto many = palette_colours(Palette::twenty, 15);
  CHECK(std::set<std::string>(many.begin(), many.end()).size() == 15);
  Multiplot m;
  m.rows = 1;
  m.columns = 2;
  m.panels.resize(2);
  const std::string s = multiplot_script(m);
  CHECK_THAT(s, Catch::StartsWith("set multiplot layout 1,2"));
  CHECK_THAT(s, Catch::EndsWith("unset multiplot\n"));
}
