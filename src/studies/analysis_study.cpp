#include "tremor/studies/analysis_study.hpp"

#include "tremor/studies/closed_loop.hpp"

#include "tremor/model/defaults.hpp"
#include "tremor/response/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace tremor {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double v, int digits = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}


double median(std::vector<double> v) {
  if (v.empty()) return nan;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

std::vector<std::string> input_names_of(const LimbModel& model, Submodel input) {
  return input == Submodel::impedance ? model.dof_names : model.muscle_names();
}

std::vector<Eigen::Index> indices_of(const std::vector<std::string>& names, const std::vector<std::string>& wanted) {
  std::vector<Eigen::Index> out;
  for (const auto& w : wanted)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == w) out.push_back(static_cast<Eigen::Index>(i));
  return out;
}

std::vector<std::string> ranking(const Eigen::VectorXd& v, const std::vector<std::string>& names) {
  std::vector<std::size_t> order(static_cast<std::size_t>(v.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return v(static_cast<Eigen::Index>(a)) > v(static_cast<Eigen::Index>(b));
  });
  std::vector<std::string> out;
  for (auto i : order) out.push_back(names[i]);
  return out;
}

double share_of_rows(const Eigen::MatrixXd& a, const std::vector<Eigen::Index>& rows) {
  double part = 0;
  for (auto r : rows) part += a.row(r).sum();
  const double total = a.sum();
  return total > 0 ? part / total : nan;
}

}  // namespace

std::vector<Eigen::Index> primary_dof(const LimbModel& model, Submodel input) {
  std::vector<Eigen::Index> out;
  if (input == Submodel::impedance) {
    for (Eigen::Index i = 0; i < model.dof_count(); ++i) out.push_back(i);
    return out;
  }
  for (Eigen::Index k = 0; k < model.muscle_count(); ++k) {
    Eigen::Index best = 0;
    model.moment_arm_m.col(k).cwiseAbs().maxCoeff(&best);
    out.push_back(best);
  }
  return out;
}

Eigen::VectorXcd pulse_harmonics(const PulseTrain& train, int harmonics, int samples) {
  // Rectangle-rule DFT over one period: exact to round-off for band-limited signals and accurate
  // to O(1/samples^2) for the piecewise-linear pulses (their spectra fall as 1/h^2).
  PulseTrain p = train;
  p.start_s = 0.0;
  const double period = 1.0 / p.frequency_hz;
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(harmonics);
  for (int s = 0; s < samples; ++s) {
    const double t = period * (s + 0.5) / samples;
    const double a = activity(p, t);
    for (int h = 1; h <= harmonics; ++h) c(h - 1) += a * std::exp(Complex(0, -two_pi * h * t / period));
  }
  return c / static_cast<double>(samples);
}

