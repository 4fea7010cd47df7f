// Report sections of the time-domain analyses: the progression of one input through the model,
// and the impulse responses with their settling times.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace tremor::report_detail {

namespace {

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

/// Share of the variance of one period of samples carried by its fundamental (Parseval).
double fundamental_share(const Eigen::VectorXd& x) {
  const auto n = x.size();
  if (n < 3) return std::nan("");
  const double mean = x.mean();
  std::complex<double> c = 0;
  double total = 0;
  for (Eigen::Index s = 0; s < n; ++s) {
    const double v = x(s) - mean;
    total += v * v;
    c += v * std::exp(std::complex<double>(0, -two_pi * static_cast<double>(s) / static_cast<double>(n)));
  }
  return total > 0 ? 2.0 * std::norm(c) / static_cast<double>(n) / total : std::nan("");
}

/// Rounds a plotting window up to a tidy length.
double tidy_up(double t) {
  if (t <= 0) return 1.0;
  const double step = t > 5 ? 1.0 : t > 2 ? 0.5 : t > 0.5 ? 0.1 : 0.05;
  return std::ceil(t / step - 1e-9) * step;
}

std::string shape_words(const PulseTrain& t) {
  switch (t.shape) {
    case PulseShape::triangle: return "triangular pulses " + plain(1000 * t.width_s) + " ms wide";
    case PulseShape::rectangle: return "rectangular pulses " + plain(1000 * t.width_s) + " ms wide";
    case PulseShape::squared_sine: return "squared-sine pulses";
    case PulseShape::double_squared_sine: return "double squared-sine pulses (the second at 3x the frequency)";
    case PulseShape::sine: return "a sinusoid";
  }
  return to_string(t.shape);
}

// ---- time-domain progression ---------------------------------------------------------------

/// The progression's record as the section reads it.
struct Progression {
  const TimeDomainProgression& td;
  const Simulation& sim;
  Eigen::Index samples = 0;   ///< length of the record
  Eigen::Index column = 0;    ///< the driven input's column of activity and force
  Eigen::Index period = 0;    ///< samples per pulse period, clamped to [2, samples]
  bool has_force = false;     ///< muscle input whose force the simulation recorded
  double step_s = 0, duration_s = 0;
  std::string input_column, force_column;  ///< their names in time_domain.csv
  std::string what;                        ///< "torque at X" or "X's activity"
};

std::optional<Progression> progression(const Context& c) {
  if (!c.r.time_domain) return std::nullopt;
  const TimeDomainProgression& td = *c.r.time_domain;
  const Simulation& sim = td.simulation;
  const Eigen::Index T = sim.time_s.size();
  if (T < 2) return std::nullopt;
  const std::size_t driven = c.input_index(td.input);
  const auto col = static_cast<Eigen::Index>(driven == std::string::npos ? 0 : driven);
  const double dt = sim.time_s(1) - sim.time_s(0);
  const auto per = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::llround(1.0 / (td.train.frequency_hz * dt))), 2, T);
  return Progression{td, sim, T, col, per, !c.torque && sim.force_n.cols() > col, dt, sim.time_s(T - 1),
                     c.torque ? "input_torque_" + td.input + "_Nm" : "activity_" + td.input + "_au", "force_" + td.input + "_N",
                     c.torque ? "torque at " + td.input : td.input + "'s activity"};
}

/// Rows to skip between written samples: at most about 1000 rows; when samples must be skipped,
/// prefer a stride that keeps the pulses' corners (start, peak, end, period) on the grid.
Eigen::Index data_stride(const Progression& v) {
  Eigen::Index stride = std::max<Eigen::Index>(1, (v.samples + 999) / 1000);
  if (stride == 1) return stride;
  const PulseTrain& train = v.td.train;
  std::vector<double> corners{1.0 / train.frequency_hz};
  if (train.shape == PulseShape::triangle) corners.insert(corners.end(), {train.width_s / 2, train.width_s});
  if (train.shape == PulseShape::rectangle) corners.push_back(train.width_s);
  for (Eigen::Index k = stride; k <= 4 * stride; ++k) {
    bool fits = true;
    for (double t : corners) {
      const double steps = t / (v.step_s * static_cast<double>(k));
      fits = fits && std::fabs(steps - std::round(steps)) < 1e-6;
    }
    if (fits) return k;
  }
  return stride;
}

