#include "tremor/report/plot.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace tremor {

namespace fs = std::filesystem;

namespace {

// ---- running a program -------------------------------------------------------------------

struct ProcessOutcome {
  int exec_errno = 0;  ///< non-zero: the program could not be started
  int exit_code = -1;  ///< exit status, or -1 when killed by a signal
  int signal = 0;
  std::string out, err;
};

std::string read_all(int fd) {
  std::string s;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      s.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  return s;
}

/// A started child process; its standard output and error go to temporary files (so that
/// several can run at once without anyone reading pipes).
struct RunningProcess {
  pid_t pid = -1;
  int out_fd = -1, err_fd = -1;
  std::string out_path, err_path;
  int exec_errno = 0;
};

int temp_file(std::string& path, const char* tag) {
  std::string t = (fs::temp_directory_path() / (std::string("tremor-gnuplot-") + tag + "-XXXXXX")).string();
  std::vector<char> buf(t.begin(), t.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw OutputError("cannot create a temporary file in " + fs::temp_directory_path().string() + ": " + std::strerror(errno));
  path = buf.data();
  return fd;
}

void discard(RunningProcess& p) {
  for (int* fd : {&p.out_fd, &p.err_fd})
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
  for (const auto& path : {p.out_path, p.err_path})
    if (!path.empty()) ::unlink(path.c_str());
}

/// Starts args[0] (looked up on PATH) with `args` in `cwd`, stdin from /dev/null. A close-on-exec
/// pipe reports a failed chdir or exec (its errno) before this returns.
RunningProcess start_process(const std::vector<std::string>& args, const fs::path& cwd) {
  RunningProcess p;
  p.out_fd = temp_file(p.out_path, "out");
  p.err_fd = temp_file(p.err_path, "err");
  int exec_pipe[2];
  if (::pipe2(exec_pipe, O_CLOEXEC) != 0) {
    const int e = errno;
    discard(p);
    throw OutputError(std::string("cannot create a pipe: ") + std::strerror(e));
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string dir = cwd.string();
  p.pid = ::fork();
  if (p.pid < 0) {
    const int e = errno;
    ::close(exec_pipe[0]);
    ::close(exec_pipe[1]);
    discard(p);
    throw OutputError(std::string("cannot start ") + args[0] + ": " + std::strerror(e));
  }
  if (p.pid == 0) {
    // Child: only async-signal-safe calls from here on.
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::dup2(p.out_fd, STDOUT_FILENO);
    ::dup2(p.err_fd, STDERR_FILENO);
    int e = 0;
    if (::chdir(dir.c_str()) != 0) {
      e = errno;
    } else {
      ::execvp(argv[0], argv.data());
      e = errno;
    }
    ssize_t ignored = ::write(exec_pipe[1], &e, sizeof e);
    (void)ignored;
    ::_exit(127);
  }
  ::close(exec_pipe[1]);
  int e = 0;
  ssize_t n;
  do n = ::read(exec_pipe[0], &e, sizeof e);
  while (n < 0 && errno == EINTR);
  ::close(exec_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof e)) p.exec_errno = e;
  return p;
}

/// Waits for a started process and collects its outputs.
ProcessOutcome finish_process(RunningProcess& p) {
  ProcessOutcome r;
  r.exec_errno = p.exec_errno;
  int status = 0;
  while (::waitpid(p.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  for (auto [fd, text] : {std::pair{p.out_fd, &r.out}, std::pair{p.err_fd, &r.err}}) {
    ::lseek(fd, 0, SEEK_SET);
    *text = read_all(fd);
  }
  discard(p);
  return r;
}

ProcessOutcome run_process(const std::vector<std::string>& args, const fs::path& cwd) {
  RunningProcess p = start_process(args, cwd);
  return finish_process(p);
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string cannot_run(const std::string& executable, int error) {
  return "cannot run gnuplot '" + executable + "': " + std::strerror(error) +
         " (install gnuplot, name its executable with --gnuplot PATH, or pass --no-plots to skip the figures)";
}

std::string fixed_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const std::vector<std::string>& okabe_ito() {
  // Okabe & Ito (2008) without yellow (illegible on white), then tab10 colours not yet used.
  static const std::vector<std::string> c{"#E69F00", "#56B4E9", "#009E73", "#0072B2", "#D55E00", "#CC79A7", "#000000",
                                          "#999999", "#8C564B", "#BCBD22", "#17BECF", "#7F3C8D"};
  return c;
}

const std::vector<std::string>& twenty() {
  // Tableau 10, then five more saturated colours of distinct hue, then light ones.
  static const std::vector<std::string> c{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                                          "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939", "#e7ba52", "#7b4173",
                                          "#17a589", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5"};
  return c;
}

}  // namespace

// ---- rendering ---------------------------------------------------------------------------

std::string gnuplot_version(const std::string& executable) {
  const ProcessOutcome r = run_process({executable, "--version"}, fs::current_path());
  if (r.exec_errno) throw OutputError(cannot_run(executable, r.exec_errno));
  if (r.exit_code != 0)
    throw OutputError("gnuplot '" + executable + "' --version failed (exit code " + std::to_string(r.exit_code) +
                      (r.signal ? ", signal " + std::to_string(r.signal) : std::string()) + "): " + trimmed(r.err));
  return trimmed(r.out);
}

std::string figure_script(const Figure& f, const PlotOptions& o) {
  std::ostringstream s;
  s << "# " << f.name << ".gp, written by tremor";
  if (!f.description.empty()) s << ": " << f.description;
  s << "\n# Redraws";
  std::vector<std::string> terminals;
  if (o.svg) {
    s << " " << f.name << ".svg";
    terminals.push_back("set terminal svg size " + std::to_string(f.width_px) + "," + std::to_string(f.height_px) +
                        " fixed noenhanced font " + gp_quote(o.font + "," + std::to_string(o.font_size)) +
                        " background rgb \"white\"; set output " + gp_quote(f.name + ".svg"));
  }
  if (o.png) {
    s << (o.svg ? " and " : " ") << f.name << ".png";
    terminals.push_back("set terminal pngcairo size " + std::to_string(f.width_px) + "," + std::to_string(f.height_px) +
                        " noenhanced font " + gp_quote(o.font + "," + std::to_string(std::max(o.font_size - 1, 6))) +
                        " background rgb \"white\"; set output " + gp_quote(f.name + ".png"));
  }
  s << " from the data beside it";
  if (!f.data_files.empty()) {
    s << " (";
    for (std::size_t i = 0; i < f.data_files.size(); ++i) s << (i ? ", " : "") << f.data_files[i];
    s << ")";
  }
  s << ":\n#   gnuplot " << f.name << ".gp\n\n";
  s << "do for [terminal_index = 1:" << terminals.size() << "] {\n";
  for (std::size_t t = 0; t < terminals.size(); ++t)
    s << "  if (terminal_index == " << t + 1 << ") { " << terminals[t] << " }\n";
  s << "  reset\n";
  std::istringstream body(f.body);
  std::string line;
  while (std::getline(body, line)) s << (line.empty() ? "" : "  ") << line << "\n";
  s << "  set output\n}\n";
  return s.str();
}

namespace {

std::vector<std::string> image_names(const Figure& f, const PlotOptions& o) {
  std::vector<std::string> images;
  if (o.svg) images.push_back(f.name + ".svg");
  if (o.png) images.push_back(f.name + ".png");
  return images;
}

/// Writes the script and checks the data files; returns whether gnuplot has to run.
bool prepare(const Figure& f, const fs::path& folder, const PlotOptions& o, bool draw, RenderedFigure& r) {
  if (f.name.empty()) throw OutputError("a figure without a name cannot be rendered");
  r.script = f.name + ".gp";
  write_file_atomically(folder / r.script, figure_script(f, o));
  if (!draw || (!o.svg && !o.png)) return false;
  for (const auto& d : f.data_files)
    if (!fs::exists(folder / d)) throw OutputError("cannot draw " + f.name + ": its data file " + (folder / d).string() + " is missing");
  std::error_code ec;
  for (const auto& i : image_names(f, o)) fs::remove(folder / i, ec);
  return true;
}

/// Checks gnuplot's outcome for one figure; throws OutputError when it failed.
void conclude(const Figure& f, const fs::path& folder, const PlotOptions& o, const ProcessOutcome& p, RenderedFigure& r) {
  const auto images = image_names(f, o);
  std::error_code ec;
  if (p.exec_errno) throw OutputError(cannot_run(o.gnuplot, p.exec_errno));
  if (p.exit_code != 0) {
    for (const auto& i : images) fs::remove(folder / i, ec);
    throw OutputError("gnuplot ('" + o.gnuplot + "') failed on the script " + r.script + " of figure " + f.name + " (" +
                      (p.signal ? "signal " + std::to_string(p.signal) : "exit code " + std::to_string(p.exit_code)) +
                      "):\n" + trimmed(p.err));
  }
  for (const auto& i : images)
    if (!fs::exists(folder / i) || fs::file_size(folder / i, ec) == 0)
      throw OutputError("gnuplot ('" + o.gnuplot + "') ran the script " + r.script + " but did not produce " + i +
                        (p.err.empty() ? std::string() : ":\n" + trimmed(p.err)));
  r.images = images;
  r.warnings = trimmed(p.err);
}

}  // namespace

RenderedFigure render_figure(const Figure& f, const fs::path& folder, const PlotOptions& o, bool draw) {
  return render_figures({f}, folder, o, draw).front();
}

std::vector<RenderedFigure> render_figures(const std::vector<Figure>& figures, const fs::path& folder, const PlotOptions& o, bool draw) {
  std::vector<RenderedFigure> out(figures.size());
  std::vector<std::size_t> to_draw;
  for (std::size_t i = 0; i < figures.size(); ++i)
    if (prepare(figures[i], folder, o, draw, out[i])) to_draw.push_back(i);
  long cpus = ::sysconf(_SC_NPROCESSORS_ONLN);
  const std::size_t jobs = static_cast<std::size_t>(o.jobs > 0 ? o.jobs : std::max(1L, cpus));
  // Start up to `jobs` gnuplots, then wait for the oldest before starting the next. Every started
  // process is waited for, even after a failure, before the first error is thrown.
  std::vector<std::pair<std::size_t, RunningProcess>> running;
  std::vector<ProcessOutcome> outcomes(figures.size());
  std::string first_error;
  auto wait_oldest = [&]() {
    auto [index, proc] = running.front();
    running.erase(running.begin());
    outcomes[index] = finish_process(proc);
    if (first_error.empty()) {
      try {
        conclude(figures[index], folder, o, outcomes[index], out[index]);
      } catch (const OutputError& e) {
        first_error = e.what();
      }
    }
  };
  for (std::size_t i : to_draw) {
    if (!first_error.empty()) break;
    while (running.size() >= jobs) wait_oldest();
    if (!first_error.empty()) break;
    try {
      running.emplace_back(i, start_process({o.gnuplot, out[i].script}, folder));
    } catch (const OutputError& e) {
      first_error = e.what();
    }
  }
  while (!running.empty()) wait_oldest();
  if (!first_error.empty()) throw OutputError(first_error);
  return out;
}

// ---- composing scripts --------------------------------------------------------------------

std::string gp_quote(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

std::string gp_column(const std::string& name, double scale) {
  const std::string c = "column(" + gp_quote(name) + ")";
  if (scale == 1.0) return "(" + c + ")";
  return "(" + c + "*" + fixed_number(scale) + ")";
}

std::string gp_colour_int(const std::string& hex) {
  const std::string digits = !hex.empty() && hex[0] == '#' ? hex.substr(1) : hex;
  return "0x" + digits;
}

std::string gp_colour_array(const std::string& name, const std::vector<std::string>& colours) {
  std::string s = "array " + name + "[" + std::to_string(std::max<std::size_t>(colours.size(), 1)) + "] = [";
  if (colours.empty()) s += "0x999999";
  for (std::size_t i = 0; i < colours.size(); ++i) s += (i ? ", " : "") + gp_colour_int(colours[i]);
  return s + "]\n";
}

std::string gp_colour_lookup(const std::string& name, const std::vector<std::string>& keys, const std::vector<std::string>& colours) {
  std::string s = name + "(s) = ";
  for (std::size_t i = 0; i < keys.size() && i < colours.size(); ++i)
    s += "(s eq " + gp_quote(keys[i]) + ") ? " + gp_colour_int(colours[i]) + " : ";
  return s + "0xbbbbbb\n";
}

std::string gp_tics(const std::string& axis, const std::vector<std::string>& labels, const std::string& options) {
  std::string s = "set " + axis + "tics " + (options.empty() ? "" : options + " ") + "(";
  for (std::size_t i = 0; i < labels.size(); ++i) s += (i ? ", " : "") + gp_quote(labels[i]) + " " + std::to_string(i);
  return s + ")\n";
}

std::string palette_colour(Palette p, std::size_t i) {
  const auto& c = p == Palette::okabe_ito ? okabe_ito() : twenty();
  return c[i % c.size()];
}

std::vector<std::string> palette_colours(Palette p, std::size_t count) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(palette_colour(p, i));
  return out;
}

std::string sequential_palette() {
  // Light yellow to dark blue-purple (viridis, reversed so that larger values are darker).
  return "set palette defined (0 \"#fde725\", 0.25 \"#5ec962\", 0.5 \"#21918c\", 0.75 \"#3b528b\", 1 \"#440154\")\n";
}

namespace {

std::string axis_script(const std::string& name, const Axis& a) {
  std::string s;
  if (!a.label.empty()) s += "set " + name + "label " + gp_quote(a.label) + "\n";
  if (a.log) s += "set logscale " + name + "\n";
  if (!a.range.empty()) s += "set " + name + "range " + a.range + "\n";
  if (a.hide_tic_labels) s += "set format " + name + " \"\"\n";
  else if (!a.format.empty()) s += "set format " + name + " " + gp_quote(a.format) + "\n";
  return s;
}

}  // namespace

std::string panel_script(const Panel& p) {
  std::string s = "reset\n"
                  "set datafile separator comma\n"
                  "set datafile missing \"nan\"\n"
                  "set border 3 lc rgb \"#444444\"\n"
                  "set tics nomirror out scale 0.6\n"
                  "set grid back lc rgb \"#e4e4e4\" lw 1 dt 1\n";
  if (!p.title.empty()) s += "set title " + gp_quote(p.title) + "\n";
  s += axis_script("x", p.x) + axis_script("y", p.y);
  s += p.key == "off" ? std::string("unset key\n") : "set key " + p.key + "\n";
  s += p.settings;
  if (!s.empty() && s.back() != '\n') s += "\n";
  if (p.plots.empty()) {
    // An empty panel keeps its place in the grid.
    s += "unset border\nunset tics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\nplot NaN notitle\n";
    return s;
  }
  s += "plot ";
  for (std::size_t i = 0; i < p.plots.size(); ++i) s += (i ? ", \\\n     " : "") + p.plots[i];
  return s + "\n";
}

std::string screen_margins(double left, double right, double bottom, double top) {
  return "set lmargin at screen " + fixed_number(left) + "\nset rmargin at screen " + fixed_number(right) + "\nset bmargin at screen " +
         fixed_number(bottom) + "\nset tmargin at screen " + fixed_number(top) + "\n";
}

std::string multiplot_script(const Multiplot& m) {
  std::ostringstream s;
  if (m.rows <= 0) {
    s << "set multiplot";
    if (!m.title.empty()) s << " title " << gp_quote(m.title);
    s << "\n";
  } else {
    s << "set multiplot layout " << m.rows << "," << m.columns << " rowsfirst";
    if (!m.title.empty()) s << " title " << gp_quote(m.title);
    s << " margins " << fixed_number(m.left) << "," << fixed_number(m.right) << "," << fixed_number(m.bottom) << ","
      << fixed_number(m.top) << " spacing " << fixed_number(m.x_spacing) << "," << fixed_number(m.y_spacing) << "\n";
  }
  for (const auto& p : m.panels) s << panel_script(p);
  s << m.after;
  if (!m.after.empty() && m.after.back() != '\n') s << "\n";
  s << "unset multiplot\n";
  return s.str();
}

Panel legend_panel(const std::vector<std::pair<std::string, std::string>>& entries, double left, double right, double bottom, double top,
                   int per_row) {
  Panel p;
  p.x.range = "[0:1]";
  p.y.range = "[0:1]";
  const int columns = per_row > 0 ? per_row : static_cast<int>(std::max<std::size_t>(entries.size(), 1));
  p.settings = screen_margins(left, right, bottom, top) + "unset border\nunset tics\nunset grid\n";
  p.key = "inside center center horizontal Left reverse maxcols " + std::to_string(columns) + " samplen 2.5 spacing 1.1 width 1";
  for (const auto& [title, style] : entries) p.plots.push_back("NaN with " + style + " title " + gp_quote(title));
  if (p.plots.empty()) p.plots.push_back("NaN notitle");
  return p;
}

std::string line_clause(const LineSeries& l) {
  std::string s = gp_quote(l.file) + " using " + gp_column(l.x_column, l.x_scale) + ":" + gp_column(l.y_column, l.y_scale) +
                  " with " + l.style;
  if (l.style == "points" || l.style == "linespoints") s += " pt " + std::to_string(l.point_type) + " ps 0.6";
  if (l.style != "points") s += " lw " + fixed_number(l.width) + " dt " + std::to_string(l.dash);
  if (!l.colour.empty()) s += " lc rgb " + gp_quote(l.colour);
  s += l.title.empty() ? " notitle" : " title " + gp_quote(l.title);
  return s;
}

Panel bar_chart_panel(const BarChart& c, const std::string& title, const Axis& y) {
  Panel p;
  p.title = title;
  p.y = y;
  p.settings = "set style data histograms\n"
               "set style histogram clustered gap 1\n"
               "set style fill solid 0.85 border rgb \"#333333\"\n"
               "set boxwidth " + fixed_number(c.bar_width) + "\n"
               "set xtics rotate by -30 left nomirror\n"
               "set grid noxtics ytics\n";
  for (std::size_t i = 0; i < c.value_columns.size(); ++i) {
    std::string clause = (i == 0 ? gp_quote(c.file) : std::string("\"\"")) + " using " + gp_column(c.value_columns[i], c.scale);
    if (i == 0) clause += ":xticlabels(stringcolumn(" + gp_quote(c.label_column) + "))";
    if (i < c.colours.size() && !c.colours[i].empty()) clause += " lc rgb " + gp_quote(c.colours[i]);
    clause += i < c.titles.size() && !c.titles[i].empty() ? " title " + gp_quote(c.titles[i]) : std::string(" notitle");
    p.plots.push_back(clause);
  }
  p.key = c.value_columns.size() > 1 ? "top right" : "off";
  return p;
}

Panel heatmap_panel(const Heatmap& h, const std::string& title) {
  Panel p;
  p.title = title;
  const std::string value = h.scale == 1.0 ? "$3" : "($3*" + fixed_number(h.scale) + ")";
  const std::string drawn = h.log_colour ? "(" + value + " > 0 ? " + value + " : NaN)" : value;
  p.x.range = "[-0.5:" + fixed_number(static_cast<double>(h.columns) - 0.5) + "]";
  p.y.range = "[" + fixed_number(static_cast<double>(h.rows) - 0.5) + ":-0.5]";
  p.settings = sequential_palette() + "set grid noxtics noytics\nset border 15 lc rgb \"#444444\"\nset tics scale 0\n";
  if (h.log_colour) p.settings += "set logscale cb\nset format cb \"%.3g\"\n";
  if (h.colour_min != 0.0 || h.colour_max != 0.0)
    p.settings += "set cbrange [" + fixed_number(h.colour_min) + ":" + fixed_number(h.colour_max) + "]\n";
  if (!h.colour_label.empty()) p.settings += "set cblabel " + gp_quote(h.colour_label) + "\n";
  p.settings += "set xtics rotate by -45 left\n";
  const std::string source = gp_quote(h.file) + " matrix rowheaders columnheaders";
  p.plots.push_back(source + " using 1:2:" + drawn + " with image notitle");
  if (!h.label_format.empty())
    p.plots.push_back(source + " using 1:2:(sprintf(" + gp_quote(h.label_format) + ", " + value + ")):(" + value + " > " +
                      fixed_number(h.label_threshold) + " ? 0xffffff : 0x111111) with labels tc rgb variable font \",9\" notitle");
  return p;
}

}  // namespace tremor