namespace {

// ---- model variants and summaries ----------------------------------------------------------

/// The model with I replaced by its diagonal.
LimbModel with_diagonal_inertia(const LimbModel& model) {
  LimbModel m = model;
  m.inertia = Eigen::MatrixXd(model.inertia.diagonal().asDiagonal());
  return m;
}

/// The model with D and K replaced by their diagonals.
LimbModel with_diagonal_damping_stiffness(const LimbModel& model) {
  LimbModel m = model;
  m.damping = Eigen::MatrixXd(model.damping.diagonal().asDiagonal());
  m.stiffness = Eigen::MatrixXd(model.stiffness.diagonal().asDiagonal());
  return m;
}

/// The model with each muscle's column of M reduced to its largest |moment arm|.
LimbModel with_quasi_diagonal_moment_arms(const LimbModel& model) {
  LimbModel m = model;
  const auto primary = primary_dof(model, Submodel::full);
  m.moment_arm_m.setZero();
  for (Eigen::Index k = 0; k < model.muscle_count(); ++k)
    m.moment_arm_m(primary[static_cast<std::size_t>(k)], k) = model.moment_arm_m(primary[static_cast<std::size_t>(k)], k);
  return m;
}

/// n x inputs |G| at a frequency for the chosen input kind.
Eigen::MatrixXd magnitude_at(const LimbModel& model, Submodel input, double frequency_hz) {
  return transfer_matrix(model, frequency_hz, input == Submodel::impedance ? Submodel::impedance : Submodel::full).cwiseAbs();
}

/// Summary of a model variant at the reference frequency for uniform input.
VariantSummary summarise_variant(const std::string& label, const LimbModel& model, Submodel input, double f,
                                 const std::vector<std::string>& distal) {
  VariantSummary v;
  v.label = label;
  const Eigen::MatrixXd mag = magnitude_at(model, input, f);
  v.summed_magnitude = mag.rowwise().sum();
  v.dof_ranking = ranking(v.summed_magnitude, model.dof_names);
  v.distal_dof_share = share_of_rows(mag, indices_of(model.dof_names, distal));
  return v;
}

PulseInputSummary summarise_pulse(const std::string& label, const LimbModel& model, Submodel input, const PulseTrain& train,
                                  int harmonics) {
  PulseInputSummary s;
  s.label = label;
  s.train = train;
  s.input_harmonics = pulse_harmonics(train, harmonics);
  const Eigen::Index n = model.dof_count();
  Eigen::MatrixXd per_harmonic(n, harmonics);  // summed output amplitude per DOF and harmonic
  for (int h = 1; h <= harmonics; ++h)
    per_harmonic.col(h - 1) = magnitude_at(model, input, h * train.frequency_hz).rowwise().sum() * 2.0 * std::abs(s.input_harmonics(h - 1));
  s.fundamental_summed = per_harmonic.col(0);
  s.harmonic_ratio.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    s.harmonic_ratio(i) = harmonics > 1 ? per_harmonic.row(i).tail(harmonics - 1).norm() / per_harmonic(i, 0) : 0.0;
  const double in_ratio = harmonics > 1 ? s.input_harmonics.tail(harmonics - 1).norm() / std::abs(s.input_harmonics(0)) : 0.0;
  s.input_harmonic_ratio = Eigen::VectorXd::Constant(n, in_ratio);
  s.dof_ranking = ranking(s.fundamental_summed, model.dof_names);
  return s;
}

// ---- one function per analysis -------------------------------------------------------------

/// What every analysis of one run shares: the model, the options and the quantities derived
/// from them once. The band magnitudes |G(f)| (n x inputs per band frequency) are swept on first
/// use, by whichever of the magnitude ratios, the top contributors or principle 1 runs first,
/// and shared by the others.
struct StudyContext {
  StudyContext(const LimbModel& m, const StudyOptions& o)
      : model(m),
        opt(o),
        input(o.input == Submodel::impedance ? Submodel::impedance : Submodel::full),
        torque(input == Submodel::impedance),
        inputs(input_names_of(m, input)),
        n(m.dof_count()),
        p(static_cast<Eigen::Index>(inputs.size())),
        band(frequency_grid(o.band_low_hz, o.band_high_hz, o.band_step_hz)),
        distal(indices_of(m.dof_names, o.distal_dofs)),
        fref(o.reference_frequency_hz) {}

  const std::vector<Eigen::MatrixXd>& band_magnitudes() const {
    if (band_magnitudes_.empty()) band_magnitudes_ = magnitude_phase(sweep(model, band, input)).magnitude;
    return band_magnitudes_;
  }

  const LimbModel& model;
  const StudyOptions& opt;
  const Submodel input;                   ///< full (muscle activity in) or impedance (torque in)
  const bool torque;
  const std::vector<std::string> inputs;  ///< muscle names, or DOF names for torque input
  const Eigen::Index n, p;                ///< DOF and inputs
  const std::vector<double> band;         ///< the band grid (Hz)
  const std::vector<Eigen::Index> distal; ///< indices of the distal DOF
  const double fref;                      ///< the reference frequency (Hz)