DataFile progression_data(const Context& c, const Progression& v) {
  const Simulation& sim = v.sim;
  const Eigen::Index stride = data_stride(v);
  std::vector<std::string> header{"time_s", v.input_column};
  if (v.has_force) header.push_back(v.force_column);
  for (const auto& d : c.r.dofs) header.push_back("torque_" + d + "_Nm");
  for (const auto& d : c.r.dofs) header.push_back("q_" + d + "_rad");
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index t = 0; t < v.samples; t += stride) {
    std::vector<std::string> row{format_number(sim.time_s(t), 10), format_number(sim.activity(t, v.column), 7)};
    if (v.has_force) row.push_back(format_number(sim.force_n(t, v.column), 7));
    for (Eigen::Index i = 0; i < sim.torque_n_m.cols(); ++i) row.push_back(format_number(sim.torque_n_m(t, i), 7));
    for (Eigen::Index i = 0; i < sim.displacement.cols(); ++i) row.push_back(format_number(sim.displacement(t, i), 7));
    rows.push_back(std::move(row));
  }
  const std::string sampling =
      stride > 1 ? ", sampled every " + plain(1000 * v.step_s * static_cast<double>(stride)) + " ms (the simulation step is " +
                       plain(1000 * v.step_s) + " ms)"
                 : std::string();
  return {"time_domain.csv", csv_table(header, rows),
          std::string("the time-domain progression: time_s, the input (") + (c.torque ? "N m" : "a.u.") + ")" +
              (v.has_force ? ", its force (N)" : "") + ", the torque at every DOF (N m) and every displacement (rad)" + sampling};
}

/// The last period of the record, per DOF.
struct SteadyState {
  Eigen::VectorXd share;       ///< the fundamental's share of the displacement's variance
  std::vector<bool> steady;    ///< the last two periods agree within 5%
  double input_share = 0;      ///< the same share for the input
  double min_share = std::numeric_limits<double>::infinity();  ///< smallest finite share of a steady DOF
  std::vector<std::string> drifting;  ///< the DOF that are not steady
  Eigen::Index top = 0, bottom = 0;   ///< DOF of the largest and smallest peak to peak
};

/// A DOF whose last two periods differ (mean or peak to peak by more than 5% of its peak to peak)
/// has not reached its steady state within the record.
SteadyState steady_state(const Context& c, const Progression& v) {
  const Eigen::Index T = v.samples, per = v.period;
  SteadyState ss;
  ss.share.resize(static_cast<Eigen::Index>(c.n));
  ss.steady.assign(c.n, true);
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const Eigen::VectorXd q = v.sim.displacement.col(ii);
    ss.share(ii) = fundamental_share(q.tail(per));
    if (T >= 2 * per) {
      const Eigen::VectorXd last = q.tail(per), prev = q.segment(T - 2 * per, per);
      const double p2p = last.maxCoeff() - last.minCoeff(), p2p_prev = prev.maxCoeff() - prev.minCoeff();
      ss.steady[i] = std::fabs(last.mean() - prev.mean()) <= 0.05 * p2p && std::fabs(p2p - p2p_prev) <= 0.05 * p2p;
    }
    if (!ss.steady[i]) ss.drifting.push_back(c.r.dofs[i]);
    else if (std::isfinite(ss.share(ii))) ss.min_share = std::min(ss.min_share, ss.share(ii));
  }
  ss.input_share = fundamental_share(v.sim.activity.col(v.column).tail(per));
  v.td.steady_peak_to_peak_rad.maxCoeff(&ss.top);
  v.td.steady_peak_to_peak_rad.minCoeff(&ss.bottom);
  return ss;
}

