// What `tremor analyse` is asked (format "tremor-analysis-problem/1", read by the io layer): the
// model, the band, the reference frequency, the input kind and the analyses to run. Plain values.
#pragma once

#include "tremor/model/defaults.hpp"
#include "tremor/model/limb_model.hpp"
#include "tremor/problem/loop_spec.hpp"
#include "tremor/problem/named_model.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/time_domain.hpp"

#include <string>
#include <utility>
#include <vector>

namespace tremor {

/// The analyses of the study, in report order.
enum class Analysis { time_domain, impulse, magnitude, phasors, magnitude_table, top_contributors, coupling, sensitivity, principles, reflex };
/// The analyses of the paper, the default of a model without feedback.
std::vector<Analysis> all_analyses();
/// Those and the reflex loop's (open against closed loop, the margins): the default of a model
/// with a feedback block, and every name a problem may list.
std::vector<Analysis> known_analyses();
Analysis parse_analysis(const std::string& name);  ///< throws std::invalid_argument
std::string to_string(Analysis analysis);

struct StudyOptions {
  std::string name = "study";
  std::string description;
  /// Submodel::full: muscle activity in (Corie & Charles 2019, uniform input = 1 a.u. in every
  /// muscle, i.e. the same fraction of each muscle's peak force); Submodel::impedance: joint
  /// torque in (Davidson & Charles 2017, 1 N m at each DOF).
  Submodel input = Submodel::full;
  double band_low_hz = defaults::tremor_band_low_hz, band_high_hz = defaults::tremor_band_high_hz,
         band_step_hz = defaults::report_band_step_hz;
  double reference_frequency_hz = defaults::reference_frequency_hz;
  std::vector<std::string> distal_dofs = defaults::distal_dofs();
  std::vector<std::string> forearm_muscles = defaults::forearm_muscles();
  std::vector<Analysis> analyses = all_analyses();

  /// Time-domain progression: this input (muscle or DOF name) driven by `time_domain_train`.
  std::string time_domain_input = "TRIlong";
  PulseTrain time_domain_train{PulseShape::triangle, 5.0, 0.110, 1.0, 0.0};
  double time_domain_duration_s = 3.0;
  double time_step_s = 1e-3;
  ImpulseOptions impulse{};

  /// Sensitivity (each list may be empty to skip that part).
  std::vector<std::pair<double, double>> time_constants_s{{0.015, 0.040}, {0.015, 0.080}, {0.030, 0.040}, {0.030, 0.080}};
  std::vector<double> impedance_scales{0.5, 2.0};
  /// Pulse trains for the input-width and input-shape sensitivity run at this frequency, low
  /// enough that the widest pulse (200 ms) fits in one period.
  double pulse_frequency_hz = 5.0;
  std::vector<double> pulse_widths_s{0.050, 0.080, 0.110, 0.140, 0.170, 0.200};
  std::vector<PulseTrain> pulse_shapes{{PulseShape::triangle, 5.0, 0.110, 1.0, 0.0},
                                       {PulseShape::rectangle, 5.0, 0.020, 1.0, 0.0},
                                       {PulseShape::squared_sine, 5.0, 0.110, 1.0, 0.0},
                                       {PulseShape::double_squared_sine, 5.0, 0.110, 1.0, 0.0}};
  int harmonics = 10;                ///< harmonics of a pulse train followed to the output
  std::vector<NamedModel> postures;  ///< extra models for the posture sensitivity
};

struct AnalysisProblem {
  std::string path;        ///< the problem file
  std::string model_path;  ///< resolved relative to the problem file's folder
  LimbModel model;
  LoopSpec loop;           ///< "loop" and "reflex" (the CLI closes the loop after reading)
  StudyOptions options;    ///< options.postures holds the loaded posture models
  /// Every file read: the problem, its model and the posture models (a results folder must not
  /// hold any of them, or replacing it would delete them).
  std::vector<std::string> input_files;
};

/// The files a run must not overwrite: input_files, or the problem and its model when the reader
/// did not list them.
std::vector<std::string> files_read(const AnalysisProblem& problem);

}  // namespace tremor
