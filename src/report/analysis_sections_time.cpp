// Report sections of the time-domain analyses: the progression of one input through the model,
// and the impulse responses with their settling times.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>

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

}  // namespace

std::optional<Section> time_domain_section(const Context& c) {
  if (!c.r.time_domain) return std::nullopt;
  const TimeDomainProgression& td = *c.r.time_domain;
  const Simulation& sim = td.simulation;
  const Eigen::Index T = sim.time_s.size();
  if (T < 2) return std::nullopt;
  const std::size_t driven = c.input_index(td.input);
  const auto col = static_cast<Eigen::Index>(driven == std::string::npos ? 0 : driven);
  const bool has_force = !c.torque && sim.force_n.cols() > col;
  const double dt = sim.time_s(1) - sim.time_s(0);
  const double duration = sim.time_s(T - 1);
  const auto per = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::llround(1.0 / (td.train.frequency_hz * dt))), 2, T);

  Section s;
  s.title = "Time-domain progression";

  // Data: at most about 1000 rows; when samples must be skipped, prefer a stride that keeps the
  // pulses' corners (start, peak, end, period) on the grid.
  Eigen::Index stride = std::max<Eigen::Index>(1, (T + 999) / 1000);
  if (stride > 1) {
    std::vector<double> corners{1.0 / td.train.frequency_hz};
    if (td.train.shape == PulseShape::triangle) corners.insert(corners.end(), {td.train.width_s / 2, td.train.width_s});
    if (td.train.shape == PulseShape::rectangle) corners.push_back(td.train.width_s);
    for (Eigen::Index k = stride; k <= 4 * stride; ++k) {
      bool fits = true;
      for (double t : corners) {
        const double steps = t / (dt * static_cast<double>(k));
        fits = fits && std::fabs(steps - std::round(steps)) < 1e-6;
      }
      if (fits) {
        stride = k;
        break;
      }
    }
  }
  const std::string in_col = c.torque ? "input_torque_" + td.input + "_Nm" : "activity_" + td.input + "_au";
  const std::string force_col = "force_" + td.input + "_N";
  std::vector<std::string> header{"time_s", in_col};
  if (has_force) header.push_back(force_col);
  for (const auto& d : c.r.dofs) header.push_back("torque_" + d + "_Nm");
  for (const auto& d : c.r.dofs) header.push_back("q_" + d + "_rad");
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index t = 0; t < T; t += stride) {
    std::vector<std::string> row{format_number(sim.time_s(t), 10), format_number(sim.activity(t, col), 7)};
    if (has_force) row.push_back(format_number(sim.force_n(t, col), 7));
    for (Eigen::Index i = 0; i < sim.torque_n_m.cols(); ++i) row.push_back(format_number(sim.torque_n_m(t, i), 7));
    for (Eigen::Index i = 0; i < sim.displacement.cols(); ++i) row.push_back(format_number(sim.displacement(t, i), 7));
    rows.push_back(std::move(row));
  }
  s.add_data("time_domain.csv", csv_table(header, rows),
             std::string("the time-domain progression: time_s, the input (") + (c.torque ? "N m" : "a.u.") + ")" +
                 (has_force ? ", its force (N)" : "") + ", the torque at every DOF (N m) and every displacement (rad)" +
                 (stride > 1 ? ", sampled every " + plain(1000 * dt * static_cast<double>(stride)) + " ms (the simulation step is " + plain(1000 * dt) + " ms)"
                             : std::string()));

  // Steady state: peak to peak and the fundamental's share over the last period; a DOF whose
  // last two periods differ (mean or peak to peak by more than 5% of its peak to peak) has not
  // reached its steady state within the record.
  Eigen::VectorXd share(static_cast<Eigen::Index>(c.n));
  std::vector<bool> steady(c.n, true);
  for (std::size_t i = 0; i < c.n; ++i) {
    const Eigen::VectorXd q = sim.displacement.col(static_cast<Eigen::Index>(i));
    share(static_cast<Eigen::Index>(i)) = fundamental_share(q.tail(per));
    if (T >= 2 * per) {
      const Eigen::VectorXd last = q.tail(per), prev = q.segment(T - 2 * per, per);
      const double p2p = last.maxCoeff() - last.minCoeff(), p2p_prev = prev.maxCoeff() - prev.minCoeff();
      steady[i] = std::fabs(last.mean() - prev.mean()) <= 0.05 * p2p && std::fabs(p2p - p2p_prev) <= 0.05 * p2p;
    }
  }
  const double input_share = fundamental_share(sim.activity.col(col).tail(per));
  std::vector<std::vector<std::string>> summary;
  std::vector<std::vector<std::string>> md_rows;
  Eigen::Index top = 0, bottom = 0;
  td.steady_peak_to_peak_rad.maxCoeff(&top);
  td.steady_peak_to_peak_rad.minCoeff(&bottom);
  std::vector<std::string> drifting;
  double min_share = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    summary.push_back({c.r.dofs[i], format_number(td.steady_peak_to_peak_rad(ii)), format_number(share(ii)), steady[i] ? "1" : "0"});
    md_rows.push_back({c.r.dofs[i], sig(1000 * td.steady_peak_to_peak_rad(ii)), percent(share(ii), 2), steady[i] ? "yes" : "no: still drifting"});
    if (!steady[i]) drifting.push_back(c.r.dofs[i]);
    else if (std::isfinite(share(ii))) min_share = std::min(min_share, share(ii));
  }
  s.add_data("time_domain_steady_state.csv", csv_table({"dof", "peak_to_peak_rad", "fundamental_share", "steady"}, summary),
             "per DOF, the peak-to-peak displacement (rad) over the last period, the share of its variance carried by the "
             "fundamental, and whether the last two periods agree within 5% (1) or the DOF is still drifting (0)");

  // Torques: which DOF the input acts on directly.
  const double tmax = sim.torque_n_m.cwiseAbs().maxCoeff();
  std::vector<std::string> torqued;
  for (Eigen::Index i = 0; i < sim.torque_n_m.cols(); ++i)
    if (sim.torque_n_m.col(i).cwiseAbs().maxCoeff() > 1e-9 * tmax) torqued.push_back(c.r.dofs[static_cast<std::size_t>(i)]);

  const std::string what = c.torque ? "torque at " + td.input : td.input + "'s activity";
  std::string intro = "A train of " + shape_words(td.train) + " at " + plain(td.train.frequency_hz) + " Hz (peak " +
                      plain(td.train.amplitude) + " " + c.input_unit + ") drives " + what + " for " + plain(duration) + " s from rest";
  intro += c.torque ? "; the torque passes straight to the impedance block, which turns it into the displacement of every DOF."
                    : ". The excitation-contraction filter turns the activity into " + td.input + "'s force, its moment arms into torque at " +
                          count_of(torqued.size(), "DOF", "DOF") + " (" + join(torqued) + "), and the impedance into the displacement of every DOF.";
  intro += " Over the last period the largest tremor is in " + c.r.dofs[static_cast<std::size_t>(top)] + " (" +
           sig(1000 * td.steady_peak_to_peak_rad(top)) + " mrad peak to peak), the smallest in " + c.r.dofs[static_cast<std::size_t>(bottom)] +
           " (" + sig(1000 * td.steady_peak_to_peak_rad(bottom)) + " mrad).";
  if (!drifting.empty()) {
    intro += " " + join_and(drifting) + (drifting.size() == 1 ? " has" : " have") + " not reached a steady state within the " +
             plain(duration) + " s simulated (the last two periods differ by more than 5%), so " + (drifting.size() == 1 ? "its" : "their") +
             " last-period amplitude still includes the slow transient";
    if (c.r.impulse && col < c.r.impulse->settling_time_s.cols()) {
      double longest = 0;
      for (std::size_t i = 0; i < c.n; ++i)
        if (!steady[i] && std::isfinite(c.r.impulse->settling_time_s(static_cast<Eigen::Index>(i), col)))
          longest = std::max(longest, c.r.impulse->settling_time_s(static_cast<Eigen::Index>(i), col));
      if (longest > 0) intro += " (" + td.input + "'s impulse responses there settle only after " + fixed(longest, 2) + " s)";
    }
    intro += ".";
  }
  if (std::isfinite(min_share) && std::isfinite(input_share)) {
    intro += std::string(" Over the last period the fundamental carries ") + (min_share >= input_share ? "at least " : "as little as ") +
             percent(min_share, 2) + " of the variance of every " + (drifting.empty() ? "" : "steady ") + "displacement, against " +
             percent(input_share, 2) + " of the input's" +
             (min_share > input_share ? ": the limb strips the pulse train's harmonics, and the steady tremor is close to a sinusoid at the pulse frequency."
                                      : ": the output keeps as much of the harmonics as the input, so the fundamental alone does not describe it.");
  }
  s.text(intro);
  s.text(md_table({"DOF", "peak to peak over the last period (mrad)", "fundamental share", "steady"}, md_rows));

  // Figure: input, force, torque, then one panel per displacement.
  Multiplot m;
  // Torque input: the torque panel shows the input itself.
  const std::size_t panels = (c.torque ? 1 : has_force ? 3 : 2) + c.n;
  m.rows = static_cast<int>(panels);
  m.columns = 1;
  const int height = static_cast<int>(110 * panels + 90);
  m.left = 0.11;
  m.right = 0.97;
  m.bottom = 55.0 / height;
  m.top = 1.0 - 40.0 / height;
  m.y_spacing = 14.0 / height;
  const double t_last = sim.time_s(T - 1), t_period = sim.time_s(T - per);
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
  const std::string panel_title = what + ": " + shape_words(td.train) + " at " + plain(td.train.frequency_hz) + " Hz";
  if (!c.torque) {
    Panel p = panel("activity (a.u.)");
    p.plots.push_back(line_clause({"time_domain.csv", "time_s", in_col, "", "#444444", 1, 1, "lines", 1.2}));
    p.title = panel_title;
    m.panels.push_back(p);
  }
  if (has_force) {
    Panel p = panel("force (N)");
    p.plots.push_back(line_clause({"time_domain.csv", "time_s", force_col, "", "#444444", 1, 1, "lines", 1.2}));
    m.panels.push_back(p);
  }
  {
    Panel p = panel("torque (N m)");
    for (std::size_t i = 0; i < c.n; ++i)
      p.plots.push_back(line_clause({"time_domain.csv", "time_s", "torque_" + c.r.dofs[i] + "_Nm", c.r.dofs[i], c.dof_colours[i], 1, 1, "lines", 1.2}));
    p.key = "horizontal at graph 1, graph 1.0 right bottom Left reverse font \",9\" samplen 1.5 spacing 0.8";
    if (c.torque) p.title = panel_title + "; torque at every DOF";
    m.panels.push_back(p);
  }
  for (std::size_t i = 0; i < c.n; ++i) {
    Panel p = panel(c.r.dofs[i] + " (mrad)");
    p.settings += shade;
    p.plots.push_back(line_clause({"time_domain.csv", "time_s", "q_" + c.r.dofs[i] + "_rad", "", c.dof_colours[i], 1, 1000, "lines", 1.4}));
    if (i + 1 == c.n) {
      p.x.hide_tic_labels = false;
      p.x.label = "time (s)";
    }
    m.panels.push_back(p);
  }
  ReportFigure f;
  f.figure = {.name = "fig_time_domain", .width_px = 900, .height_px = height, .body = multiplot_script(m),
              .data_files = {"time_domain.csv"}, .description = "time-domain progression of " + td.input};
  f.title = "time-domain progression of " + td.input;
  f.caption = "Time-domain progression of " + what + " through the model: " +
              (c.torque ? std::string("the torque input at every DOF (N m)")
                        : std::string("activity (a.u.), force (N), torque at every DOF (N m)")) +
              " and the displacement of each DOF (mrad, one panel per DOF). " +
              (c.torque ? "Read how the impedance turns the torque pulses at " + td.input + " into displacements: "
                        : "Read the filtering stage by stage: the sharp pulses become a smooth force, the torque has the force's shape at the " +
                              count_of(torqued.size(), "DOF", "DOF") + " the muscle spans, and ") +
              "after the transient every displacement " + (drifting.empty() ? std::string("settles") : std::string("tends")) +
              " to a near-sinusoid at " + plain(td.train.frequency_hz) + " Hz, largest in " + c.r.dofs[static_cast<std::size_t>(top)] +
              (drifting.empty() ? std::string() : " (" + join_and(drifting) + " still drifting at the end)") +
              ". Shaded: the last period, over which the peak-to-peak amplitudes of the table are measured.";
  s.add_figure(std::move(f));
  return s;
}