DataFile steady_state_data(const Context& c, const Progression& v, const SteadyState& ss) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    rows.push_back({c.r.dofs[i], format_number(v.td.steady_peak_to_peak_rad(ii)), format_number(ss.share(ii)), ss.steady[i] ? "1" : "0"});
  }
  return {"time_domain_steady_state.csv", csv_table({"dof", "peak_to_peak_rad", "fundamental_share", "steady"}, rows),
          "per DOF, the peak-to-peak displacement (rad) over the last period, the share of its variance carried by the "
          "fundamental, and whether the last two periods agree within 5% (1) or the DOF is still drifting (0)"};
}

std::string steady_state_table(const Context& c, const Progression& v, const SteadyState& ss) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    rows.push_back({c.r.dofs[i], sig(1000 * v.td.steady_peak_to_peak_rad(ii)), percent(ss.share(ii), 2), ss.steady[i] ? "yes" : "no: still drifting"});
  }
  return md_table({"DOF", "peak to peak over the last period (mrad)", "fundamental share", "steady"}, rows);
}

/// The DOF the input acts on directly: those whose torque ever exceeds 1e-9 of the largest.
std::vector<std::string> torqued_dofs(const Context& c, const Simulation& sim) {
  const double tmax = sim.torque_n_m.cwiseAbs().maxCoeff();
  std::vector<std::string> torqued;
  for (Eigen::Index i = 0; i < sim.torque_n_m.cols(); ++i)
    if (sim.torque_n_m.col(i).cwiseAbs().maxCoeff() > 1e-9 * tmax) torqued.push_back(c.r.dofs[static_cast<std::size_t>(i)]);
  return torqued;
}

/// " X has not reached a steady state ... ." (with the slowest of its impulse responses when
/// that analysis was run), or nothing when every DOF is steady.
std::string drifting_sentence(const Context& c, const Progression& v, const SteadyState& ss) {
  if (ss.drifting.empty()) return "";
  const bool one = ss.drifting.size() == 1;
  std::string text = " " + join_and(ss.drifting) + (one ? " has" : " have") + " not reached a steady state within the " +
                     plain(v.duration_s) + " s simulated (the last two periods differ by more than 5%), so " + (one ? "its" : "their") +
                     " last-period amplitude still includes the slow transient";
  if (c.r.impulse && v.column < c.r.impulse->settling_time_s.cols()) {
    const Eigen::MatrixXd& st = c.r.impulse->settling_time_s;
    double longest = 0;
    for (std::size_t i = 0; i < c.n; ++i)
      if (!ss.steady[i] && std::isfinite(st(static_cast<Eigen::Index>(i), v.column)))
        longest = std::max(longest, st(static_cast<Eigen::Index>(i), v.column));
    if (longest > 0) text += " (" + v.td.input + "'s impulse responses there settle only after " + fixed(longest, 2) + " s)";
  }
  return text + ".";
}

std::string progression_text(const Context& c, const Progression& v, const SteadyState& ss, const std::vector<std::string>& torqued) {
  const TimeDomainProgression& td = v.td;
  std::string intro = "A train of " + shape_words(td.train) + " at " + plain(td.train.frequency_hz) + " Hz (peak " +
                      plain(td.train.amplitude) + " " + c.input_unit + ") drives " + v.what + " for " + plain(v.duration_s) + " s from rest";
  intro += c.torque ? "; the torque passes straight to the impedance block, which turns it into the displacement of every DOF."
                    : ". The excitation-contraction filter turns the activity into " + td.input + "'s force, its moment arms into torque at " +
                          count_of(torqued.size(), "DOF", "DOF") + " (" + join(torqued) + "), and the impedance into the displacement of every DOF.";
  intro += " Over the last period the largest tremor is in " + c.r.dofs[static_cast<std::size_t>(ss.top)] + " (" +
           sig(1000 * td.steady_peak_to_peak_rad(ss.top)) + " mrad peak to peak), the smallest in " +
           c.r.dofs[static_cast<std::size_t>(ss.bottom)] + " (" + sig(1000 * td.steady_peak_to_peak_rad(ss.bottom)) + " mrad).";
  intro += drifting_sentence(c, v, ss);
  if (std::isfinite(ss.min_share) && std::isfinite(ss.input_share)) {
    intro += std::string(" Over the last period the fundamental carries ") + (ss.min_share >= ss.input_share ? "at least " : "as little as ") +
             percent(ss.min_share, 2) + " of the variance of every " + (ss.drifting.empty() ? "" : "steady ") + "displacement, against " +
             percent(ss.input_share, 2) + " of the input's" +
             (ss.min_share > ss.input_share
                  ? ": the limb strips the pulse train's harmonics, and the steady tremor is close to a sinusoid at the pulse frequency."
                  : ": the output keeps as much of the harmonics as the input, so the fundamental alone does not describe it.");
  }
  return intro;
}

