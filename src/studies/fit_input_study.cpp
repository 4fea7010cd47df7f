#include "tremor/studies/fit_input_study.hpp"

#include "tremor/model/defaults.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/linear_fit.hpp"
#include "tremor/problem/input_error.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/spectral.hpp"
#include "tremor/studies/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tremor {

namespace {

constexpr double fit_pi = 3.14159265358979323846;

std::string fit_number(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The measured tremor per DOF at one frequency, from either kind of measurement.
struct MeasuredTremor {
  double frequency_hz = 0;
  std::vector<std::string> dofs;
  Eigen::VectorXd amplitude, phase;  // rad; phase empty without phases
  std::string reference;
};

MeasuredTremor from_series(const TremorMeasurement& m, const TremorTimeSeries& s, const FitInputOptions& o, bool want_phases,
                           SeriesSpectrum& out) {
  const Eigen::Index n = s.time_s.size();
  const double fs = s.sample_rate_hz();
  const double duration = s.time_s(n - 1) - s.time_s(0);
  const std::string& file = m.input_files.empty() ? m.path : m.input_files.back();
  // The tremor band must lie below the Nyquist frequency and the segments must resolve it.
  if (fs < 2.0 * defaults::tremor_band_high_hz)
    throw InputError(file, "/time_s", "a sample rate above twice the tremor band's top (" + fit_number(2 * defaults::tremor_band_high_hz) +
                                          " Hz)", fit_number(fs) + " Hz");
  const int segment = static_cast<int>(std::min<double>(static_cast<double>(n), std::round(o.segment_s * fs)));
  const double resolution = fs / segment;
  if (resolution > 1.0)
    throw InputError(file, "/time_s", "a record of at least 1 s (Welch bins of at most 1 Hz in the tremor band)",
                     fit_number(duration) + " s (bins of " + fit_number(resolution) + " Hz)");
  const WelchSpectrum w = welch(s.angle_rad, fs, segment);
  const SpectralPeak peak = spectral_peak(w, defaults::tremor_band_low_hz, defaults::tremor_band_high_hz);
  out.sample_rate_hz = fs;
  out.duration_s = duration;
  out.samples = static_cast<int>(n);
  out.segment_s = w.segment_samples / fs;
  out.segments = w.segments;
  out.resolution_hz = w.resolution_hz;
  out.peak_hz = peak.frequency_hz;
  out.band_low_hz = std::max(0.0, peak.frequency_hz - o.band_half_width_hz);
  out.band_high_hz = peak.frequency_hz + o.band_half_width_hz;
  out.reference_dof = s.dofs.front();
  for (Eigen::Index k = 0; k < w.frequencies_hz.size() && w.frequencies_hz(k) <= 20.0 + 1e-9; ++k)
    out.frequencies_hz.push_back(w.frequencies_hz(k));
  out.psd_rad2_per_hz = w.psd.topRows(static_cast<Eigen::Index>(out.frequencies_hz.size()));
  MeasuredTremor t;
  t.frequency_hz = peak.frequency_hz;
  t.dofs = s.dofs;
  t.amplitude = band_amplitude(w, out.band_low_hz, out.band_high_hz);
  if (want_phases) {
    t.phase = relative_phase(w, peak.bin);
    t.reference = s.dofs.front();
  }
  return t;
}

// One fit of the target t by A x, x >= 0, and the regularised one toward x_bar 1.
struct LinearFit {
  Eigen::VectorXd best, regularised;
  double uniform = 0, lambda = 0;
};

LinearFit solve_fits(const Eigen::MatrixXd& a, const Eigen::VectorXd& t, double regularisation) {
  LinearFit f;
  f.best = nnls(a, t).x;
  const Eigen::VectorXd ones_col = a.rowwise().sum();  // A 1
  const double denom = ones_col.squaredNorm();
  f.uniform = denom > 0 ? std::max(0.0, ones_col.dot(t) / denom) : 0.0;
  const Eigen::Index m = a.cols();
  f.lambda = regularisation * a.squaredNorm() / static_cast<double>(m);
  Eigen::MatrixXd stacked(a.rows() + m, m);
  stacked << a, std::sqrt(f.lambda) * Eigen::MatrixXd::Identity(m, m);
  Eigen::VectorXd target(a.rows() + m);
  target << t, Eigen::VectorXd::Constant(m, std::sqrt(f.lambda) * f.uniform);
  f.regularised = nnls(stacked, target).x;
  return f;
}

// The given-phase fit's real system at rotation rho: [Re; Im] of Yt a against exp(-j rho) y.
void rotated_system(const Eigen::MatrixXcd& yt, const Eigen::VectorXcd& y, double rho, Eigen::MatrixXd& a, Eigen::VectorXd& t) {
  const Eigen::Index r = yt.rows();
  a.resize(2 * r, yt.cols());
  a << yt.real(), yt.imag();
  const Eigen::VectorXcd rotated = y * std::polar(1.0, -rho);
  t.resize(2 * r);
  t << rotated.real(), rotated.imag();
}

}  // namespace

Eigen::VectorXd FitInputResult::best() const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(muscles.size()));
  for (std::size_t k = 0; k < muscles.size(); ++k) v(static_cast<Eigen::Index>(k)) = muscles[k].best;
  return v;
}