 private:
  mutable std::vector<Eigen::MatrixXd> band_magnitudes_;
};

TimeDomainProgression time_domain_progression(const StudyContext& c) {
  const StudyOptions& opt = c.opt;
  TimeDomainProgression td;
  td.input = opt.time_domain_input;
  td.train = opt.time_domain_train;
  td.train.check();
  const Eigen::Index col = c.torque ? c.model.dof_index(td.input) : c.model.muscle_index(td.input);
  check_time_grid(opt.time_domain_duration_s, opt.time_step_s);
  const auto steps = static_cast<Eigen::Index>(std::llround(opt.time_domain_duration_s / opt.time_step_s)) + 1;
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(steps, c.p);
  u.col(col) = sample(td.train, opt.time_step_s, steps);
  td.simulation = simulate(c.model, u, opt.time_step_s, c.input);
  // The steady state is read over the last full period of the train (or the whole run if shorter).
  const double period_samples = std::round(1.0 / (td.train.frequency_hz * opt.time_step_s));  // in double: no overflow
  const Eigen::Index per = period_samples >= static_cast<double>(steps) ? steps : std::max<Eigen::Index>(1, static_cast<Eigen::Index>(period_samples));
  const Eigen::MatrixXd last = td.simulation.displacement.bottomRows(per);
  td.steady_peak_to_peak_rad = last.colwise().maxCoeff() - last.colwise().minCoeff();
  return td;
}

ImpulseResponses impulse_analysis(const StudyContext& c) {
  ImpulseOptions io = c.opt.impulse;
  io.input = c.input;
  return impulse_responses(c.model, io);
}

MagnitudeRatios magnitude_ratios(const StudyContext& c) {
  MagnitudeRatios mr;
  mr.frequencies_hz = c.band;
  mr.magnitude = c.band_magnitudes();
  mr.resonance_hz = resonance_frequencies(c.model, c.input);
  mr.decreasing.resize(c.n, c.p);
  int dec = 0, below = 0, counted = 0;
  for (Eigen::Index i = 0; i < c.n; ++i)
    for (Eigen::Index k = 0; k < c.p; ++k) {
      bool d = true;
      for (std::size_t f = 1; f < c.band.size(); ++f) d = d && mr.magnitude[f](i, k) < mr.magnitude[f - 1](i, k);
      mr.decreasing(i, k) = d;
      dec += d;
      if (!std::isnan(mr.resonance_hz(i, k))) {  // NaN: |G_ik| is identically zero
        ++counted;
        below += mr.resonance_hz(i, k) < c.opt.band_low_hz;
      }
    }
  mr.decreasing_in_band_fraction = static_cast<double>(dec) / static_cast<double>(c.n * c.p);
  mr.resonance_below_band_fraction = counted ? static_cast<double>(below) / counted : nan;
  return mr;
}

Phasors phasors_at_reference(const StudyContext& c) {
  Phasors ph;
  ph.frequency_hz = c.fref;
  ph.value = transfer_matrix(c.model, c.fref, c.input);
  return ph;
}

MagnitudeTable magnitude_table(const StudyContext& c) {
  MagnitudeTable t;
  t.frequency_hz = c.fref;
  t.magnitude = magnitude_at(c.model, c.input, c.fref);
  t.row_mean = t.magnitude.rowwise().mean();
  t.column_mean = t.magnitude.colwise().mean().transpose();
  t.row_sum = t.magnitude.rowwise().sum();
  t.distal_dof_share = share_of_rows(t.magnitude, c.distal);
  if (c.torque) {
    t.forearm_muscle_share = nan;  // torque input has no muscles
  } else {
    const auto forearm = indices_of(c.model.muscle_names(), c.opt.forearm_muscles);
    double part = 0;
    for (auto k : forearm) part += t.magnitude.col(k).sum();
    t.forearm_muscle_share = part / t.magnitude.sum();
  }
  return t;
}

TopContributors top_contributors(const StudyContext& c) {
  TopContributors tc;
  tc.frequencies_hz = c.band;
  for (const auto& mag : c.band_magnitudes()) {
    std::vector<std::string> per_input, per_dof;
    for (Eigen::Index k = 0; k < c.p; ++k) {
      Eigen::Index i = 0;
      mag.col(k).maxCoeff(&i);
      per_input.push_back(c.model.dof_names[static_cast<std::size_t>(i)]);
    }
    for (Eigen::Index i = 0; i < c.n; ++i) {
      Eigen::Index k = 0;
      mag.row(i).maxCoeff(&k);
      per_dof.push_back(c.inputs[static_cast<std::size_t>(k)]);
    }
    tc.top_dof_per_input.push_back(per_input);
    tc.top_input_per_dof.push_back(per_dof);
  }
  return tc;
}

/// Pairs (DOF, input) counted for the coupling analysis: how many, in how many the first model
/// carries more tremor than the second, and the ratio first / second where both are non-zero.
struct PairTally {
  int dominant = 0, total = 0;
  std::vector<double> ratios;
};

/// Adds the pairs of a (first model) against b (second), both n x inputs; with `spread_only`,
/// only the pairs off each input's own primary DOF.
void tally_pairs(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::vector<Eigen::Index>& primary, bool spread_only,
                 PairTally& out) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index k = 0; k < a.cols(); ++k) {
      if (spread_only && primary[static_cast<std::size_t>(k)] == i) continue;
      ++out.total;
      out.dominant += a(i, k) > b(i, k);
      if (a(i, k) > 0 && b(i, k) > 0) out.ratios.push_back(a(i, k) / b(i, k));
    }
}