/// Input, force, torque, then one panel per displacement, the last period shaded; `height_px`
/// receives the figure's height.
Multiplot progression_plot(const Context& c, const Progression& v, int& height_px) {
  Multiplot m;
  // Torque input: the torque panel shows the input itself.
  const std::size_t panels = (c.torque ? 1 : v.has_force ? 3 : 2) + c.n;
  m.rows = static_cast<int>(panels);
  m.columns = 1;
  const int height = height_px = static_cast<int>(110 * panels + 90);
  m.left = 0.11;
  m.right = 0.97;
  m.bottom = 55.0 / height;
  m.top = 1.0 - 40.0 / height;
  m.y_spacing = 14.0 / height;
  const double t_last = v.sim.time_s(v.samples - 1), t_period = v.sim.time_s(v.samples - v.period);
  const std::string shade = "set object 1 rect from " + format_number(t_period, 6) + ", graph 0 to " + format_number(t_last, 6) +
                            ", graph 1 fc rgb \"#eeeeee\" fs solid 1.0 noborder behind\n";
  const std::string xr = "[0:" + format_number(t_last, 6) + "]";
  auto panel = [&](const std::string& ylabel) {
    Panel p;
    p.y.label = ylabel;
    p.x.range = xr;
    p.x.hide_tic_labels = true;
    p.settings = "set ytics font \",9\"\nset ylabel offset 1,0\nset xzeroaxis lc rgb \"#aaaaaa\"\n"
                 "set autoscale yfix\nset offsets 0,0,graph 0.08,graph 0.08\n";
    return p;
  };
  auto line = [](const std::string& column, const std::string& colour, double scale, double width) {
    return line_clause({"time_domain.csv", "time_s", column, "", colour, 1, scale, "lines", width});
  };
  const std::string panel_title = v.what + ": " + shape_words(v.td.train) + " at " + plain(v.td.train.frequency_hz) + " Hz";
  if (!c.torque) {
    Panel p = panel("activity (a.u.)");
    p.plots.push_back(line(v.input_column, "#444444", 1, 1.2));
    p.title = panel_title;
    m.panels.push_back(p);
  }
  if (v.has_force) {
    Panel p = panel("force (N)");
    p.plots.push_back(line(v.force_column, "#444444", 1, 1.2));
    m.panels.push_back(p);
  }
  Panel torque = panel("torque (N m)");
  for (std::size_t i = 0; i < c.n; ++i)
    torque.plots.push_back(line_clause({"time_domain.csv", "time_s", "torque_" + c.r.dofs[i] + "_Nm", c.r.dofs[i], c.dof_colours[i], 1, 1, "lines", 1.2}));
  torque.key = "horizontal at graph 1, graph 1.0 right bottom Left reverse font \",9\" samplen 1.5 spacing 0.8";
  if (c.torque) torque.title = panel_title + "; torque at every DOF";
  m.panels.push_back(torque);
  for (std::size_t i = 0; i < c.n; ++i) {
    Panel p = panel(c.r.dofs[i] + " (mrad)");
    p.settings += shade;
    p.plots.push_back(line("q_" + c.r.dofs[i] + "_rad", c.dof_colours[i], 1000, 1.4));
    if (i + 1 == c.n) {
      p.x.hide_tic_labels = false;
      p.x.label = "time (s)";
    }
    m.panels.push_back(p);
  }
  return m;
}

