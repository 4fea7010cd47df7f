// How fast a model's free response dies out: its impedance modes (declared in modes.hpp) and the
// impulse record's default length (time_domain.hpp). Apart from the frequency-response kernels:
// the io layer sizes an analysis problem's impulse record with these, and the fuzz build of the
// loaders compiles this file and not the kernels.
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/state_space.hpp"
#include "tremor/response/time_domain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tremor {

ImpedanceModes impedance_modes(const LimbModel& model) {
  const ModalForm mf = modal_form(model);
  std::vector<Complex> kept;
  for (Eigen::Index r = 0; r < mf.poles.size(); ++r) {
    const Complex p = mf.poles(r);
    if (p.imag() > 0 || std::abs(p.imag()) <= 1e-12 * std::abs(p)) kept.push_back(Complex(p.real(), std::max(p.imag(), 0.0)));
  }
  std::sort(kept.begin(), kept.end(), [](const Complex& a, const Complex& b) { return std::abs(a) < std::abs(b); });
  ImpedanceModes out;
  const auto n = static_cast<Eigen::Index>(kept.size());
  out.poles.resize(n);
  out.natural_frequencies_hz.resize(n);
  out.damping_ratios.resize(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const Complex p = kept[static_cast<std::size_t>(r)];
    out.poles(r) = p;
    out.natural_frequencies_hz(r) = std::abs(p) / two_pi;
    out.damping_ratios(r) = -p.real() / std::abs(p);
  }
  return out;
}

double slowest_decay_rate(const LimbModel& model) {
  double sigma = std::numeric_limits<double>::infinity();
  for (const Muscle& mu : model.muscles) sigma = std::min(sigma, 1.0 / std::max(mu.t1_s, mu.t2_s));
  const ImpedanceModes modes = impedance_modes(model);
  for (Eigen::Index r = 0; r < modes.poles.size(); ++r) sigma = std::min(sigma, -modes.poles(r).real());
  return sigma;
}

double impulse_duration_s(const LimbModel& model, const ImpulseOptions& opt) {
  return opt.duration_s > 0 ? opt.duration_s : 2.0 * std::log(1000.0) / slowest_decay_rate(model);
}

}  // namespace tremor
