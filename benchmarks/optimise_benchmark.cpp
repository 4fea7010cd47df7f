// Optimiser-layer throughput on the shipped default problem: objective-plus-gradient and
// constraint-plus-Jacobian evaluations per second for one placement, and the wall time of the
// whole placement search (what `tremor optimise problems/default.json` spends before writing).
#include "tremor/io/intervention_problem.hpp"
#include "tremor/optimise/placement_search.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

const tremor::InterventionProblem& default_problem() {
  static const tremor::InterventionProblem p =
      tremor::load_intervention_problem(std::string(TREMOR_SOURCE_DIR) + "/problems/default.json");
  return p;
}

tremor::SearchInputs inputs(int threads) {
  tremor::SearchInputs in = tremor::search_inputs(default_problem());
  in.search.threads = threads;
  return in;
}

// The placement of the default answer: an orthosis at WRUD (damping and stiffness).
tremor::PostureSetEvaluator wrud_orthosis() {
  const auto in = inputs(1);
  tremor::Placement placement;
  placement.devices.push_back({0, {"WRUD"}});
  return tremor::PostureSetEvaluator(in.models, tremor::design_of(in.search, placement), in.objective, in.constraints, false);
}

void BM_objective_and_gradient(benchmark::State& state) {
  const auto ev = wrud_orthosis();
  Eigen::VectorXd x(2), g;
  x << 0.05, 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev.objective(x, &g));
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_objective_and_gradient);

void BM_constraints_and_jacobian(benchmark::State& state) {
  const auto ev = wrud_orthosis();
  Eigen::VectorXd x(2), c;
  Eigen::MatrixXd j;
  x << 0.05, 1.0;
  for (auto _ : state) {
    ev.constraints(x, c, &j);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_constraints_and_jacobian);

void BM_default_problem_search(benchmark::State& state) {
  const auto in = inputs(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const tremor::SearchResult r = tremor::search_placements(in);
    benchmark::DoNotOptimize(r.placements.data());
    state.counters["placements"] = static_cast<double>(r.placements.size());
    state.counters["evaluations"] = static_cast<double>(r.evaluations);
  }
}
BENCHMARK(BM_default_problem_search)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