ReportFigure progression_figure(const Context& c, const Progression& v, const SteadyState& ss, const std::vector<std::string>& torqued) {
  const TimeDomainProgression& td = v.td;
  int height = 0;
  const Multiplot m = progression_plot(c, v, height);
  ReportFigure f;
  f.figure = {.name = "fig_time_domain", .width_px = 900, .height_px = height, .body = multiplot_script(m),
              .data_files = {"time_domain.csv"}, .description = "time-domain progression of " + td.input};
  f.title = "time-domain progression of " + td.input;
  const bool steady = ss.drifting.empty();
  f.caption = "Time-domain progression of " + v.what + " through the model: " +
              (c.torque ? std::string("the torque input at every DOF (N m)")
                        : std::string("activity (a.u.), force (N), torque at every DOF (N m)")) +
              " and the displacement of each DOF (mrad, one panel per DOF). " +
              (c.torque ? "Read how the impedance turns the torque pulses at " + td.input + " into displacements: "
                        : "Read the filtering stage by stage: the sharp pulses become a smooth force, the torque has the force's shape at the " +
                              count_of(torqued.size(), "DOF", "DOF") + " the muscle spans, and ") +
              "after the transient every displacement " + (steady ? std::string("settles") : std::string("tends")) +
              " to a near-sinusoid at " + plain(td.train.frequency_hz) + " Hz, largest in " + c.r.dofs[static_cast<std::size_t>(ss.top)] +
              (steady ? std::string() : " (" + join_and(ss.drifting) + " still drifting at the end)") +
              ". Shaded: the last period, over which the peak-to-peak amplitudes of the table are measured.";
  return f;
}

// ---- impulse responses ---------------------------------------------------------------------

/// What the section says about the settling times of every pair.
struct Settling {
  double longest = 0, shortest = std::numeric_limits<double>::infinity();  ///< over the finite times (s)
  std::size_t longest_dof = 0, longest_input = 0, shortest_dof = 0, shortest_input = 0;
  std::size_t unsettled = 0;       ///< pairs not settled within the record
  std::vector<double> dof_median;  ///< per DOF over inputs (s)
  double window_s = 0;             ///< the plotted stretch of the record
};

/// Plot the first 3 s, or until every response has settled if that is sooner (the table gives
/// every settling time); longer only when most responses need longer.
double plot_window(const Eigen::MatrixXd& st, double record_s, double longest_s) {
  std::vector<double> all;
  for (Eigen::Index q = 0; q < st.size(); ++q)
    if (std::isfinite(st.data()[q])) all.push_back(st.data()[q]);
  const double typical = median(all);
  const double cap = std::isfinite(typical) && typical > 3.0 ? tidy_up(typical) : 3.0;
  return std::min({record_s, tidy_up(longest_s > 0 ? 1.02 * longest_s : record_s), cap});
}

Settling settling(const Context& c, const ImpulseResponses& imp) {
  const Eigen::MatrixXd& st = imp.settling_time_s;
  Settling s;
  s.dof_median.resize(c.n);
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<double> values;
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      values.push_back(v);
      if (std::isinf(v)) ++s.unsettled;
      if (!std::isfinite(v)) continue;
      if (v > s.longest) { s.longest = v; s.longest_dof = i; s.longest_input = k; }
      if (v < s.shortest) { s.shortest = v; s.shortest_dof = i; s.shortest_input = k; }
    }
    s.dof_median[i] = median(values);
  }
  s.window_s = plot_window(st, imp.time_s(imp.time_s.size() - 1), s.longest);
  return s;
}

/// The responses over the plotted window, at most ~300 rows.
DataFile impulse_data(const Context& c, const ImpulseResponses& imp, double window_s) {
  const Eigen::Index T = imp.time_s.size();
  const double dt = imp.time_s(1) - imp.time_s(0);
  const auto last = std::min<Eigen::Index>(T - 1, static_cast<Eigen::Index>(std::ceil(window_s / dt - 1e-9)));
  const Eigen::Index stride = std::max<Eigen::Index>(1, (last + 299) / 300);
  std::vector<std::string> header{"time_s"};
  for (std::size_t k = 0; k < c.p; ++k)
    for (std::size_t i = 0; i < c.n; ++i) header.push_back(c.r.inputs[k] + "->" + c.r.dofs[i]);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index t = 0; t <= last; t += stride) {
    std::vector<std::string> row{format_number(imp.time_s(t), 10)};
    for (std::size_t k = 0; k < c.p; ++k)
      for (std::size_t i = 0; i < c.n; ++i) row.push_back(format_number(imp.displacement[k](t, static_cast<Eigen::Index>(i)), 6));
    rows.push_back(std::move(row));
  }
  const std::string unit_si = c.torque ? "rad per N m s" : "rad per a.u. s";
  return {"impulse_responses.csv", csv_table(header, rows),
          "time_s, then the response `<input>-><dof>` of every pair to a unit impulse (" + unit_si + "), over the first " +
              plain(window_s) + " s of the " + plain(imp.time_s(T - 1)) + " s record, every " +
              plain(1000 * dt * static_cast<double>(stride)) + " ms (`tremor impulse` writes the full record at every step)"};
}

