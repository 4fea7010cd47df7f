#include "tremor/studies/analysis_study.hpp"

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

LimbModel with_diagonal_inertia(const LimbModel& model) {
  LimbModel m = model;
  m.inertia = Eigen::MatrixXd(model.inertia.diagonal().asDiagonal());
  return m;
}

LimbModel with_diagonal_damping_stiffness(const LimbModel& model) {
  LimbModel m = model;
  m.damping = Eigen::MatrixXd(model.damping.diagonal().asDiagonal());
  m.stiffness = Eigen::MatrixXd(model.stiffness.diagonal().asDiagonal());
  return m;
}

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

LimbModel with_quasi_diagonal_moment_arms(const LimbModel& model) {
  LimbModel m = model;
  const auto primary = primary_dof(model, Submodel::full);
  m.moment_arm_m.setZero();
  for (Eigen::Index k = 0; k < model.muscle_count(); ++k)
    m.moment_arm_m(primary[static_cast<std::size_t>(k)], k) = model.moment_arm_m(primary[static_cast<std::size_t>(k)], k);
  return m;
}

Eigen::MatrixXd magnitude_at(const LimbModel& model, Submodel input, double frequency_hz) {
  return transfer_matrix(model, frequency_hz, input == Submodel::impedance ? Submodel::impedance : Submodel::full).cwiseAbs();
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

namespace {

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


}  // namespace

StudyResult run_study(const LimbModel& model, const StudyOptions& opt, const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  auto wants = [&](Analysis a) { return std::find(opt.analyses.begin(), opt.analyses.end(), a) != opt.analyses.end(); };
  const Submodel input = opt.input == Submodel::impedance ? Submodel::impedance : Submodel::full;
  const bool torque = input == Submodel::impedance;
  StudyResult r;
  r.options = opt;
  r.model_name = model.name;
  r.dofs = model.dof_names;
  r.inputs = input_names_of(model, input);
  const Eigen::Index n = model.dof_count();
  const auto p = static_cast<Eigen::Index>(r.inputs.size());
  const std::vector<double> band = frequency_grid(opt.band_low_hz, opt.band_high_hz, opt.band_step_hz);
  const auto distal = indices_of(model.dof_names, opt.distal_dofs);
  const double fref = opt.reference_frequency_hz;

  if (wants(Analysis::time_domain)) {
    say("time-domain progression");
    TimeDomainProgression td;
    td.input = opt.time_domain_input;
    td.train = opt.time_domain_train;
    td.train.check();
    const Eigen::Index col = torque ? model.dof_index(td.input) : model.muscle_index(td.input);
    const auto steps = static_cast<Eigen::Index>(std::llround(opt.time_domain_duration_s / opt.time_step_s)) + 1;
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(steps, p);
    u.col(col) = sample(td.train, opt.time_step_s, steps);
    td.simulation = simulate(model, u, opt.time_step_s, input);
    const auto per = std::min<Eigen::Index>(steps, static_cast<Eigen::Index>(std::llround(1.0 / (td.train.frequency_hz * opt.time_step_s))));
    const Eigen::MatrixXd last = td.simulation.displacement.bottomRows(per);
    td.steady_peak_to_peak_rad = last.colwise().maxCoeff() - last.colwise().minCoeff();
    r.time_domain = std::move(td);
  }

  if (wants(Analysis::impulse)) {
    say("impulse responses and settling times");
    ImpulseOptions io = opt.impulse;
    io.input = input;
    r.impulse = impulse_responses(model, io);
  }

  std::vector<Eigen::MatrixXd> band_mag;
  auto band_magnitudes = [&]() -> const std::vector<Eigen::MatrixXd>& {
    if (band_mag.empty()) {
      const MagnitudePhase mp = magnitude_phase(sweep(model, band, input));
      band_mag = mp.magnitude;
    }
    return band_mag;
  };

  if (wants(Analysis::magnitude) || wants(Analysis::principles)) {
    say("magnitude ratios over the band and resonances");
    MagnitudeRatios mr;
    mr.frequencies_hz = band;
    mr.magnitude = band_magnitudes();
    mr.resonance_hz = resonance_frequencies(model, input);
    mr.decreasing.resize(n, p);
    int dec = 0, below = 0, counted = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < p; ++k) {
        bool d = true;
        for (std::size_t f = 1; f < band.size(); ++f) d = d && mr.magnitude[f](i, k) < mr.magnitude[f - 1](i, k);
        mr.decreasing(i, k) = d;
        dec += d;
        if (!std::isnan(mr.resonance_hz(i, k))) {
          ++counted;
          below += mr.resonance_hz(i, k) < opt.band_low_hz;
        }
      }
    mr.decreasing_in_band_fraction = static_cast<double>(dec) / static_cast<double>(n * p);
    mr.resonance_below_band_fraction = counted ? static_cast<double>(below) / counted : nan;
    r.magnitude = std::move(mr);
  }

  if (wants(Analysis::phasors)) {
    say("phasors at the reference frequency");
    Phasors ph;
    ph.frequency_hz = fref;
    ph.value = transfer_matrix(model, fref, input);
    r.phasors = std::move(ph);
  }

  if (wants(Analysis::magnitude_table) || wants(Analysis::principles)) {
    say("magnitude table at the reference frequency");
    MagnitudeTable t;
    t.frequency_hz = fref;
    t.magnitude = magnitude_at(model, input, fref);
    t.row_mean = t.magnitude.rowwise().mean();
    t.column_mean = t.magnitude.colwise().mean().transpose();
    t.row_sum = t.magnitude.rowwise().sum();
    t.distal_dof_share = share_of_rows(t.magnitude, distal);
    if (torque) {
      t.forearm_muscle_share = nan;
    } else {
      const auto forearm = indices_of(model.muscle_names(), opt.forearm_muscles);
      double part = 0;
      for (auto k : forearm) part += t.magnitude.col(k).sum();
      t.forearm_muscle_share = part / t.magnitude.sum();
    }
    r.table = std::move(t);
  }

  if (wants(Analysis::top_contributors) || wants(Analysis::principles)) {
    say("largest DOF per input and largest input per DOF");
    TopContributors tc;
    tc.frequencies_hz = band;
    for (const auto& mag : band_magnitudes()) {
      std::vector<std::string> per_input, per_dof;
      for (Eigen::Index k = 0; k < p; ++k) {
        Eigen::Index i = 0;
        mag.col(k).maxCoeff(&i);
        per_input.push_back(model.dof_names[static_cast<std::size_t>(i)]);
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index k = 0;
        mag.row(i).maxCoeff(&k);
        per_dof.push_back(r.inputs[static_cast<std::size_t>(k)]);
      }
      tc.top_dof_per_input.push_back(per_input);
      tc.top_input_per_dof.push_back(per_dof);
    }
    r.top = std::move(tc);
  }

  if (wants(Analysis::coupling) || wants(Analysis::principles)) {
    say("coupling analysis");
    CouplingAnalysis c;
    c.frequency_hz = fref;
    const LimbModel geometry_only = with_diagonal_inertia(model);
    const LimbModel inertia_only = torque ? with_diagonal_damping_stiffness(model) : with_quasi_diagonal_moment_arms(model);
    c.geometry_only_label = torque ? "I diagonal (damping and stiffness coupling only)" : "I diagonal (coupling by geometry)";
    c.inertia_only_label = torque ? "D and K diagonal (inertial coupling only)" : "M quasi-diagonal (coupling by inertia)";
    c.default_magnitude = magnitude_at(model, input, fref);
    c.geometry_only = magnitude_at(geometry_only, input, fref);
    c.inertia_only = magnitude_at(inertia_only, input, fref);
    const auto primary = primary_dof(model, input);
    auto tally = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool spread_only, int& dominant, int& total,
                     std::vector<double>& ratios) {
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < p; ++k) {
          if (spread_only && primary[static_cast<std::size_t>(k)] == i) continue;
          ++total;
          dominant += a(i, k) > b(i, k);
          if (a(i, k) > 0 && b(i, k) > 0) ratios.push_back(a(i, k) / b(i, k));
        }
    };
    {
      int d = 0, t = 0;
      std::vector<double> ratios;
      tally(c.inertia_only, c.geometry_only, false, d, t, ratios);
      c.inertia_dominant_fraction = static_cast<double>(d) / t;
      c.median_ratio = median(ratios);
    }
    {
      int d = 0, t = 0;
      std::vector<double> ratios;
      tally(c.inertia_only, c.geometry_only, true, d, t, ratios);
      c.inertia_dominant_fraction_spread = t ? static_cast<double>(d) / t : nan;
      c.median_ratio_spread = median(ratios);
    }
    {
      int d = 0, t = 0;
      std::vector<double> ratios;
      for (double f : band) tally(magnitude_at(inertia_only, input, f), magnitude_at(geometry_only, input, f), false, d, t, ratios);
      c.inertia_dominant_fraction_band = static_cast<double>(d) / t;
      c.median_ratio_band = median(ratios);
    }
    {
      const Eigen::MatrixXd dk = magnitude_at(with_diagonal_damping_stiffness(model), input, fref);
      std::vector<double> change;
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < p; ++k)
          if (c.default_magnitude(i, k) > 0) change.push_back(std::abs(dk(i, k) - c.default_magnitude(i, k)) / c.default_magnitude(i, k));
      c.damping_stiffness_coupling_median_change = median(change);
    }
    r.coupling = std::move(c);
  }

  if (wants(Analysis::sensitivity)) {
    say("sensitivity");
    Sensitivity s;
    s.baseline.push_back(summarise_variant("default", model, input, fref, opt.distal_dofs));
    if (!torque)
      for (const auto& [t1, t2] : opt.time_constants_s) {
        LimbModel m = model;
        for (auto& mu : m.muscles) { mu.t1_s = t1; mu.t2_s = t2; }
        s.time_constants.push_back(summarise_variant("t1 = " + fixed(1000 * t1, 0) + " ms, t2 = " + fixed(1000 * t2, 0) + " ms", m,
                                                     input, fref, opt.distal_dofs));
      }
    for (double scale : opt.impedance_scales) {
      for (int which = 0; which < 3; ++which) {
        LimbModel m = model;
        Eigen::MatrixXd& a = which == 0 ? m.inertia : which == 1 ? m.damping : m.stiffness;
        a *= scale;
        const char* name = which == 0 ? "I" : which == 1 ? "D" : "K";
        s.impedance.push_back(summarise_variant(std::string(name) + " x " + fixed(scale, 2), m, input, fref, opt.distal_dofs));
      }
    }
    for (const auto& pm : opt.postures) s.postures.push_back(summarise_variant(pm.label, pm.model, input, fref, opt.distal_dofs));
    for (double w : opt.pulse_widths_s) {
      PulseTrain t{PulseShape::triangle, opt.pulse_frequency_hz, w, 1.0, 0.0};
      t.check();
      s.pulse_widths.push_back(summarise_pulse("triangle " + fixed(1000 * w, 0) + " ms", model, input, t, opt.harmonics));
    }
    for (const auto& t : opt.pulse_shapes) {
      t.check();
      const bool has_width = t.shape == PulseShape::triangle || t.shape == PulseShape::rectangle;
      s.pulse_shapes.push_back(summarise_pulse(to_string(t.shape) + (has_width ? " " + fixed(1000 * t.width_s, 0) + " ms" : ""), model,
                                               input, t, opt.harmonics));
    }
    r.sensitivity = std::move(s);
  }

  if (wants(Analysis::principles)) {
    say("principles");
    const auto& mag = band_magnitudes();
    const MagnitudeTable& t = *r.table;
    PrincipleEvidence& e = r.principle_evidence;
    e.band_low_hz = band.front();
    e.band_high_hz = band.back();
    e.reference_hz = fref;

    // 1. Not transparent: the response filters (changes across the band) and mixes (tremor where
    //    the input exerts no direct torque; the distribution differs from that of the torques).
    {
      e.summed_magnitude_ratio = mag.front().sum() / mag.back().sum();
      Eigen::MatrixXd torque_gain = torque ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n))
                                           : Eigen::MatrixXd((model.moment_arm_m * model.peak_forces_n().asDiagonal()).cwiseAbs());
      double indirect = 0;
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < p; ++k)
          if (torque_gain(i, k) <= 1e-6 * torque_gain.col(k).maxCoeff()) indirect += t.magnitude(i, k);
      e.indirect_share = indirect / t.magnitude.sum();
      const Eigen::VectorXd torque_dist = torque_gain.rowwise().sum() / torque_gain.sum();
      const Eigen::VectorXd tremor_dist = t.row_sum / t.row_sum.sum();
      e.torque_tremor_distance = 0.5 * (torque_dist - tremor_dist).cwiseAbs().sum();
      r.principles.push_back({1, e.summed_magnitude_ratio > 2.0 && e.indirect_share > 0.01 && e.torque_tremor_distance > 0.2});
    }
    // 2. Inertial coupling spreads more than geometric; D/K coupling little; excitation none.
    {
      const CouplingAnalysis& cp = *r.coupling;
      e.inertia_dominant_fraction_spread = cp.inertia_dominant_fraction_spread;
      e.median_ratio_spread = cp.median_ratio_spread;
      e.inertia_dominant_fraction = cp.inertia_dominant_fraction;
      e.median_ratio = cp.median_ratio;
      e.inertia_dominant_fraction_band = cp.inertia_dominant_fraction_band;
      e.median_ratio_band = cp.median_ratio_band;
      e.damping_stiffness_coupling_median_change = cp.damping_stiffness_coupling_median_change;
      // G1 as the response layer computes it: diagonal (one filter per muscle) unless a change to
      // the excitation model couples the muscles, which would make this check fail.
      const Eigen::MatrixXd g1 = transfer_matrix(model, fref, Submodel::excitation).cwiseAbs();
      const double diagonal = g1.diagonal().maxCoeff();
      e.excitation_offdiagonal_ratio = diagonal > 0 ? (g1 - Eigen::MatrixXd(g1.diagonal().asDiagonal())).maxCoeff() / diagonal : nan;
      r.principles.push_back({2, cp.inertia_dominant_fraction_spread > 0.5 && cp.median_ratio_spread > 1.0 &&
                                     cp.damping_stiffness_coupling_median_change < 0.5 && e.excitation_offdiagonal_ratio <= 1e-12});
    }
    // 3. Narrow spread: each input's two largest DOF carry most (over half) of its summed tremor;
    //    spread evenly over n DOF they would carry 2/n.
    {
      e.inputs = static_cast<int>(p);
      e.least_narrow_share = 1.0;
      e.even_share = 2.0 / static_cast<double>(n);
      for (Eigen::Index k = 0; k < p; ++k) {
        Eigen::VectorXd col = t.magnitude.col(k);
        const double total = col.sum();
        std::sort(col.data(), col.data() + col.size(), std::greater<double>());
        const double share = col.size() > 1 ? (col(0) + col(1)) / total : 1.0;
        if (share > 0.5) ++e.narrow_inputs;
        if (share < e.least_narrow_share) {
          e.least_narrow_share = share;
          e.least_narrow_input = r.inputs[static_cast<std::size_t>(k)];
        }
        const auto strong = (t.magnitude.col(k).array() >= 0.5 * col(0)).count();
        if (strong > 2) e.wide_inputs.emplace_back(r.inputs[static_cast<std::size_t>(k)], static_cast<long>(strong));
      }
      r.principles.push_back({3, e.narrow_inputs == p});
    }
    // 4. Uniform input: tremor increases proximal to distal; every input's largest DOF is distal.
    {
      for (const auto& per_input : r.top->top_dof_per_input) {
        bool all = true;
        for (const auto& d : per_input) all = all && std::find(opt.distal_dofs.begin(), opt.distal_dofs.end(), d) != opt.distal_dofs.end();
        e.all_distal_frequencies += all;
      }
      // Group means along the chain: shoulder, elbow, forearm and wrist.
      auto group_mean = [&](const std::vector<std::string>& names) {
        double s = 0;
        int c2 = 0;
        for (const auto& nm : names)
          for (Eigen::Index i = 0; i < n; ++i)
            if (model.dof_names[static_cast<std::size_t>(i)] == nm) { s += t.row_mean(i); ++c2; }
        return c2 ? s / c2 : nan;
      };
      e.shoulder_mean = group_mean({"SFE", "SAA", "SIER"});
      e.elbow_mean = group_mean({"EFE"});
      e.distal_mean = group_mean(defaults::distal_dofs());
      e.distal_dof_share = t.distal_dof_share;
      e.band_frequencies = static_cast<int>(band.size());
      const bool increasing = e.shoulder_mean < e.elbow_mean && e.elbow_mean < e.distal_mean;
      r.principles.push_back({4, increasing && e.all_distal_frequencies == e.band_frequencies});
    }
  }
  if (!wants(Analysis::magnitude)) r.magnitude.reset();
  if (!wants(Analysis::magnitude_table)) r.table.reset();
  if (!wants(Analysis::top_contributors)) r.top.reset();
  if (!wants(Analysis::coupling)) r.coupling.reset();
  return r;
}

}  // namespace tremor
