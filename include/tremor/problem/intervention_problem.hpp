// What `tremor evaluate`, `sweep` and `optimise` are asked (format "tremor-intervention-problem/1",
// read by the io layer; documented in README.md and problems/schema/intervention-problem.schema.json):
// the model and its postures, the objective, the constraints, the interventions to assess, the
// sweep and the search. Plain values.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/model/limb_model.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/optimise/search_spec.hpp"
#include "tremor/problem/loop_spec.hpp"
#include "tremor/problem/measurement.hpp"
#include "tremor/problem/named_model.hpp"
#include "tremor/problem/patient_tremor.hpp"
#include "tremor/problem/population_problem.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// How a robust design combines the objective over the postures.
enum class PostureCombination { mean, worst };
std::string to_string(PostureCombination combination);  ///< "mean" or "worst"

/// The sweep behind principles 5 and 6: inertia, damping and stiffness added at each DOF in
/// amounts proportional to that DOF's own diagonal value (and a hand mass).
struct SweepSpec {
  /// Amounts as multiples of the DOF's own diagonal I, D or K (and of reference_mass_kg for the
  /// hand mass).
  std::vector<double> scales{0.25, 1.0, 4.0};
  double reference_mass_kg = 0.5;      ///< hand mass at scale 1 (a weighted utensil)
  double radius_of_gyration_m = 0.0;   ///< of the hand mass
  std::vector<double> frequencies_hz;  ///< empty: the tremor band every defaults::coarse_band_step_hz
  bool include_hand_mass = true;       ///< only where the model has a hand Jacobian
};

struct InterventionProblem {
  /// `path` names the problem in errors and reports: its file, or what a caller called a problem
  /// given as text. `directory` is where the relative paths in it (models, measurements) resolve:
  /// the file's folder, or the caller's choice for text.
  std::string path, name, description;
  std::string directory;
  std::string model_path;
  LimbModel model;
  /// "loop" and "reflex": open (the default) or the reflex loop closed, on the model and every
  /// posture (the CLI closes it after reading: close_loop() of the studies).
  LoopSpec loop;
  /// Robust designs: the objective over several postures (empty: the model alone).
  std::vector<NamedModel> postures;
  PostureCombination posture_combination = PostureCombination::mean;
  TremorObjectiveSpec objective;
  /// "objective/input/match": the patient's measured tremor; the studies scale the objective's
  /// input to it (scale_input_to_patient() of studies/patient_input.hpp) and record the scale.
  std::optional<PatientTremor> patient_tremor;
  std::optional<InputScaling> input_scaling;
  /// "report_amplitude": tremor amplitudes in reports as peaks (the default) or RMS values.
  AmplitudeStatistic report_statistic = AmplitudeStatistic::peak;
  /// objective.input.measurement: a patient's measured tremor, whose fitted input replaces the
  /// objective's input amplitudes before a run (apply_measured_input() of the studies).
  std::optional<TremorMeasurement> measurement;
  ConstraintSpec constraints;
  Design design;                      ///< "interventions": the design `evaluate` assesses
  SweepSpec sweep;
  std::optional<SearchSpec> search;   ///< "candidates" and "search", for `optimise`
  std::vector<double> report_frequencies_hz;  ///< the band shown in reports
  /// "population": virtual subjects the ranking is also judged over (`optimise` only).
  std::optional<PopulationProblem> population;
  /// Every file read: the problem, its model and the posture models (a results folder must not
  /// hold any of them, or replacing it would delete them).
  std::vector<std::string> input_files;
};

/// The files a run must not overwrite: input_files, or the problem and its model when the reader
/// did not list them.
std::vector<std::string> files_read(const InterventionProblem& problem);

/// What the placement search needs from a problem with candidates: its models (the postures, or
/// the model alone), objective, constraints and search settings. The models are pointers into
/// `problem`, which must outlive the result. Throws std::invalid_argument without candidates.
SearchInputs search_inputs(const InterventionProblem& problem);

}  // namespace tremor