DataFile settling_data(const Context& c, const Eigen::MatrixXd& st) {
  std::vector<std::string> header{"dof"};
  for (const auto& in : c.r.inputs) header.push_back(in);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) row.push_back(format_number(st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 6));
    rows.push_back(std::move(row));
  }
  return {"settling_times.csv", csv_table(header, rows),
          "2% settling time (s) of every pair, one row per DOF and one column per input (inf: not settled within the record; "
          "nan: the response never leaves zero)"};
}

std::string settling_table(const Context& c, const ImpulseResponses& imp, const Settling& s) {
  const Eigen::MatrixXd& st = imp.settling_time_s;
  const double record = imp.time_s(imp.time_s.size() - 1);
  std::vector<std::string> header{"DOF \\ " + c.input_word};
  for (const auto& in : c.r.inputs) header.push_back(in);
  header.push_back("median");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      row.push_back(std::isinf(v) ? "> " + sig(record, 2) : std::isnan(v) ? "–" : fixed(v, 2));
    }
    row.push_back(fixed(s.dof_median[i], 2));
    rows.push_back(std::move(row));
  }
  return "Settling times (s), one row per DOF and one column per " + c.input_word + ":\n\n" + md_table(header, rows);
}

/// The distal DOF's median settling time against the others', when the model has both.
std::string distal_settling_sentence(const Context& c, const Eigen::MatrixXd& st) {
  const auto distal = c.distal();
  if (distal.empty() || distal.size() >= c.n) return "";
  std::vector<double> d_values, p_values;
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      (std::find(distal.begin(), distal.end(), i) != distal.end() ? d_values : p_values).push_back(v);
    }
  const double dm = median(d_values), pm = median(p_values);
  if (!std::isfinite(dm) || !std::isfinite(pm)) return "";
  return " The distal DOF (" + join(c.dof_names(distal)) + ") settle in a median of " + fixed(dm, 2) + " s, the other DOF in " +
         fixed(pm, 2) + " s: " + (dm < pm ? "responses settle faster distally." : dm > pm ? "here the distal DOF ring longer." : "no difference.");
}

std::string impulse_text(const Context& c, const ImpulseResponses& imp, const Settling& s) {
  std::string text = "The response of every DOF to a unit impulse of each " + c.input_word + " (" +
                     (c.torque ? "1 N m s of torque" : "1 a.u. s of activity") +
                     "), and the 2% settling time of each pair: the time after which the response stays within 2% of its largest excursion. ";
  if (s.longest > 0)
    text += "Settling times range from " + fixed(s.shortest, 2) + " s (" + c.pair(s.shortest_input, s.shortest_dof) + ") to " +
            fixed(s.longest, 2) + " s (" + c.pair(s.longest_input, s.longest_dof) + ")";
  if (s.unsettled)
    text += "; " + count_of(s.unsettled, "pair has", "pairs have") + " not settled within the " + sig(imp.time_s(imp.time_s.size() - 1)) + " s record";
  text += ". Median settling time per DOF: ";
  std::vector<std::string> med;
  for (std::size_t i = 0; i < c.n; ++i) med.push_back(c.r.dofs[i] + " " + fixed(s.dof_median[i], 2) + " s");
  return text + join(med) + "." + distal_settling_sentence(c, imp.settling_time_s);
}

