#include "tremor/optimise/placement_search.hpp"

#include "tremor/model/defaults.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace tremor {

std::string Placement::label(const SearchSpec& spec) const {
  std::string out;
  for (const auto& d : devices) {
    std::string places;
    for (const auto& p : d.places) places += (places.empty() ? "" : ",") + p;
    out += (out.empty() ? "" : " + ") + spec.candidates[d.candidate].name + "@" + places;
  }
  return out;
}

namespace {

// All subsets of {0..n-1} of size 1..k, in lexicographic order by size then members.
std::vector<std::vector<std::size_t>> subsets(std::size_t n, std::size_t k) {
  std::vector<std::vector<std::size_t>> out;
  std::vector<std::size_t> current;
  std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t start, std::size_t size) {
    if (current.size() == size) {
      out.push_back(current);
      return;
    }
    for (std::size_t i = start; i < n; ++i) {
      current.push_back(i);
      rec(i + 1, size);
      current.pop_back();
    }
  };
  for (std::size_t size = 1; size <= std::min(n, k); ++size) rec(0, size);
  return out;
}

}  // namespace

std::vector<Placement> enumerate_placements(const SearchSpec& spec) {
  if (!(placement_count(spec) <= defaults::max_placements))
    throw std::invalid_argument("enumerate_placements: " + std::to_string(placement_count(spec)) + " placements, beyond the limit");
  // Options per candidate: its place sets.
  std::vector<std::vector<std::vector<std::string>>> options;
  for (const auto& c : spec.candidates) {
    std::vector<std::vector<std::string>> o;
    const std::size_t k = c.kind == InterventionKind::muscle_gain ? static_cast<std::size_t>(c.max_places) : 1;
    for (const auto& s : subsets(c.places.size(), k)) {
      std::vector<std::string> places;
      for (auto i : s) places.push_back(c.places[i]);
      o.push_back(places);
    }
    options.push_back(o);
  }
  std::vector<Placement> out;
  for (const auto& chosen : subsets(spec.candidates.size(), static_cast<std::size_t>(spec.max_devices))) {
    // Cartesian product of the chosen candidates' options.
    std::vector<std::size_t> idx(chosen.size(), 0);
    while (true) {
      Placement p;
      for (std::size_t d = 0; d < chosen.size(); ++d) p.devices.push_back({chosen[d], options[chosen[d]][idx[d]]});
      out.push_back(p);
      std::size_t d = chosen.size();
      while (d > 0) {
        --d;
        if (++idx[d] < options[chosen[d]].size()) break;
        idx[d] = 0;
        if (d == 0) { d = chosen.size() + 1; break; }
      }
      if (d == chosen.size() + 1) break;
    }
  }
  return out;
}

Design design_of(const SearchSpec& spec, const Placement& placement) {
  Design design;
  for (const auto& d : placement.devices) {
    const Candidate& c = spec.candidates[d.candidate];
    for (const auto& place : d.places) {
      Intervention iv;
      iv.kind = c.kind;
      iv.where = place;
      iv.radius_of_gyration_m = c.radius_of_gyration_m;
      iv.inertia_per_kg_m2 = c.inertia_per_kg_m2;
      if (!c.sites.empty()) {
        const auto at = std::find(c.places.begin(), c.places.end(), place);
        iv.site = c.sites[static_cast<std::size_t>(at - c.places.begin())];
      }
      iv.variables = c.variables;
      for (auto& v : iv.variables) v.value = v.lower;
      design.interventions.push_back(iv);
    }
  }
  return design;
}

