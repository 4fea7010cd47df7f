#include "tremor/response/spectral.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tremor {

namespace {
constexpr double spectral_two_pi = 6.283185307179586476925286766559;
}

WelchSpectrum welch(const Eigen::MatrixXd& signals, double fs, int segment_samples) {
  const Eigen::Index n = signals.rows(), count = signals.cols();
  if (n < 4) throw std::invalid_argument("welch: expected at least 4 samples, found " + std::to_string(n));
  if (!(fs > 0) || !std::isfinite(fs)) throw std::invalid_argument("welch: expected a positive sample rate");
  if (segment_samples < 4) throw std::invalid_argument("welch: expected segments of at least 4 samples");
  if (count < 1) throw std::invalid_argument("welch: expected at least one signal");
  const Eigen::Index l = std::min<Eigen::Index>(segment_samples, n);
  const Eigen::Index hop = std::max<Eigen::Index>(l / 2, 1);
  const Eigen::Index segments = (n - l) / hop + 1;
  Eigen::VectorXd window(l);
  for (Eigen::Index i = 0; i < l; ++i) window(i) = 0.5 * (1.0 - std::cos(spectral_two_pi * static_cast<double>(i) / static_cast<double>(l)));
  const double power = window.squaredNorm();
  const Eigen::Index bins = l / 2 + 1;
  WelchSpectrum s;
  s.sample_rate_hz = fs;
  s.segment_samples = static_cast<int>(l);
  s.segments = static_cast<int>(segments);
  s.resolution_hz = fs / static_cast<double>(l);
  s.frequencies_hz.resize(bins);
  for (Eigen::Index k = 0; k < bins; ++k) s.frequencies_hz(k) = static_cast<double>(k) * s.resolution_hz;
  s.psd = Eigen::MatrixXd::Zero(bins, count);
  s.cross_to_first = Eigen::MatrixXcd::Zero(bins, count);
  Eigen::FFT<double> fft;
  std::vector<double> segment(static_cast<std::size_t>(l));
  std::vector<std::complex<double>> spectrum;
  std::vector<std::vector<std::complex<double>>> transforms(static_cast<std::size_t>(count));
  for (Eigen::Index g = 0; g < segments; ++g) {
    const Eigen::Index start = g * hop;
    for (Eigen::Index c = 0; c < count; ++c) {
      const double mean = signals.col(c).segment(start, l).mean();
      for (Eigen::Index i = 0; i < l; ++i) segment[static_cast<std::size_t>(i)] = (signals(start + i, c) - mean) * window(i);
      fft.fwd(spectrum, segment);
      transforms[static_cast<std::size_t>(c)] = spectrum;
    }
    for (Eigen::Index c = 0; c < count; ++c)
      for (Eigen::Index k = 0; k < bins; ++k) {
        const std::complex<double> x = transforms[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
        const std::complex<double> x0 = transforms[0][static_cast<std::size_t>(k)];
        s.psd(k, c) += std::norm(x);
        s.cross_to_first(k, c) += std::conj(x0) * x;
      }
  }
  // One-sided density: every bin but DC (and Nyquist for an even L) counts twice.
  for (Eigen::Index k = 0; k < bins; ++k) {
    const bool single = k == 0 || (l % 2 == 0 && k == bins - 1);
    const double scale = (single ? 1.0 : 2.0) / (fs * power * static_cast<double>(segments));
    s.psd.row(k) *= scale;
    s.cross_to_first.row(k) *= scale;
  }
  return s;
}

SpectralPeak spectral_peak(const WelchSpectrum& s, double lo, double hi) {
  const Eigen::VectorXd total = s.psd.rowwise().sum();
  SpectralPeak p;
  p.bin = -1;
  for (Eigen::Index k = 0; k < total.size(); ++k) {
    const double f = s.frequencies_hz(k);
    if (f < lo - 1e-9 || f > hi + 1e-9) continue;
    if (p.bin < 0 || total(k) > total(p.bin)) p.bin = k;
  }
  if (p.bin < 0)
    throw std::invalid_argument("spectral_peak: no frequency bin in the band (resolution " + std::to_string(s.resolution_hz) + " Hz)");
  p.frequency_hz = s.frequencies_hz(p.bin);
  if (p.bin > 0 && p.bin + 1 < total.size() && total(p.bin - 1) > 0 && total(p.bin + 1) > 0 && total(p.bin) > 0) {
    const double a = std::log(total(p.bin - 1)), b = std::log(total(p.bin)), c = std::log(total(p.bin + 1));
    const double denom = a - 2 * b + c;
    if (denom < 0) {
      const double shift = std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
      p.frequency_hz += shift * s.resolution_hz;
    }
  }
  return p;
}

Eigen::VectorXd band_amplitude(const WelchSpectrum& s, double lo, double hi) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(s.psd.cols());
  for (Eigen::Index k = 0; k < s.psd.rows(); ++k) {
    const double f = s.frequencies_hz(k);
    if (f >= lo - 1e-9 && f <= hi + 1e-9) sum += s.psd.row(k).transpose();
  }
  return (2.0 * sum * s.resolution_hz).cwiseSqrt();
}

Eigen::VectorXd relative_phase(const WelchSpectrum& s, Eigen::Index bin) {
  Eigen::VectorXd out(s.cross_to_first.cols());
  for (Eigen::Index c = 0; c < out.size(); ++c) out(c) = std::arg(s.cross_to_first(bin, c));
  return out;
}

}  // namespace tremor