/// One panel per input, one line per DOF, with a shared key on top.
ReportFigure impulse_figure(const Context& c, const Settling& s) {
  int height = 0;
  Multiplot m = input_grid(c, 0.065, 0.05, height);
  const int cols = m.columns;
  const double window = s.window_s;
  const double tic = window <= 1 ? 0.2 : window <= 2.5 ? 0.5 : window <= 6 ? 1.0 : 2.0;
  const std::string unit = c.torque ? "rad/(N m s)" : "rad/(a.u. s)";
  for (std::size_t k = 0; k < c.p; ++k) {
    Panel p;
    p.title = c.r.inputs[k];
    p.x.range = "[0:" + format_number(window, 6) + "]";
    p.settings = "set xzeroaxis lc rgb \"#999999\"\nset tics font \",9\"\nset format y \"%g\"\nset xtics " + format_number(tic, 3) + "\n";
    if (static_cast<int>(k) + cols >= static_cast<int>(c.p)) p.x.label = "time (s)";
    if (k % static_cast<std::size_t>(cols) == 0) p.y.label = unit;
    for (std::size_t i = 0; i < c.n; ++i)
      p.plots.push_back(line_clause({"impulse_responses.csv", "time_s", c.r.inputs[k] + "->" + c.r.dofs[i], "", c.dof_colours[i], 1, 1,
                                     "lines", 1.3}));
    m.panels.push_back(p);
  }
  std::vector<std::pair<std::string, std::string>> key;
  for (std::size_t i = 0; i < c.n; ++i) key.emplace_back(c.r.dofs[i], "lines lw 2 lc rgb " + gp_quote(c.dof_colours[i]));
  m.after = panel_script(legend_panel(key, 0.1, 0.9, 1.0 - 28.0 / height, 1.0, 0));
  ReportFigure f;
  f.figure = {.name = "fig_impulse_responses", .width_px = 1200, .height_px = height, .body = multiplot_script(m),
              .data_files = {"impulse_responses.csv"}, .description = "impulse responses of every pair"};
  f.title = "impulse responses";
  std::size_t fast = 0, slow = 0;
  for (std::size_t i = 0; i < c.n; ++i) {
    if (s.dof_median[i] < s.dof_median[fast]) fast = i;
    if (s.dof_median[i] > s.dof_median[slow]) slow = i;
  }
  f.caption = "Impulse responses of all " + std::to_string(c.n * c.p) + " pairs, one panel per " + c.input_word +
              ", one colour per DOF, over the first " + plain(window) + " s (" + unit + "; the settling-time table covers the whole record). Read which DOF each " + c.input_word +
              " moves and in which direction (sign), and how long each response rings: the slowest to settle is " +
              c.r.dofs[slow] + " (median " + fixed(s.dof_median[slow], 2) + " s), the quickest to die out " + c.r.dofs[fast] +
              " (" + fixed(s.dof_median[fast], 2) + " s).";
  return f;
}

}  // namespace

std::optional<Section> time_domain_section(const Context& c) {
  const auto v = progression(c);
  if (!v) return std::nullopt;
  const SteadyState ss = steady_state(c, *v);
  const std::vector<std::string> torqued = torqued_dofs(c, v->sim);
  Section s;
  s.title = "Time-domain progression";
  s.data.push_back(progression_data(c, *v));
  s.data.push_back(steady_state_data(c, *v, ss));
  s.text(progression_text(c, *v, ss, torqued));
  s.text(steady_state_table(c, *v, ss));
  s.add_figure(progression_figure(c, *v, ss, torqued));
  return s;
}

std::optional<Section> impulse_section(const Context& c) {
  if (!c.r.impulse) return std::nullopt;
  const ImpulseResponses& imp = *c.r.impulse;
  if (imp.time_s.size() < 2 || imp.displacement.size() != c.p) return std::nullopt;
  const Settling st = settling(c, imp);
  Section s;
  s.title = "Impulse responses and settling times";
  s.data.push_back(impulse_data(c, imp, st.window_s));
  s.data.push_back(settling_data(c, imp.settling_time_s));
  s.text(impulse_text(c, imp, st));
  s.add_figure(impulse_figure(c, st));
  s.text(settling_table(c, imp, st));
  return s;
}

}  // namespace tremor::report_detail