PostureSetEvaluator::PostureSetEvaluator(const std::vector<const LimbModel*>& models, const Design& design,
                                         const TremorObjectiveSpec& objective, const ConstraintSpec& constraints, bool worst_case,
                                         const std::vector<LocusCrossing>& reflex_crossings)
    : worst_(worst_case) {
  if (models.empty()) throw std::invalid_argument("no model to evaluate");
  if (!reflex_crossings.empty() && reflex_crossings.size() != models.size())
    throw std::invalid_argument("one reflex crossing per model");
  for (std::size_t k = 0; k < models.size(); ++k) {
    const LimbModel* m = models[k];
    evaluators_.emplace_back(DesignMap(*m, design), objective, constraints,
                             reflex_crossings.empty() ? std::nullopt : std::optional<LocusCrossing>(reflex_crossings[k]));
    constraint_count_ += evaluators_.back().constraint_count();
  }
  lower_ = design.lower_bounds();
  upper_ = design.upper_bounds();
}

double PostureSetEvaluator::objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  if (evaluators_.size() == 1) return evaluators_.front().objective(x, gradient);
  double total = 0, worst = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd g, sum_g = Eigen::VectorXd::Zero(x.size()), worst_g;
  for (const auto& ev : evaluators_) {
    const double v = ev.objective(x, gradient ? &g : nullptr);
    total += v;
    if (gradient) sum_g += g;
    if (v > worst) {
      worst = v;
      if (gradient) worst_g = g;
    }
  }
  const auto count = static_cast<double>(evaluators_.size());
  if (gradient) *gradient = worst_ ? worst_g : Eigen::VectorXd(sum_g / count);
  return worst_ ? worst : total / count;
}

void PostureSetEvaluator::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian) const {
  values.resize(constraint_count_);
  if (jacobian) jacobian->resize(constraint_count_, x.size());
  Eigen::Index row = 0;
  Eigen::MatrixXd block;
  for (const auto& ev : evaluators_) {
    const Eigen::Index k = ev.constraint_count();
    ev.constraints(x, values.segment(row, k), jacobian ? &block : nullptr);
    if (jacobian) jacobian->middleRows(row, k) = block;
    row += k;
  }
}

std::vector<std::string> PostureSetEvaluator::constraint_names() const {
  std::vector<std::string> out;
  for (const auto& ev : evaluators_)
    for (const auto& n : ev.constraint_names()) out.push_back(evaluators_.size() > 1 ? ev.map().base().name + ": " + n : n);
  return out;
}

OptimisationProblem PostureSetEvaluator::problem(const Eigen::VectorXd& start) const {
  OptimisationProblem p;
  p.lower = lower_;
  p.upper = upper_;
  p.start = start;
  p.objective = [this](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return objective(x, g); };
  p.constraint_count = constraint_count_;
  if (constraint_count_ > 0)
    p.constraints = [this](const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* j) { constraints(x, c, j); };
  return p;
}

namespace {

std::string format_significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  return buf;
}

Eigen::VectorXd mean_output_tremor(const std::vector<const LimbModel*>& models, const std::vector<DesignEvaluator>& evs,
                                   const Eigen::VectorXd& x) {
  Eigen::VectorXd sum;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Eigen::MatrixXd t = tremor_per_output(evs[i].map(), x, evs[i].spec(), evs[i].spec().frequencies_hz);
    const Eigen::VectorXd mean = t.rowwise().mean();
    sum = sum.size() ? Eigen::VectorXd(sum + mean) : mean;
  }
  return sum / static_cast<double>(models.size());
}

/// The amounts of `design` at `fraction` of the way from its lower toward its upper bounds, pulled
/// back toward the lower bounds (halving the fraction) until the constraints hold; nullopt when
/// no such point is found (the lower bounds themselves infeasible, say).
std::optional<Eigen::VectorXd> feasible_probe(const PostureSetEvaluator& ev, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                              double fraction, double tolerance) {
  Eigen::VectorXd c;
  for (int halving = 0; halving < 40; ++halving, fraction /= 2) {
    const Eigen::VectorXd probe = lower + fraction * (upper - lower);
    if (ev.constraint_count() == 0) return probe;
    ev.constraints(probe, c, nullptr);
    if (within_tolerance(c, tolerance)) return probe;
  }
  return std::nullopt;
}

