#include "tremor/studies/population_study.hpp"

#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/optimiser.hpp"
#include "tremor/optimise/population_objective.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace tremor {

double population_quantile(Eigen::VectorXd v, double q) {
  if (v.size() == 0) throw std::invalid_argument("population_quantile: no values");
  std::sort(v.data(), v.data() + v.size());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<Eigen::Index>(std::floor(pos));
  const Eigen::Index hi = std::min<Eigen::Index>(lo + 1, v.size() - 1);
  return v(lo) + (pos - static_cast<double>(lo)) * (v(hi) - v(lo));
}

void population_metrics(PopulationDesign& d, double helped) {
  const Eigen::VectorXd& r = d.reduction_percent;
  const auto n = static_cast<double>(r.size());
  d.helped_fraction = static_cast<double>((r.array() >= helped).count()) / n;
  d.harmed_fraction = static_cast<double>((r.array() < 0).count()) / n;
  d.median_percent = population_quantile(r, 0.5);
  d.p10_percent = population_quantile(r, 0.1);
  d.p90_percent = population_quantile(r, 0.9);
  d.mean_percent = r.mean();
}

namespace {

/// Distal tremor (the objective's outputs, weighted) of each subject at each frequency: rows
/// subjects, columns frequencies.
Eigen::MatrixXd subject_spectra(const std::vector<const LimbModel*>& subjects, const std::vector<TremorObjectiveSpec>& specs,
                                const Design& design, const std::vector<double>& frequencies_hz, int threads) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(subjects.size()), static_cast<Eigen::Index>(frequencies_hz.size()));
  const Eigen::VectorXd x = design.values();
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    for (std::size_t s = next++; s < subjects.size(); s = next++) {
      try {
        const DesignMap map(*subjects[s], design);
        const Eigen::MatrixXd t = tremor_per_output(map, x, specs[s], frequencies_hz);
        out.row(static_cast<Eigen::Index>(s)) = specs[s].output_weights.transpose() * t;
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

void fan_quantiles(const Eigen::MatrixXd& spectra, Eigen::VectorXd& p10, Eigen::VectorXd& p50, Eigen::VectorXd& p90) {
  p10.resize(spectra.cols());
  p50.resize(spectra.cols());
  p90.resize(spectra.cols());
  for (Eigen::Index f = 0; f < spectra.cols(); ++f) {
    p10(f) = population_quantile(spectra.col(f), 0.1);
    p50(f) = population_quantile(spectra.col(f), 0.5);
    p90(f) = population_quantile(spectra.col(f), 0.9);
  }
}

}  // namespace

PopulationResult run_population_study(const InterventionProblem& problem, const SearchResult& nominal,
                                      std::optional<std::size_t> nominal_best) {
  if (!problem.population) throw std::invalid_argument("run_population_study: the problem has no population");
  const auto start = std::chrono::steady_clock::now();
  const PopulationProblem& pp = *problem.population;
  const SearchInputs inputs = search_inputs(problem);
  PopulationResult out;
  out.spec = pp;
  out.spec.postures.clear();

  // The subjects, once, for every candidate.
  std::vector<const LimbModel*> postures;
  if (pp.postures.empty()) {
    postures.push_back(&problem.model);
    out.posture_labels.push_back(problem.model.name);
  }
  for (const NamedModel& nm : pp.postures) {
    postures.push_back(&nm.model);
    out.posture_labels.push_back(nm.label);
  }
  PopulationSample sample = sample_population(pp.sample, postures);
  out.redraws = sample.redraws;
  out.redraw_reasons = sample.redraw_reasons;
  const TremorObjectiveSpec nominal_spec = resolve(problem.objective, problem.model);
  std::vector<const LimbModel*> models;
  std::vector<TremorObjectiveSpec> specs;
  for (const Subject& s : sample.subjects) {
    out.subjects.push_back(s.parameters);
    models.push_back(&s.model);
    TremorObjectiveSpec spec = nominal_spec;
    spec.input_amplitude = nominal_spec.input_amplitude.cwiseProduct(s.parameters.input_scale);
    specs.push_back(resolve(spec, s.model));
  }
  const auto n = static_cast<Eigen::Index>(models.size());
  out.baseline_objective.resize(n);
  for (Eigen::Index s = 0; s < n; ++s) {
    const DesignEvaluator ev(DesignMap(*models[static_cast<std::size_t>(s)], Design{}), specs[static_cast<std::size_t>(s)]);
    out.baseline_objective(s) = ev.objective(Eigen::VectorXd());
  }
  std::atomic<long> evaluations{n};

  // The ranked placements of the nominal search, in nominal order.
  std::vector<std::size_t> ranked;
  for (std::size_t k = 0; k < nominal.placements.size(); ++k)
    if (nominal.placements[k].ranked()) ranked.push_back(k);
  std::vector<PopulationDesign> designs(ranked.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto judge = [&](std::size_t i) {
    const PlacementResult& p = nominal.placements[ranked[i]];
    PopulationDesign& d = designs[i];
    d.placement = ranked[i];
    d.label = p.label;
    d.nominal_rank = static_cast<int>(i) + 1;
    d.design = p.design;
    const PopulationEvaluator pe(models, specs, p.design, out.baseline_objective, pp.robust);
    Eigen::VectorXd x = p.design.values();
    d.nominal_robust_objective = pe.objective(x);
    evaluations += n;
    d.robust_objective = d.nominal_robust_objective;
    // The constraints on the nominal model (or postures), as in the nominal search.
    const PostureSetEvaluator nominal_ev(inputs.models, p.design, inputs.objective, inputs.constraints, inputs.worst_case);
    if (d.nominal_rank <= pp.reoptimise) {
      OptimisationProblem op = nominal_ev.problem(x);
      op.objective = [&pe, &evaluations, n](const Eigen::VectorXd& y, Eigen::VectorXd* g) {
        evaluations += n;
        return pe.objective(y, g);
      };
      OptimiserSpec os = inputs.search.optimiser;
      os.max_evaluations = pp.max_evaluations;
      os.constraint_tolerance = inputs.constraints.tolerance;
      const OptimiserResult o = minimise(op, os);
      d.reoptimised = true;
      d.evaluations = o.evaluations;
      d.optimiser_status = to_string(o.status);
      const bool feasible = nominal_ev.constraint_count() == 0 || o.max_constraint <= inputs.constraints.tolerance;
      if (usable(o.status) && feasible && std::isfinite(o.objective) && o.objective < d.nominal_robust_objective) {
        x = o.x;
        d.moved = true;
        d.robust_objective = o.objective;
        std::size_t j = 0;
        for (auto& iv : d.design.interventions)
          for (auto& v : iv.variables) v.value = x(static_cast<Eigen::Index>(j++));
      }
    }
    if (nominal_ev.constraint_count() > 0) {
      Eigen::VectorXd c;
      nominal_ev.constraints(x, c, nullptr);
      d.feasible = within_tolerance(c, inputs.constraints.tolerance);
    }
    d.nominal_reduction_percent = 100.0 * (1.0 - nominal_ev.objective(x) / nominal.baseline_objective);
    d.reduction_percent = 100.0 * (1.0 - pe.ratios(x).array());
    evaluations += n;
    population_metrics(d, pp.helped_reduction_percent);
  };
  auto worker = [&]() {
    for (std::size_t i = next++; i < designs.size(); i = next++) {
      try {
        judge(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const int threads = std::max(1, inputs.search.threads);
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  // By robust objective to 10 significant digits (round-off must not reorder equal designs), then nominal rank.
  auto rounded = [](double v) {
    if (v == 0 || !std::isfinite(v)) return v;
    const double scale = std::pow(10.0, 9 - std::floor(std::log10(std::abs(v))));
    return std::round(v * scale) / scale;
  };
  std::stable_sort(designs.begin(), designs.end(), [&](const PopulationDesign& a, const PopulationDesign& b) {
    return rounded(a.robust_objective) < rounded(b.robust_objective);
  });
  out.designs = std::move(designs);
  if (nominal_best)
    for (std::size_t k = 0; k < out.designs.size(); ++k)
      if (out.designs[k].placement == *nominal_best) out.nominal_winner = k;

  // The fan: distal tremor across the report band over the subjects, without and with the best design.
  out.fan.frequencies_hz = problem.report_frequencies_hz;
  out.fan.hand = nominal_spec.hand_output;
  for (std::size_t k = 0; k < nominal_spec.output_names.size(); ++k)
    if (nominal_spec.output_weights(static_cast<Eigen::Index>(k)) != 0) out.fan.outputs.push_back(nominal_spec.output_names[k]);
  const Eigen::MatrixXd without = subject_spectra(models, specs, Design{}, out.fan.frequencies_hz, threads);
  fan_quantiles(without, out.fan.without_p10, out.fan.without_p50, out.fan.without_p90);
  const Design& best = out.designs.empty() ? Design{} : out.designs.front().design;
  const Eigen::MatrixXd with = out.designs.empty() ? without : subject_spectra(models, specs, best, out.fan.frequencies_hz, threads);
  fan_quantiles(with, out.fan.with_p10, out.fan.with_p50, out.fan.with_p90);
  out.subject_evaluations = evaluations;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tremor
