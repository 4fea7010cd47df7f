#include "tremor/response/frequency_response.hpp"

#include <cmath>
#include <stdexcept>

namespace tremor {

Submodel parse_submodel(const std::string& name) {
  if (name == "full") return Submodel::full;
  if (name == "excitation") return Submodel::excitation;
  if (name == "geometry") return Submodel::geometry;
  if (name == "impedance") return Submodel::impedance;
  if (name == "force") return Submodel::force;
  throw std::invalid_argument("unknown submodel '" + name + "' (expected full, excitation, geometry, impedance or force)");
}

std::string to_string(Submodel submodel) {
  switch (submodel) {
    case Submodel::full: return "full";
    case Submodel::excitation: return "excitation";
    case Submodel::geometry: return "geometry";
    case Submodel::impedance: return "impedance";
    case Submodel::force: return "force";
  }
  return "?";
}

std::vector<std::string> output_names(const LimbModel& model, Submodel submodel) {
  return submodel == Submodel::excitation ? model.muscle_names() : model.dof_names;
}

std::vector<std::string> input_names(const LimbModel& model, Submodel submodel) {
  return submodel == Submodel::impedance ? model.dof_names : model.muscle_names();
}

Eigen::VectorXcd excitation_gains(const LimbModel& model, double omega) {
  Eigen::VectorXcd g(model.muscle_count());
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    g(k) = mu.peak_force_n / (Complex(1.0, omega * mu.t1_s) * Complex(1.0, omega * mu.t2_s));
  }
  return g;
}

Eigen::MatrixXcd dynamic_stiffness(const LimbModel& model, double omega) {
  Eigen::MatrixXcd z(model.dof_count(), model.dof_count());
  z.real() = model.stiffness - omega * omega * model.inertia;
  z.imag() = omega * model.damping;
  return z;
}

ResponseWorkspace::ResponseWorkspace(const LimbModel& model)
    : z_(model.dof_count(), model.dof_count()),
      rhs_(model.dof_count(), model.muscle_count()),
      gains_(model.muscle_count()),
      lu_(model.dof_count()) {}

void ResponseWorkspace::factorise(const LimbModel& model, double omega) {
  const Eigen::Index n = model.dof_count();
  if (z_.rows() != n) z_.resize(n, n);
  z_.real() = model.stiffness - omega * omega * model.inertia;
  z_.imag() = omega * model.damping;
  lu_.compute(z_);
}

void ResponseWorkspace::force(const LimbModel& model, double omega, Eigen::MatrixXcd& out) {
  factorise(model, omega);
  rhs_ = model.moment_arm_m.cast<Complex>();
  out.resize(model.dof_count(), model.muscle_count());
  out.noalias() = lu_.solve(rhs_);
}

void ResponseWorkspace::full(const LimbModel& model, double omega, Eigen::MatrixXcd& out) {
  const Eigen::Index m = model.muscle_count();
  if (gains_.size() != m) gains_.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    gains_(k) = mu.peak_force_n / (Complex(1.0, omega * mu.t1_s) * Complex(1.0, omega * mu.t2_s));
  }
  force(model, omega, out);
  out *= gains_.asDiagonal();
}

void ResponseWorkspace::impedance(const LimbModel& model, double omega, Eigen::MatrixXcd& out) {
  factorise(model, omega);
  out.resize(model.dof_count(), model.dof_count());
  out = lu_.inverse();
}

Eigen::MatrixXcd transfer_matrix(const LimbModel& model, double frequency_hz, Submodel submodel) {
  const double w = angular_frequency(frequency_hz);
  Eigen::MatrixXcd out;
  switch (submodel) {
    case Submodel::excitation: return excitation_gains(model, w).asDiagonal();
    case Submodel::geometry: return model.moment_arm_m.cast<Complex>();
    case Submodel::impedance: ResponseWorkspace(model).impedance(model, w, out); return out;
    case Submodel::force: ResponseWorkspace(model).force(model, w, out); return out;
    case Submodel::full: ResponseWorkspace(model).full(model, w, out); return out;
  }
  return out;
}

FrequencySweep sweep(const LimbModel& model, const std::vector<double>& frequencies_hz, Submodel submodel) {
  FrequencySweep s;
  s.submodel = submodel;
  s.frequencies_hz = frequencies_hz;
  s.values.resize(frequencies_hz.size());
  ResponseWorkspace ws(model);
  for (std::size_t f = 0; f < frequencies_hz.size(); ++f) {
    const double w = angular_frequency(frequencies_hz[f]);
    switch (submodel) {
      case Submodel::full: ws.full(model, w, s.values[f]); break;
      case Submodel::force: ws.force(model, w, s.values[f]); break;
      case Submodel::impedance: ws.impedance(model, w, s.values[f]); break;
      case Submodel::excitation: s.values[f] = excitation_gains(model, w).asDiagonal(); break;
      case Submodel::geometry: s.values[f] = model.moment_arm_m.cast<Complex>(); break;
    }
  }
  return s;
}

MagnitudePhase magnitude_phase(const FrequencySweep& s) {
  MagnitudePhase out;
  const std::size_t nf = s.values.size();
  out.magnitude.resize(nf);
  out.phase_deg.resize(nf);
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (std::size_t f = 0; f < nf; ++f) {
    out.magnitude[f] = s.values[f].cwiseAbs();
    Eigen::MatrixXd wrapped = s.values[f].unaryExpr([](const Complex& c) { return std::arg(c); }) * deg;
    if (f == 0) {
      out.phase_deg[f] = wrapped;
      continue;
    }
    // Unwrap: choose the 360-degree multiple closest to the previous frequency's phase.
    const Eigen::MatrixXd& prev = out.phase_deg[f - 1];
    out.phase_deg[f] = wrapped + 360.0 * ((prev - wrapped) / 360.0).array().round().matrix();
  }
  return out;
}

std::vector<double> frequency_grid(double lo, double hi, double step) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi >= lo))
    throw std::invalid_argument("a frequency band needs 0 <= low <= high");
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("a frequency step must be positive");
  std::vector<double> out;
  const auto count = static_cast<long>(std::floor((hi - lo) / step + 1e-3));
  for (long i = 0; i <= count; ++i) out.push_back(lo + static_cast<double>(i) * step);
  return out;
}

}  // namespace tremor