/// Harmful: no feasible amount lowers the objective. The optimiser's own feasible optimum is no
/// better than no intervention, and every feasible probe (10%, 50% and 100% of the range, each
/// pulled back into the feasible set) raises the objective; an infeasible result is not judged.
void assess_harm(const PostureSetEvaluator& ev, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double baseline,
                 double tolerance, PlacementResult& r) {
  double worst_increase = 0;
  bool all_worse = true;
  int probes = 0;
  for (double fraction : {0.1, 0.5, 1.0}) {
    const std::optional<Eigen::VectorXd> probe = feasible_probe(ev, lower, upper, fraction, tolerance);
    if (!probe) continue;
    ++probes;
    const double v = ev.objective(*probe);
    worst_increase = std::max(worst_increase, 100.0 * (v / baseline - 1.0));
    all_worse = all_worse && v > baseline * (1 + 1e-9);
  }
  r.worst_increase_percent = worst_increase;
  r.harmful = r.ranked() && probes > 0 && all_worse && r.reduction_percent <= 1e-6;
}

}  // namespace

PlacementResult optimise_placement(const SearchInputs& in, const Placement& placement, std::size_t index, double baseline) {
  PlacementResult r;
  r.placement = placement;
  r.label = placement.label(in.search);
  r.design = design_of(in.search, placement);
  const PostureSetEvaluator ev(in.models, r.design, in.objective, in.constraints, in.worst_case, in.reflex_crossings);
  const Eigen::VectorXd lower = r.design.lower_bounds(), upper = r.design.upper_bounds();
  const Eigen::Index n = lower.size();
  // Deterministic starts: the lower bounds (no intervention), then uniform draws seeded by the
  // problem's seed and the placement's index, so threads do not change the answer.
  std::mt19937_64 rng(in.search.seed * 1000003ULL + index);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // One feasibility rule, the problem's: a start counts when its constraints are within the
  // tolerance, and the optimiser is given that same tolerance.
  const double tolerance = in.constraints.tolerance;
  auto acceptable = [&](const OptimiserResult& o) {
    return usable(o.status) && std::isfinite(o.objective) && (ev.constraint_count() == 0 || o.max_constraint <= tolerance);
  };
  bool have = false;
  for (int s = 0; s < in.search.multistart; ++s) {
    Eigen::VectorXd start = lower;
    if (s > 0)
      for (Eigen::Index j = 0; j < n; ++j) start(j) = lower(j) + unit(rng) * (upper(j) - lower(j));
    OptimiserSpec optimiser = in.search.optimiser;
    optimiser.seed = in.search.seed * 1000003ULL + index * 1009ULL + static_cast<std::uint64_t>(s);
    optimiser.constraint_tolerance = tolerance;
    const OptimiserResult o = minimise(ev.problem(start), optimiser);
    r.evaluations += o.evaluations;
    ++r.starts;
    const bool best_ok = have && acceptable(r.optimiser);
    if (!have || (acceptable(o) && (!best_ok || o.objective < r.optimiser.objective))) {
      r.optimiser = o;
      have = true;
    }
  }
  // Snap amounts within round-off of a bound onto it (1e-9 of the range), so a report says 0, not 8e-16.
  Eigen::VectorXd x = r.optimiser.x;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tol = 1e-9 * (upper(k) - lower(k));
    if (x(k) - lower(k) < tol) x(k) = lower(k);
    if (upper(k) - x(k) < tol) x(k) = upper(k);
  }
  if (x != r.optimiser.x) {
    r.optimiser.x = x;
    r.optimiser.objective = ev.objective(x);
  }
  std::size_t j = 0;
  for (auto& iv : r.design.interventions)
    for (auto& v : iv.variables) v.value = x(static_cast<Eigen::Index>(j++));
  r.objective = r.optimiser.objective;
  r.reduction_percent = 100.0 * (1.0 - r.objective / baseline);
  r.output_tremor = mean_output_tremor(in.models, ev.evaluators(), x);
  r.constraint_margin = std::numeric_limits<double>::infinity();
  r.feasible = true;
  if (ev.constraint_count() > 0) {
    Eigen::VectorXd c;
    ev.constraints(x, c, nullptr);
    Eigen::Index worst = 0;
    r.constraint_margin = -c.maxCoeff(&worst);
    r.tightest_constraint = ev.constraint_names()[static_cast<std::size_t>(worst)];
    r.feasible = within_tolerance(c, tolerance);
  }
  const DesignMap& map = ev.evaluators().front().map();
  r.added_mass_kg = map.added_mass_kg(x);
  r.weakness_n = map.weakness_n(x);
  assess_harm(ev, lower, upper, baseline, tolerance, r);
  return r;
}