/// Median over pairs of |G| with D and K diagonalised against the default |G|, relative change.
double damping_stiffness_median_change(const StudyContext& c, const Eigen::MatrixXd& default_magnitude) {
  const LimbModel diagonal = with_diagonal_damping_stiffness(c.model);
  refuse_unstable_loop(diagonal, "coupling variant 'D and K diagonal'");
  const Eigen::MatrixXd dk = magnitude_at(diagonal, c.input, c.fref);
  std::vector<double> change;
  for (Eigen::Index i = 0; i < c.n; ++i)
    for (Eigen::Index k = 0; k < c.p; ++k)
      if (default_magnitude(i, k) > 0) change.push_back(std::abs(dk(i, k) - default_magnitude(i, k)) / default_magnitude(i, k));
  return median(change);
}

CouplingAnalysis coupling_analysis(const StudyContext& c) {
  CouplingAnalysis ca;
  ca.frequency_hz = c.fref;
  const LimbModel geometry_only = with_diagonal_inertia(c.model);
  const LimbModel inertia_only = c.torque ? with_diagonal_damping_stiffness(c.model) : with_quasi_diagonal_moment_arms(c.model);
  ca.geometry_only_label = c.torque ? "I diagonal (damping and stiffness coupling only)" : "I diagonal (coupling by geometry)";
  ca.inertia_only_label = c.torque ? "D and K diagonal (inertial coupling only)" : "M quasi-diagonal (coupling by inertia)";
  // In closed loop a variant that destabilises the loop stops the study, with the reason.
  refuse_unstable_loop(geometry_only, "coupling variant '" + ca.geometry_only_label + "'");
  refuse_unstable_loop(inertia_only, "coupling variant '" + ca.inertia_only_label + "'");
  ca.default_magnitude = magnitude_at(c.model, c.input, c.fref);
  ca.geometry_only = magnitude_at(geometry_only, c.input, c.fref);
  ca.inertia_only = magnitude_at(inertia_only, c.input, c.fref);
  const auto primary = primary_dof(c.model, c.input);

  PairTally all;
  tally_pairs(ca.inertia_only, ca.geometry_only, primary, false, all);
  ca.inertia_dominant_fraction = static_cast<double>(all.dominant) / all.total;
  ca.median_ratio = median(all.ratios);

  PairTally spread;
  tally_pairs(ca.inertia_only, ca.geometry_only, primary, true, spread);
  ca.inertia_dominant_fraction_spread = spread.total ? static_cast<double>(spread.dominant) / spread.total : nan;
  ca.median_ratio_spread = median(spread.ratios);

  PairTally band;
  for (double f : c.band)
    tally_pairs(magnitude_at(inertia_only, c.input, f), magnitude_at(geometry_only, c.input, f), primary, false, band);
  ca.inertia_dominant_fraction_band = static_cast<double>(band.dominant) / band.total;
  ca.median_ratio_band = median(band.ratios);

  ca.damping_stiffness_coupling_median_change = damping_stiffness_median_change(c, ca.default_magnitude);
  return ca;
}

