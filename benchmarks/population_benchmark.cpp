// The population stage of `tremor optimise problems/population_default.json` (1,000 virtual
// subjects): the time of one subject-evaluation (a subject's objective at 6 Hz with its gradient,
// for the placement of the default answer, an orthosis at WRUD), the robust objective over all
// subjects, and the whole population ranking (the nominal search, then every ranked placement
// judged over the subjects, the best re-optimised) on 1 and 2 threads.
#include "tremor/io/intervention_problem.hpp"
#include "tremor/model/population.hpp"
#include "tremor/optimise/population_objective.hpp"
#include "tremor/studies/ranking_study.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

const tremor::InterventionProblem& population_problem() {
  static const tremor::InterventionProblem p =
      tremor::load_intervention_problem(std::string(TREMOR_SOURCE_DIR) + "/problems/population_default.json");
  return p;
}

struct Subjects {
  tremor::PopulationSample sample;
  std::vector<const tremor::LimbModel*> models;
  std::vector<tremor::TremorObjectiveSpec> specs;
  Eigen::VectorXd baselines;
};

const Subjects& subjects() {
  static const Subjects s = [] {
    const auto& p = population_problem();
    Subjects out;
    std::vector<const tremor::LimbModel*> postures;
    for (const auto& nm : p.population->postures) postures.push_back(&nm.model);
    out.sample = tremor::sample_population(p.population->sample, postures);
    const tremor::TremorObjectiveSpec nominal = tremor::resolve(p.objective, p.model);
    out.baselines.resize(static_cast<Eigen::Index>(out.sample.subjects.size()));
    for (std::size_t k = 0; k < out.sample.subjects.size(); ++k) {
      out.models.push_back(&out.sample.subjects[k].model);
      tremor::TremorObjectiveSpec o = nominal;
      o.input_amplitude = nominal.input_amplitude.cwiseProduct(out.sample.subjects[k].parameters.input_scale);
      out.specs.push_back(o);
      out.baselines(static_cast<Eigen::Index>(k)) =
          tremor::DesignEvaluator(tremor::DesignMap(*out.models.back(), tremor::Design{}), o).objective(Eigen::VectorXd());
    }
    return out;
  }();
  return s;
}

tremor::Design wrud_orthosis() {
  const auto in = tremor::search_inputs(population_problem());
  tremor::Placement placement;
  placement.devices.push_back({0, {"WRUD"}});
  return tremor::design_of(in.search, placement);
}

void BM_subject_evaluation(benchmark::State& state) {
  const Subjects& s = subjects();
  const tremor::DesignEvaluator ev(tremor::DesignMap(*s.models[0], wrud_orthosis()), s.specs[0]);
  Eigen::VectorXd x(2), g;
  x << 0.05, 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev.objective(x, &g));
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["subject_evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_subject_evaluation);

void BM_robust_objective_1000_subjects(benchmark::State& state) {
  const Subjects& s = subjects();
  const tremor::PopulationEvaluator pe(s.models, s.specs, wrud_orthosis(), s.baselines, population_problem().population->robust);
  Eigen::VectorXd x(2), g;
  x << 0.05, 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pe.objective(x, &g));
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["subjects"] = static_cast<double>(pe.size());
}
BENCHMARK(BM_robust_objective_1000_subjects)->Unit(benchmark::kMillisecond);

// Drawing and validating the 1,000 subjects (serial: each subject's validation includes the
// impedance block's poles).
void BM_sample_population(benchmark::State& state) {
  const auto& p = population_problem();
  std::vector<const tremor::LimbModel*> postures;
  for (const auto& nm : p.population->postures) postures.push_back(&nm.model);
  for (auto _ : state) {
    const tremor::PopulationSample s = tremor::sample_population(p.population->sample, postures);
    benchmark::DoNotOptimize(s.subjects.data());
  }
}
BENCHMARK(BM_sample_population)->Unit(benchmark::kMillisecond);

void BM_population_ranking(benchmark::State& state) {
  tremor::InterventionProblem p = population_problem();
  p.search->threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const tremor::RankingStudy st = tremor::run_ranking_study(p);
    benchmark::DoNotOptimize(st.population->designs.data());
    state.counters["nominal_s"] = st.search.seconds;
    state.counters["population_s"] = st.population->seconds;
    state.counters["subject_evaluations"] = static_cast<double>(st.population->subject_evaluations);
    state.counters["us_per_subject_evaluation"] = 1e6 * st.population->seconds / static_cast<double>(st.population->subject_evaluations);
  }
}
BENCHMARK(BM_population_ranking)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
