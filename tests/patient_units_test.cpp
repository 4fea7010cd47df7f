// Tremor in a person's units: the input scaled to a patient's measured tremor (hand displacement,
// hand acceleration, a DOF's angle; peak or RMS; one frequency or a spectrum), checked against
// the model's own response, and the ranking unchanged by the scale (the model is linear).
#include "test_support.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/studies/patient_input.hpp"
#include "tremor/studies/ranking_study.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace tremor;

namespace {

InterventionProblem units_default_problem() { return load_intervention_problem(test::source_path("problems/default.json")); }

/// The hand's and WFE's tremor (mm; rad) at f of the problem's model with its current input.
double units_hand_mm(const InterventionProblem& p, double f) {
  return tremor_per_output(p.model, tremor_at_hand(p.objective, p.model), {f})(0, 0);
}
double units_wfe_rad(const InterventionProblem& p, double f) {
  return tremor_per_output(p.model, tremor_at_every_dof(p.objective, p.model), {f})(p.model.dof_index("WFE"), 0);
}

}  // namespace

TEST_CASE("patient units: the default problem's input is scaled so that the hand trembles 10 mm peak at 6 Hz", "[units]") {
  InterventionProblem p = units_default_problem();
  REQUIRE(p.patient_tremor);
  CHECK(p.patient_tremor->quantity == TremorQuantity::hand_displacement);
  const double unit_hand = units_hand_mm(p, 6.0);  // the uniform 1 a.u. input: 100 %MVC in every muscle
  CHECK(unit_hand > 100.0);                        // the unscaled model: far beyond any tremor
  scale_input_to_patient(p);
  REQUIRE(p.input_scaling);
  CHECK(p.input_scaling->scale == Approx(10.0 / unit_hand).epsilon(1e-12));
  CHECK(units_hand_mm(p, 6.0) == Approx(10.0).epsilon(1e-12));
  CHECK(p.input_scaling->model_amplitudes.at(0) == Approx(10.0).epsilon(1e-12));
  CHECK(p.input_scaling->misfit_percent == Approx(0.0).margin(1e-12));
  // Uniform still, a few %MVC per muscle.
  CHECK((p.objective.input_amplitude.array() == p.objective.input_amplitude(0)).all());
  CHECK(100 * p.objective.input_amplitude(0) > 1.0);
  CHECK(100 * p.objective.input_amplitude(0) < 10.0);
}

TEST_CASE("patient units: a DOF's RMS angle, the hand's acceleration and a spectrum match by their closed forms", "[units]") {
  const InterventionProblem base = units_default_problem();
  const double f = 6.0, w = 2 * std::numbers::pi * f;
  SECTION("WFE at 1.5 degrees RMS: the peak in rad is 1.5 sqrt(2) pi / 180") {
    InterventionProblem p = base;
    p.patient_tremor = PatientTremor{TremorQuantity::dof_angle, "WFE", {f}, {1.5}, AmplitudeStatistic::rms, ""};
    scale_input_to_patient(p);
    CHECK(units_wfe_rad(p, f) == Approx(1.5 * std::sqrt(2.0) * std::numbers::pi / 180).epsilon(1e-12));
  }
  SECTION("the hand at 2 m/s^2 peak: its displacement is 2000 / w^2 mm") {
    InterventionProblem p = base;
    p.patient_tremor = PatientTremor{TremorQuantity::hand_acceleration, "", {f}, {2.0}, AmplitudeStatistic::peak, ""};
    scale_input_to_patient(p);
    CHECK(units_hand_mm(p, f) == Approx(2000.0 / (w * w)).epsilon(1e-12));
  }
  SECTION("a spectrum proportional to the model's is matched exactly; a perturbed one by least squares") {
    const std::vector<double> fs{5.0, 6.0, 7.0};
    std::vector<double> t;  // the model's hand tremor at unit scale
    for (double hz : fs) t.push_back(units_hand_mm(base, hz));
    InterventionProblem exact = base;
    exact.patient_tremor = PatientTremor{TremorQuantity::hand_displacement, "", fs, {0.02 * t[0], 0.02 * t[1], 0.02 * t[2]},
                                         AmplitudeStatistic::peak, ""};
    scale_input_to_patient(exact);
    CHECK(exact.input_scaling->scale == Approx(0.02).epsilon(1e-12));
    CHECK(exact.input_scaling->misfit_percent == Approx(0.0).margin(1e-9));
    InterventionProblem noisy = base;
    const std::vector<double> m{0.02 * t[0] * 1.1, 0.02 * t[1], 0.02 * t[2] * 0.8};
    noisy.patient_tremor = PatientTremor{TremorQuantity::hand_displacement, "", fs, m, AmplitudeStatistic::peak, ""};
    scale_input_to_patient(noisy);
    double mt = 0, tt = 0;
    for (std::size_t i = 0; i < 3; ++i) mt += m[i] * t[i], tt += t[i] * t[i];
    CHECK(noisy.input_scaling->scale == Approx(mt / tt).epsilon(1e-12));
    CHECK(noisy.input_scaling->misfit_percent > 1.0);
  }
}

TEST_CASE("patient units: the scale changes no reduction and no rank (the model is linear)", "[units]") {
  InterventionProblem unit = units_default_problem();
  // A smaller copy of the default question: the orthosis at each DOF and the utensil, one start.
  unit.search->candidates.resize(2);
  unit.search->multistart = 1;
  InterventionProblem scaled = unit;
  unit.patient_tremor.reset();
  scale_input_to_patient(scaled);
  const double s = scaled.input_scaling->scale;
  REQUIRE(s < 0.1);
  const RankingStudy a = run_ranking_study(unit), b = run_ranking_study(scaled);
  CHECK(b.search.baseline_objective == Approx(s * a.search.baseline_objective).epsilon(1e-12));
  REQUIRE(a.search.placements.size() == 8);
  REQUIRE(b.search.placements.size() == a.search.placements.size());
  for (std::size_t k = 0; k < a.search.placements.size(); ++k) {
    const PlacementResult &pa = a.search.placements[k], &pb = b.search.placements[k];
    INFO(pa.label);
    CHECK(pb.label == pa.label);
    CHECK(pb.reduction_percent == Approx(pa.reduction_percent).margin(1e-5));
    CHECK(pb.objective == Approx(s * pa.objective).epsilon(1e-6));
  }
}