Sensitivity sensitivity_analysis(const StudyContext& c) {
  const StudyOptions& opt = c.opt;
  // In closed loop a variant that destabilises the loop stops the study, with the reason.
  auto variant = [&](const std::string& label, const LimbModel& m) {
    refuse_unstable_loop(m, "sensitivity variant '" + label + "'");
    return summarise_variant(label, m, c.input, c.fref, opt.distal_dofs);
  };
  Sensitivity s;
  s.baseline.push_back(variant("default", c.model));
  if (!c.torque)  // the excitation time constants belong to the muscles
    for (const auto& [t1, t2] : opt.time_constants_s) {
      LimbModel m = c.model;
      for (auto& mu : m.muscles) { mu.t1_s = t1; mu.t2_s = t2; }
      s.time_constants.push_back(variant("t1 = " + fixed(1000 * t1, 0) + " ms, t2 = " + fixed(1000 * t2, 0) + " ms", m));
    }
  for (double scale : opt.impedance_scales) {
    for (int which = 0; which < 3; ++which) {
      LimbModel m = c.model;
      Eigen::MatrixXd& a = which == 0 ? m.inertia : which == 1 ? m.damping : m.stiffness;
      a *= scale;
      const char* name = which == 0 ? "I" : which == 1 ? "D" : "K";
      s.impedance.push_back(variant(std::string(name) + " x " + fixed(scale, 2), m));
    }
  }
  for (const auto& pm : opt.postures) s.postures.push_back(variant(pm.label, pm.model));
  for (double w : opt.pulse_widths_s) {
    PulseTrain t{PulseShape::triangle, opt.pulse_frequency_hz, w, 1.0, 0.0};
    t.check();
    s.pulse_widths.push_back(summarise_pulse("triangle " + fixed(1000 * w, 0) + " ms", c.model, c.input, t, opt.harmonics));
  }
  for (const auto& t : opt.pulse_shapes) {
    t.check();
    const bool has_width = t.shape == PulseShape::triangle || t.shape == PulseShape::rectangle;
    s.pulse_shapes.push_back(summarise_pulse(to_string(t.shape) + (has_width ? " " + fixed(1000 * t.width_s, 0) + " ms" : ""), c.model,
                                             c.input, t, opt.harmonics));
  }
  return s;
}

// ---- principles 1-4: each sets its evidence and returns its verdict -------------------------

/// 1. Not transparent: the response filters (changes across the band) and mixes (tremor where
///    the input exerts no direct torque; the distribution differs from that of the torques).
PrincipleCheck principle_1(const StudyContext& c, const MagnitudeTable& t, PrincipleEvidence& e) {
  const auto& mag = c.band_magnitudes();
  e.summed_magnitude_ratio = mag.front().sum() / mag.back().sum();
  // |torque at DOF i per unit input k|: M diag(F_max) for muscle input, the identity for torque input.
  Eigen::MatrixXd torque_gain = c.torque ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(c.n, c.n))
                                         : Eigen::MatrixXd((c.model.moment_arm_m * c.model.peak_forces_n().asDiagonal()).cwiseAbs());
  double indirect = 0;
  for (Eigen::Index i = 0; i < c.n; ++i)
    for (Eigen::Index k = 0; k < c.p; ++k)
      if (torque_gain(i, k) <= 1e-6 * torque_gain.col(k).maxCoeff()) indirect += t.magnitude(i, k);
  e.indirect_share = indirect / t.magnitude.sum();
  const Eigen::VectorXd torque_dist = torque_gain.rowwise().sum() / torque_gain.sum();
  const Eigen::VectorXd tremor_dist = t.row_sum / t.row_sum.sum();
  e.torque_tremor_distance = 0.5 * (torque_dist - tremor_dist).cwiseAbs().sum();
  return {1, e.summed_magnitude_ratio > 2.0 && e.indirect_share > 0.01 && e.torque_tremor_distance > 0.2};
}

