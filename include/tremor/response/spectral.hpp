// Spectral estimates of measured signals: Welch's averaged periodogram, its peak in a band and the
// band's amplitude.
//
// Welch (1967): the record is cut into segments of L samples overlapping by half, each has its
// mean removed and is multiplied by a Hann window w_i = 0.5 (1 - cos(2 pi i / L)), and the
// one-sided power spectral density is the mean over segments of 2 |X_k|^2 / (fs sum w_i^2) (the
// DC and Nyquist bins not doubled), in squared signal units per Hz. The FFT is Eigen's
// unsupported FFT module (kissfft backend); the averaging, window and scaling are ours.
// A sinusoid of amplitude A has power A^2/2: the band power is the PSD summed over the band's
// bins times the bin width fs / L, and the band amplitude sqrt(2 band power).
#pragma once

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace tremor {

struct WelchSpectrum {
  double sample_rate_hz = 0;
  int segment_samples = 0;   ///< L
  int segments = 0;          ///< how many were averaged
  double resolution_hz = 0;  ///< fs / L, the bin width
  Eigen::VectorXd frequencies_hz;  ///< L/2 + 1 bins, k fs / L
  /// One column per signal: the one-sided PSD (signal units^2 / Hz).
  Eigen::MatrixXd psd;
  /// Cross spectra S_{0j} of signal 0 (the reference) with each signal j, averaged like the PSD:
  /// their argument is the phase of j relative to signal 0 (positive when j leads).
  Eigen::MatrixXcd cross_to_first;
};

/// Welch's estimate of the columns of `signals` (one sample per row, uniform rate
/// `sample_rate_hz`) with segments of `segment_samples` (clipped to the record's length).
/// Throws std::invalid_argument for fewer than 4 samples, a non-positive rate or segment.
WelchSpectrum welch(const Eigen::MatrixXd& signals, double sample_rate_hz, int segment_samples);

/// The tremor peak of a spectrum: the bin of largest summed PSD (over all signals) in [lo, hi],
/// refined by a parabola through the logarithms of that bin and its neighbours (a Hann window's
/// peak is close to a Gaussian, whose log is a parabola).
struct SpectralPeak {
  double frequency_hz = 0;  ///< refined
  Eigen::Index bin = 0;     ///< the largest bin
};
SpectralPeak spectral_peak(const WelchSpectrum& spectrum, double lo_hz, double hi_hz);

/// sqrt(2 sum_{k in band} PSD_k df) per signal over the bins within [lo, hi]: a sinusoid's
/// amplitude when the band holds its whole main lobe.
Eigen::VectorXd band_amplitude(const WelchSpectrum& spectrum, double lo_hz, double hi_hz);

/// The phase (rad) of each signal relative to signal 0 at a bin: arg S_{0j}.
Eigen::VectorXd relative_phase(const WelchSpectrum& spectrum, Eigen::Index bin);

}  // namespace tremor