SearchResult search_placements(const SearchInputs& inputs, const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  // A reflex-margin constraint follows each model's first locus crossing: found once here, not
  // once per placement.
  SearchInputs in = inputs;
  if (in.constraints.min_reflex_margin && in.reflex_crossings.empty())
    for (const LimbModel* m : in.models) {
      const SpindleMargin margin = spindle_margin(*m, false);
      if (!std::isfinite(margin.margin) || margin.crossings.empty())
        throw std::invalid_argument("a reflex-margin constraint on a loop whose loci never cross the negative real axis");
      in.reflex_crossings.push_back(margin.crossings.front());
    }
  SearchResult out;
  const std::vector<Placement> placements = enumerate_placements(in.search);
  {
    const Design none;
    const PostureSetEvaluator base(in.models, none, in.objective, {}, in.worst_case);
    out.baseline_objective = base.objective(Eigen::VectorXd());
    out.baseline_output_tremor = mean_output_tremor(in.models, base.evaluators(), Eigen::VectorXd());
    out.output_names = base.evaluators().front().spec().output_names;
  }
  std::vector<PlacementResult> results(placements.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  // A failure, or an exception from `progress` (a caller cancelling the search), stops every
  // worker after the placement it is optimising; the first exception is rethrown.
  std::atomic<bool> stop{false};
  auto fail = [&]() {
    std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failure) failure = std::current_exception();
    stop = true;
  };
  auto worker = [&]() {
    while (!stop) {
      const std::size_t i = next.fetch_add(1);
      if (i >= placements.size()) return;
      try {
        results[i] = optimise_placement(in, placements[i], i, out.baseline_objective);
      } catch (...) {
        fail();
      }
      const std::size_t d = ++done;
      if (progress && !stop) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        try {
          progress(d, placements.size());
        } catch (...) {
          fail();
        }
      }
    }
  };
  const int threads = std::max(1, std::min<int>(in.search.threads, static_cast<int>(placements.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  for (auto& r : results) {
    r.output_reduction_percent = 100.0 * (1.0 - r.output_tremor.array() / out.baseline_output_tremor.array());
    out.evaluations += r.evaluations;
  }
  // Best first: feasible placements by objective, then the rest. Objectives equal to 10 significant digits (a third muscle at dose 0, say) rank the
  // placement with fewer non-zero amounts first; then the enumeration order (stable).
  // Placements that are not ranked (infeasible, or the optimiser failed) come after all that are.
  auto key = [](const PlacementResult& p) {
    const double rounded = !std::isfinite(p.objective) ? std::numeric_limits<double>::infinity() : p.objective == 0 ? 0.0 : std::stod(format_significant(p.objective, 10));
    long active = 0;
    for (const auto& iv : p.design.interventions)
      for (const auto& v : iv.variables) active += v.value != v.lower;
    return std::make_tuple(!p.ranked(), rounded, active);
  };
  std::stable_sort(results.begin(), results.end(), [&](const PlacementResult& a, const PlacementResult& b) { return key(a) < key(b); });
  out.placements = std::move(results);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tremor