Eigen::VectorXd FitInputResult::regularised() const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(muscles.size()));
  for (std::size_t k = 0; k < muscles.size(); ++k) v(static_cast<Eigen::Index>(k)) = muscles[k].regularised;
  return v;
}

Eigen::VectorXd fitted_amplitudes(const FitInputResult& result, const LimbModel& model, const Eigen::VectorXd& a) {
  TremorObjectiveSpec spec;
  spec.phases = result.phases;
  spec.input_amplitude = a;
  if (result.phases == PhaseAssumption::given) spec.input_phase_rad = result.input_phase_rad;
  spec.frequencies_hz = {result.frequency_hz};
  spec.aggregation = FrequencyAggregation::single;
  const TremorObjectiveSpec every = tremor_at_every_dof(spec, model);
  const Eigen::MatrixXd t = tremor_per_output(model, every, spec.frequencies_hz);
  Eigen::VectorXd out(static_cast<Eigen::Index>(result.dofs.size()));
  for (std::size_t i = 0; i < result.dofs.size(); ++i) out(static_cast<Eigen::Index>(i)) = t(model.dof_index(result.dofs[i]), 0);
  return out;
}

FitInputResult fit_input(const LimbModel& model, const std::string& model_path, const TremorMeasurement& measurement,
                         const FitInputOptions& o) {
  FitInputResult r;
  r.measurement_name = measurement.name;
  r.measurement_path = measurement.path;
  r.description = measurement.description;
  r.model_name = model.name;
  r.model_path = model_path;
  r.closed_loop = model.closed_loop();
  r.phases = o.phases ? *o.phases : measurement.phases;
  r.regularisation = o.regularisation;
  r.pinned_fraction = o.pinned_fraction;
  const bool given = r.phases == PhaseAssumption::given;
  MeasuredTremor t;
  if (measurement.series) {
    SeriesSpectrum s;
    t = from_series(measurement, *measurement.series, o, given, s);
    r.spectrum = s;
  } else if (measurement.amplitudes) {
    const TremorAmplitudes& a = *measurement.amplitudes;
    t.frequency_hz = a.frequency_hz;
    t.dofs = a.dofs;
    t.amplitude = a.amplitude_rad;
    t.phase = a.phase_rad;
    t.reference = a.reference_dof;
    if (given && t.phase.size() == 0)
      throw InputError(measurement.path, "/dofs", "a \"phase_deg\" at every DOF for the given phase assumption", "none");
  } else {
    throw std::invalid_argument("fit_input: a measurement with neither amplitudes nor a time series");
  }
  for (const auto& d : t.dofs)
    if (std::find(model.dof_names.begin(), model.dof_names.end(), d) == model.dof_names.end())
      throw InputError(measurement.path, "/dofs/" + d, "a DOF of the model '" + model.name + "'", "'" + d + "'");
  if (!(t.amplitude.maxCoeff() > 0))
    throw InputError(measurement.path, "", "a tremor: a positive amplitude at one DOF at least", "every amplitude 0");
  r.frequency_hz = t.frequency_hz;
  r.dofs = t.dofs;
  for (const auto& d : model.dof_names)
    if (std::find(r.dofs.begin(), r.dofs.end(), d) == r.dofs.end()) r.unmeasured_dofs.push_back(d);
  r.measured_rad = t.amplitude;
  if (given) {
    r.measured_phase_rad = t.phase;
    r.reference_dof = t.reference;
  }
  const Eigen::Index m = model.muscle_count(), nr = static_cast<Eigen::Index>(r.dofs.size());
  r.input_phase_rad = Eigen::VectorXd::Zero(m);
  for (const auto& [name, phase] : measurement.input_phase_rad) r.input_phase_rad(model.muscle_index(name)) = phase;
  if (!given) r.input_phase_rad.resize(0);
  if (o.tolerance_rad) r.tolerance_rad = *o.tolerance_rad;
  else if (measurement.tolerance_rad) r.tolerance_rad = *measurement.tolerance_rad;
  else {
    r.tolerance_rad = 0.02 * r.measured_rad.maxCoeff();
    r.tolerance_is_default = true;
  }

  // Y at the measured DOF: the full (closed-loop when closed) response, rad per a.u.
  ResponseWorkspace ws(model);
  Eigen::MatrixXcd g;
  ws.full(angular_frequency(r.frequency_hz), g);
  Eigen::MatrixXcd y(nr, m);
  for (Eigen::Index i = 0; i < nr; ++i) y.row(i) = g.row(model.dof_index(r.dofs[static_cast<std::size_t>(i)]));
  r.gain_rad_per_au = y.cwiseAbs();
  const Eigen::MatrixXd& h = r.gain_rad_per_au;
  const Eigen::VectorXd& amp = r.measured_rad;

  // The fit's matrix A and target, the best and regularised solutions in the fit's unknowns.
  Eigen::MatrixXd a;
  Eigen::VectorXd target;
  Eigen::MatrixXcd yt;   // given: Y diag(exp(j phi))
  Eigen::VectorXcd yc;   // given: the measured phasors
  switch (r.phases) {
    case PhaseAssumption::sum:
      a = h;
      target = amp;
      break;
    case PhaseAssumption::rms:
      a = h.cwiseAbs2();
      target = amp.cwiseAbs2();
      break;
    case PhaseAssumption::given: {
      yt = y;
      for (Eigen::Index k = 0; k < m; ++k) yt.col(k) *= std::polar(1.0, r.input_phase_rad(k));
      yc.resize(nr);
      for (Eigen::Index i = 0; i < nr; ++i) yc(i) = std::polar(amp(i), r.measured_phase_rad(i));
      // The common rotation: a scan, then golden-section search over one scan step either side.
      auto misfit = [&](double rho) {
        Eigen::MatrixXd aa;
        Eigen::VectorXd tt;
        rotated_system(yt, yc, rho, aa, tt);
        return nnls(aa, tt).residual_norm;
      };
      const int points = std::max(8, o.rotation_scan_points);
      const double step = 2 * fit_pi / points;
      double best_rho = 0, best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < points; ++i) {
        const double rho = -fit_pi + step * i;
        const double v = misfit(rho);
        if (v < best) {
          best = v;
          best_rho = rho;
        }
      }
      double lo = best_rho - step, hi = best_rho + step;
      const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
      double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
      double f1 = misfit(x1), f2 = misfit(x2);
      for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
        if (f1 < f2) {
          hi = x2;
          x2 = x1;
          f2 = f1;
          x1 = hi - golden * (hi - lo);
          f1 = misfit(x1);
        } else {
          lo = x1;
          x1 = x2;
          f1 = f2;
          x2 = lo + golden * (hi - lo);
          f2 = misfit(x2);
        }
      }
      const double refined = 0.5 * (lo + hi);
      r.rotation_rad = misfit(refined) <= best ? refined : best_rho;
      r.rotation_rad = std::remainder(r.rotation_rad, 2 * fit_pi);
      rotated_system(yt, yc, r.rotation_rad, a, target);
      break;
    }
  }
  const LinearFit fit = solve_fits(a, target, o.regularisation);
  r.lambda = fit.lambda;
  const bool squares = r.phases == PhaseAssumption::rms;
  Eigen::VectorXd best = squares ? fit.best.cwiseSqrt() : fit.best;
  Eigen::VectorXd reg = squares ? fit.regularised.cwiseSqrt() : fit.regularised;
  r.uniform_level = squares ? std::sqrt(fit.uniform) : fit.uniform;

  // Residuals in rad per DOF: the amplitude's error under sum and rms, the phasor's under given.
  auto residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& model_amp) {
    Eigen::VectorXd res(nr);
    if (given) {
      const Eigen::VectorXcd p = yt * x.cast<Complex>();
      model_amp = p.cwiseAbs();
      const Eigen::VectorXcd target_phasor = yc * std::polar(1.0, -r.rotation_rad);
      res = (p - target_phasor).cwiseAbs();
    } else {
      model_amp = squares ? (h.cwiseAbs2() * x.cwiseAbs2()).cwiseSqrt() : Eigen::VectorXd(h * x);
      res = (model_amp - amp).cwiseAbs();
    }
    return res;
  };
  r.residual_rad = residuals(best, r.best_fit_rad);
  r.regularised_residual_rad = residuals(reg, r.regularised_fit_rad);
  r.max_residual_rad = r.residual_rad.maxCoeff();
  r.rms_residual_rad = std::sqrt(r.residual_rad.squaredNorm() / static_cast<double>(nr));
  r.band_rad = r.max_residual_rad + r.tolerance_rad;
  // A floor for round-off: a band of exactly zero (an exact fit and no tolerance) leaves a set
  // the simplex cannot meet to the last digit.
  const double beta = std::max(r.band_rad, 1e-9 * amp.maxCoeff());

  // The feasible set {x >= 0 : every DOF within beta} as A_ub x <= b_ub, in the fit's unknowns.
  Eigen::MatrixXd aub;
  Eigen::VectorXd bub;
  if (given) {
    aub.resize(8 * nr, m);
    bub.resize(8 * nr);
    const Eigen::VectorXcd target_phasor = yc * std::polar(1.0, -r.rotation_rad);
    for (Eigen::Index i = 0; i < nr; ++i)
      for (int q = 0; q < 8; ++q) {
        const Complex dir = std::polar(1.0, -q * fit_pi / 4);
        aub.row(8 * i + q) = (yt.row(i) * dir).real();
        bub(8 * i + q) = beta + (target_phasor(i) * dir).real();
      }
  } else {
    aub.resize(2 * nr, m);
    bub.resize(2 * nr);
    for (Eigen::Index i = 0; i < nr; ++i) {
      const double up = squares ? (amp(i) + beta) * (amp(i) + beta) : amp(i) + beta;
      const double low = squares ? std::pow(std::max(0.0, amp(i) - beta), 2) : amp(i) - beta;
      aub.row(2 * i) = a.row(i);
      bub(2 * i) = up;
      aub.row(2 * i + 1) = -a.row(i);
      bub(2 * i + 1) = -low;
    }
  }
  r.muscles.resize(static_cast<std::size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) {
    MuscleEstimate& e = r.muscles[static_cast<std::size_t>(k)];
    e.name = model.muscles[static_cast<std::size_t>(k)].name;
    e.best = best(k);
    e.regularised = reg(k);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
    c(k) = 1.0;
    const LpResult lo = linear_program(c, aub, bub);
    const LpResult hi = linear_program(-c, aub, bub);
    r.linear_programs += 2;
    // The best fit lies in the set by construction, so neither program is infeasible; should
    // round-off say so, the best fit's own value stands for the bound.
    const double lo_v = lo.status == LpStatus::optimal ? lo.x(k) : fit.best(k);
    const double hi_v = hi.status == LpStatus::unbounded ? std::numeric_limits<double>::infinity()
                        : hi.status == LpStatus::optimal ? hi.x(k)
                                                         : fit.best(k);
    e.lower = squares ? std::sqrt(std::max(0.0, std::min(lo_v, fit.best(k)))) : std::min(lo_v, fit.best(k));
    e.upper = squares ? std::sqrt(std::max(hi_v, fit.best(k))) : std::max(hi_v, fit.best(k));
    const double scale = std::max(0.5 * (e.lower + e.upper), r.uniform_level);
    e.pinned = std::isfinite(e.upper) && e.upper - e.lower <= o.pinned_fraction * scale;
  }
  return r;
}

std::optional<FitInputResult> apply_measured_input(InterventionProblem& problem) {
  if (!problem.measurement) return std::nullopt;
  LimbModel model = problem.model;
  if (problem.loop.closed) {
    LoopSetting setting;
    model = close_loop(problem.model, problem.loop, problem.path, setting);
  }
  FitInputResult fit = fit_input(model, problem.model_path, *problem.measurement);
  const Eigen::VectorXd a = fit.regularised();
  if (!(a.maxCoeff() > 0))
    throw InputError(problem.path, "/objective/input/measurement", "a measurement whose fitted input is positive in one muscle at least",
                     "every muscle's estimate 0");
  problem.objective.input_amplitude = a;
  if (problem.objective.phases == PhaseAssumption::given && problem.objective.input_phase_rad.size() == 0)
    problem.objective.input_phase_rad =
        fit.input_phase_rad.size() > 0 ? fit.input_phase_rad : Eigen::VectorXd(Eigen::VectorXd::Zero(problem.model.muscle_count()));
  return fit;
}

}  // namespace tremor