/// 2. Inertial coupling spreads more than geometric; D/K coupling little; excitation none.
PrincipleCheck principle_2(const StudyContext& c, const CouplingAnalysis& cp, PrincipleEvidence& e) {
  e.inertia_dominant_fraction_spread = cp.inertia_dominant_fraction_spread;
  e.median_ratio_spread = cp.median_ratio_spread;
  e.inertia_dominant_fraction = cp.inertia_dominant_fraction;
  e.median_ratio = cp.median_ratio;
  e.inertia_dominant_fraction_band = cp.inertia_dominant_fraction_band;
  e.median_ratio_band = cp.median_ratio_band;
  e.damping_stiffness_coupling_median_change = cp.damping_stiffness_coupling_median_change;
  // G1 as the response layer computes it: diagonal (one filter per muscle) unless a change to
  // the excitation model couples the muscles, which would make this check fail.
  const Eigen::MatrixXd g1 = transfer_matrix(c.model, c.fref, Submodel::excitation).cwiseAbs();
  const double diagonal = g1.diagonal().maxCoeff();
  e.excitation_offdiagonal_ratio = diagonal > 0 ? (g1 - Eigen::MatrixXd(g1.diagonal().asDiagonal())).maxCoeff() / diagonal : nan;
  return {2, cp.inertia_dominant_fraction_spread > 0.5 && cp.median_ratio_spread > 1.0 && cp.damping_stiffness_coupling_median_change < 0.5 &&
                 e.excitation_offdiagonal_ratio <= 1e-12};
}

/// 3. Narrow spread: each input's two largest DOF carry most (over half) of its summed tremor;
///    spread evenly over n DOF they would carry 2/n.
PrincipleCheck principle_3(const StudyContext& c, const MagnitudeTable& t, PrincipleEvidence& e) {
  e.inputs = static_cast<int>(c.p);
  e.least_narrow_share = 1.0;
  e.even_share = 2.0 / static_cast<double>(c.n);
  for (Eigen::Index k = 0; k < c.p; ++k) {
    Eigen::VectorXd col = t.magnitude.col(k);
    const double total = col.sum();
    std::sort(col.data(), col.data() + col.size(), std::greater<double>());
    const double share = col.size() > 1 ? (col(0) + col(1)) / total : 1.0;
    if (share > 0.5) ++e.narrow_inputs;
    if (share < e.least_narrow_share) {
      e.least_narrow_share = share;
      e.least_narrow_input = c.inputs[static_cast<std::size_t>(k)];
    }
    const auto strong = (t.magnitude.col(k).array() >= 0.5 * col(0)).count();
    if (strong > 2) e.wide_inputs.emplace_back(c.inputs[static_cast<std::size_t>(k)], static_cast<long>(strong));
  }
  return {3, e.narrow_inputs == c.p};
}