std::optional<Section> impulse_section(const Context& c) {
  if (!c.r.impulse) return std::nullopt;
  const ImpulseResponses& imp = *c.r.impulse;
  const Eigen::Index T = imp.time_s.size();
  if (T < 2 || imp.displacement.size() != c.p) return std::nullopt;
  const Eigen::MatrixXd& st = imp.settling_time_s;
  const double dt = imp.time_s(1) - imp.time_s(0);
  const double record = imp.time_s(T - 1);

  Section s;
  s.title = "Impulse responses and settling times";

  // Settling-time statistics.
  double longest = 0, shortest = std::numeric_limits<double>::infinity();
  std::size_t li = 0, lk = 0, si = 0, sk = 0, unsettled = 0;
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      if (std::isinf(v)) ++unsettled;
      if (!std::isfinite(v)) continue;
      if (v > longest) { longest = v; li = i; lk = k; }
      if (v < shortest) { shortest = v; si = i; sk = k; }
    }
  // Plot the first 3 s, or until every response has settled if that is sooner (the table gives
  // every settling time); longer only when most responses need longer.
  std::vector<double> all;
  for (Eigen::Index q = 0; q < st.size(); ++q)
    if (std::isfinite(st.data()[q])) all.push_back(st.data()[q]);
  const double typical = median(all);
  const double cap = std::isfinite(typical) && typical > 3.0 ? tidy_up(typical) : 3.0;
  const double window = std::min({record, tidy_up(longest > 0 ? 1.02 * longest : record), cap});

  // Data: the responses over the plotted window, at most ~500 rows.
  const auto last = std::min<Eigen::Index>(T - 1, static_cast<Eigen::Index>(std::ceil(window / dt - 1e-9)));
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
  s.add_data("impulse_responses.csv", csv_table(header, rows),
             "time_s, then the response `<input>-><dof>` of every pair to a unit impulse (" + unit_si + "), over the first " +
                 plain(window) + " s of the " + plain(record) + " s record, every " + plain(1000 * dt * static_cast<double>(stride)) +
                 " ms (`tremor impulse` writes the full record at every step)");
  std::vector<std::vector<std::string>> st_rows, md_rows;
  std::vector<double> dof_median(c.n);
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]}, md{c.r.dofs[i]};
    std::vector<double> values;
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      row.push_back(format_number(v, 6));
      md.push_back(std::isinf(v) ? "> " + sig(record, 2) : std::isnan(v) ? "–" : fixed(v, 2));
      values.push_back(v);
    }
    dof_median[i] = median(values);
    md.push_back(fixed(dof_median[i], 2));
    st_rows.push_back(row);
    md_rows.push_back(md);
  }
  std::vector<std::string> st_header{"dof"};
  for (const auto& in : c.r.inputs) st_header.push_back(in);
  s.add_data("settling_times.csv", csv_table(st_header, st_rows),
             "2% settling time (s) of every pair, one row per DOF and one column per input (inf: not settled within the record; "
             "nan: the response never leaves zero)");

  std::string text = "The response of every DOF to a unit impulse of each " + c.input_word + " (" +
                     (c.torque ? "1 N m s of torque" : "1 a.u. s of activity") + "), and the 2% settling time of each pair: the time after which the response stays within 2% of its largest excursion. ";
  if (longest > 0)
    text += "Settling times range from " + fixed(shortest, 2) + " s (" + c.pair(sk, si) + ") to " + fixed(longest, 2) + " s (" +
            c.pair(lk, li) + ")";
  if (unsettled) text += "; " + count_of(unsettled, "pair has", "pairs have") + " not settled within the " + sig(record) + " s record";
  text += ". Median settling time per DOF: ";
  std::vector<std::string> med;
  for (std::size_t i = 0; i < c.n; ++i) med.push_back(c.r.dofs[i] + " " + fixed(dof_median[i], 2) + " s");
  text += join(med) + ".";
  const auto distal = c.distal();
  if (!distal.empty() && distal.size() < c.n) {
    std::vector<double> d_values, p_values;
    for (std::size_t i = 0; i < c.n; ++i)
      for (std::size_t k = 0; k < c.p; ++k) {
        const double v = st(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
        (std::find(distal.begin(), distal.end(), i) != distal.end() ? d_values : p_values).push_back(v);
      }
    const double dm = median(d_values), pm = median(p_values);
    if (std::isfinite(dm) && std::isfinite(pm))
      text += " The distal DOF (" + join(c.dof_names(distal)) + ") settle in a median of " + fixed(dm, 2) + " s, the other DOF in " +
              fixed(pm, 2) + " s: " +
              (dm < pm ? "responses settle faster distally." : dm > pm ? "here the distal DOF ring longer." : "no difference.");
  }
  s.text(text);

  // Figure: one panel per input.
  int height = 0;
  Multiplot m = input_grid(c, 0.065, 0.05, height);
  const int cols = m.columns;
  const double tic = window <= 1 ? 0.2 : window <= 2.5 ? 0.5 : window <= 6 ? 1.0 : 2.0;
  const std::string unit = c.torque ? "rad/(N m s)" : "rad/(a.u. s)";
  for (std::size_t k = 0; k < c.p; ++k) {
    Panel p;
    p.title = c.r.inputs[k];
    p.x.range = "[0:" + format_number(window, 6) + "]";
    p.settings = "set xzeroaxis lc rgb \"#999999\"\nset tics font \",9\"\nset format y \"%g\"\nset xtics " + format_number(tic, 3) + "\n";
    const bool bottom_row = static_cast<int>(k) + cols >= static_cast<int>(c.p);
    if (bottom_row) p.x.label = "time (s)";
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
    if (dof_median[i] < dof_median[fast]) fast = i;
    if (dof_median[i] > dof_median[slow]) slow = i;
  }
  f.caption = "Impulse responses of all " + std::to_string(c.n * c.p) + " pairs, one panel per " + c.input_word +
              ", one colour per DOF, over the first " + plain(window) + " s (" + unit + "; the settling-time table covers the whole record). Read which DOF each " + c.input_word +
              " moves and in which direction (sign), and how long each response rings: the slowest to settle is " +
              c.r.dofs[slow] + " (median " + fixed(dof_median[slow], 2) + " s), the quickest to die out " + c.r.dofs[fast] +
              " (" + fixed(dof_median[fast], 2) + " s).";
  s.add_figure(std::move(f));
  std::vector<std::string> md_header{"DOF \\ " + c.input_word};
  for (const auto& in : c.r.inputs) md_header.push_back(in);
  md_header.push_back("median");
  s.text("Settling times (s), one row per DOF and one column per " + c.input_word + ":\n\n" + md_table(md_header, md_rows));
  return s;
}

}  // namespace tremor::report_detail