/// 4. Uniform input: tremor increases proximal to distal; every input's largest DOF is distal.
PrincipleCheck principle_4(const StudyContext& c, const MagnitudeTable& t, const TopContributors& top, PrincipleEvidence& e) {
  const auto& distal_dofs = c.opt.distal_dofs;
  for (const auto& per_input : top.top_dof_per_input) {
    bool all = true;
    for (const auto& d : per_input) all = all && std::find(distal_dofs.begin(), distal_dofs.end(), d) != distal_dofs.end();
    e.all_distal_frequencies += all;
  }
  // Group means along the chain: shoulder, elbow, forearm and wrist.
  auto group_mean = [&](const std::vector<std::string>& names) {
    double s = 0;
    int count = 0;
    for (const auto& nm : names)
      for (Eigen::Index i = 0; i < c.n; ++i)
        if (c.model.dof_names[static_cast<std::size_t>(i)] == nm) { s += t.row_mean(i); ++count; }
    return count ? s / count : nan;
  };
  e.shoulder_mean = group_mean({"SFE", "SAA", "SIER"});
  e.elbow_mean = group_mean({"EFE"});
  e.distal_mean = group_mean(defaults::distal_dofs());
  e.distal_dof_share = t.distal_dof_share;
  e.band_frequencies = static_cast<int>(c.band.size());
  const bool increasing = e.shoulder_mean < e.elbow_mean && e.elbow_mean < e.distal_mean;
  return {4, increasing && e.all_distal_frequencies == e.band_frequencies};
}

/// Principles 1-4 from the table, coupling and top contributors, which run_study computes
/// whenever the principles are asked for.
void check_principles(const StudyContext& c, StudyResult& r) {
  PrincipleEvidence& e = r.principle_evidence;
  e.band_low_hz = c.band.front();
  e.band_high_hz = c.band.back();
  e.reference_hz = c.fref;
  r.principles.push_back(principle_1(c, *r.table, e));
  r.principles.push_back(principle_2(c, *r.coupling, e));
  r.principles.push_back(principle_3(c, *r.table, e));
  r.principles.push_back(principle_4(c, *r.table, *r.top, e));
}

}  // namespace

StudyResult run_study(const LimbModel& model, const StudyOptions& opt, const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  auto wants = [&](Analysis a) { return std::find(opt.analyses.begin(), opt.analyses.end(), a) != opt.analyses.end(); };
  // The principles draw on the magnitude ratios' band sweep, the table, the top contributors and
  // the coupling: those run for them too, and are dropped at the end unless asked for.
  const bool principles = wants(Analysis::principles);
  const StudyContext c(model, opt);
  StudyResult r;
  r.options = opt;
  r.model_name = model.name;
  r.dofs = model.dof_names;
  r.inputs = c.inputs;

  if (wants(Analysis::time_domain)) { say("time-domain progression"); r.time_domain = time_domain_progression(c); }
  if (wants(Analysis::impulse)) { say("impulse responses and settling times"); r.impulse = impulse_analysis(c); }
  if (wants(Analysis::magnitude) || principles) { say("magnitude ratios over the band and resonances"); r.magnitude = magnitude_ratios(c); }
  if (wants(Analysis::phasors)) { say("phasors at the reference frequency"); r.phasors = phasors_at_reference(c); }
  if (wants(Analysis::magnitude_table) || principles) { say("magnitude table at the reference frequency"); r.table = magnitude_table(c); }
  if (wants(Analysis::top_contributors) || principles) { say("largest DOF per input and largest input per DOF"); r.top = top_contributors(c); }
  if (wants(Analysis::coupling) || principles) { say("coupling analysis"); r.coupling = coupling_analysis(c); }
  if (wants(Analysis::sensitivity)) { say("sensitivity"); r.sensitivity = sensitivity_analysis(c); }
  if (principles) { say("principles"); check_principles(c, r); }
  if (wants(Analysis::reflex) && model.feedback) { say("reflex loop: margins, open against closed loop"); r.reflex = reflex_analysis(model, opt); }

  if (!wants(Analysis::magnitude)) r.magnitude.reset();
  if (!wants(Analysis::magnitude_table)) r.table.reset();
  if (!wants(Analysis::top_contributors)) r.top.reset();
  if (!wants(Analysis::coupling)) r.coupling.reset();
  return r;
}

}  // namespace tremor
