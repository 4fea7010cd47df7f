#include "tremor/studies/sweep_study.hpp"

#include "tremor/studies/closed_loop.hpp"

#include "tremor/model/defaults.hpp"
#include "tremor/response/frequency_response.hpp"

#include <algorithm>
#include <stdexcept>

namespace tremor {

namespace {

// The DOF's own diagonal value of the matrix a joint-impedance kind adds to.
double own_diagonal_of(const LimbModel& model, const std::string& kind, Eigen::Index dof) {
  if (kind == "inertia") return model.inertia(dof, dof);
  if (kind == "damping") return model.damping(dof, dof);
  if (kind == "stiffness") return model.stiffness(dof, dof);
  throw std::logic_error("sweep: no own diagonal for kind '" + kind + "'");
}

}  // namespace

SweepResult run_sweep(const LimbModel& model, const TremorObjectiveSpec& objective, const SweepSpec& spec) {
  SweepResult r;
  r.dofs = model.dof_names;
  r.scales = spec.scales;
  r.frequencies_hz = spec.frequencies_hz.empty() ? frequency_grid(defaults::tremor_band_low_hz, defaults::tremor_band_high_hz, defaults::coarse_band_step_hz) : spec.frequencies_hz;
  const TremorObjectiveSpec obj = resolve(objective, model);
  const TremorObjectiveSpec per_dof = tremor_at_every_dof(obj, model);  // whatever the objective's outputs
  r.baseline_tremor = tremor_per_output(model, per_dof, r.frequencies_hz);
  const Design empty;
  const DesignEvaluator base_eval(DesignMap(model, empty), obj);
  r.baseline_objective = base_eval.objective(Eigen::VectorXd());
  r.kinds = {"inertia", "damping", "stiffness"};
  const bool hand = spec.include_hand_mass && model.hand_jacobian.has_value();
  if (hand) r.kinds.push_back("hand_mass");
  const auto nf = static_cast<Eigen::Index>(r.frequencies_hz.size());
  for (std::size_t kind = 0; kind < r.kinds.size(); ++kind) {
    const bool is_mass = r.kinds[kind] == "hand_mass";
    std::vector<std::string> where = is_mass ? std::vector<std::string>{"hand"} : model.dof_names;
    std::vector<std::vector<double>> amounts_k;
    std::vector<std::vector<std::vector<std::vector<double>>>> ratio_k;
    std::vector<std::vector<double>> obj_k;
    for (std::size_t w = 0; w < where.size(); ++w) {
      Intervention iv;
      if (is_mass) {
        iv.kind = InterventionKind::point_mass;
        iv.where = "hand";
        iv.radius_of_gyration_m = spec.radius_of_gyration_m;
        iv.variables.push_back({"mass", "kg", 0.0, 1e300, 0.0});
      } else {
        iv.kind = InterventionKind::joint_impedance;
        iv.where = where[w];
        iv.variables.push_back({r.kinds[kind], "", 0.0, 1e300, 0.0});
      }
      Design design;
      design.interventions = {iv};
      const DesignMap map(model, design);
      const DesignEvaluator ev(map, obj);
      const auto i = static_cast<Eigen::Index>(w);
      const double own = is_mass ? spec.reference_mass_kg : own_diagonal_of(model, r.kinds[kind], i);
      std::vector<double> amounts_w;
      std::vector<std::vector<std::vector<double>>> ratio_w;
      std::vector<double> obj_w;
      for (double s : spec.scales) {
        Eigen::VectorXd x(1);
        x << s * own;
        amounts_w.push_back(x(0));
        const LimbModel modified = map.apply_checked(x);
        // In closed loop a cell whose change destabilises the loop stops the sweep, with the reason.
        refuse_unstable_loop(modified, "sweep: " + r.kinds[kind] + " at " + where[w] + ", scale " + std::to_string(s).substr(0, 5));
        const Eigen::MatrixXd t = tremor_per_output(modified, per_dof, r.frequencies_hz);
        std::vector<std::vector<double>> per_f;
        for (Eigen::Index f = 0; f < nf; ++f) {
          std::vector<double> per_d;
          for (Eigen::Index d = 0; d < model.dof_count(); ++d) per_d.push_back(t(d, f) / r.baseline_tremor(d, f));
          per_f.push_back(std::move(per_d));
        }
        ratio_w.push_back(std::move(per_f));
        obj_w.push_back(ev.objective(x) / r.baseline_objective);
      }
      amounts_k.push_back(std::move(amounts_w));
      ratio_k.push_back(std::move(ratio_w));
      obj_k.push_back(std::move(obj_w));
    }
    r.where.push_back(where);
    r.amounts.push_back(std::move(amounts_k));
    r.tremor_ratio.push_back(std::move(ratio_k));
    r.objective_ratio.push_back(std::move(obj_k));
  }
  return r;
}

SweepSummary summarise_sweep(const SweepResult& s, const TremorObjectiveSpec& objective) {
  SweepSummary out;
  const auto n = static_cast<Eigen::Index>(s.dofs.size());
  out.weighted_dof_weights = !objective.hand_output && objective.output_weights.size() == n ? objective.output_weights
                                                                                             : defaults::distal_dof_weights(s.dofs);
  for (Eigen::Index i = 0; i < n; ++i)
    if (out.weighted_dof_weights(i) != 0) out.weighted_dofs.push_back(s.dofs[static_cast<std::size_t>(i)]);
  const std::size_t nf = s.frequencies_hz.size();
  const Eigen::MatrixXd& base = s.baseline_tremor;
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    std::vector<std::vector<std::vector<double>>> wk, bk;
    for (std::size_t w = 0; w < s.where[k].size(); ++w) {
      std::vector<std::vector<double>> ww, bw;
      for (std::size_t sc = 0; sc < s.scales.size(); ++sc) {
        const auto& ratio = s.tremor_ratio[k][w][sc];
        std::vector<double> per_f(nf), per_d(static_cast<std::size_t>(n));
        // Weighted over the DOF at each frequency, and band-mean at each DOF: both ratios of
        // baseline-weighted sums, so that a DOF with little tremor cannot dominate.
        for (std::size_t f = 0; f < nf; ++f) {
          double num = 0, den = 0;
          for (Eigen::Index d = 0; d < n; ++d) {
            const double b = base(d, static_cast<Eigen::Index>(f));
            num += out.weighted_dof_weights(d) * ratio[f][static_cast<std::size_t>(d)] * b;
            den += out.weighted_dof_weights(d) * b;
          }
          per_f[f] = num / den;
        }
        for (Eigen::Index d = 0; d < n; ++d) {
          double num = 0, den = 0;
          for (std::size_t f = 0; f < nf; ++f) {
            const double b = base(d, static_cast<Eigen::Index>(f));
            num += ratio[f][static_cast<std::size_t>(d)] * b;
            den += b;
          }
          per_d[static_cast<std::size_t>(d)] = num / den;
        }
        ww.push_back(std::move(per_f));
        bw.push_back(std::move(per_d));
      }
      wk.push_back(std::move(ww));
      bk.push_back(std::move(bw));
    }
    out.weighted_ratio.push_back(std::move(wk));
    out.band_ratio.push_back(std::move(bk));
  }
  return out;
}

std::vector<SweepCell> extreme_cells(const SweepResult& s, const SweepSummary& sum, bool increases) {
  std::vector<SweepCell> out;
  for (std::size_t k = 0; k < s.kinds.size(); ++k)
    for (std::size_t w = 0; w < s.where[k].size(); ++w)
      for (std::size_t sc = 0; sc < s.scales.size(); ++sc) {
        const auto& v = sum.weighted_ratio[k][w][sc];
        if (v.empty()) continue;
        const auto it = increases ? std::max_element(v.begin(), v.end()) : std::min_element(v.begin(), v.end());
        if (increases ? *it > 1 + sweep_ratio_tolerance : *it < 1 - sweep_ratio_tolerance)
          out.push_back({k, w, sc, static_cast<std::size_t>(it - v.begin()), s.objective_ratio[k][w][sc], *it});
      }
  std::sort(out.begin(), out.end(), [&](const SweepCell& a, const SweepCell& b) {
    return increases ? a.weighted_ratio > b.weighted_ratio : a.weighted_ratio < b.weighted_ratio;
  });
  return out;
}

namespace {

std::vector<SweepPrinciple> sweep_principles(const SweepResult& s, const std::vector<SweepCell>& up, const std::vector<SweepCell>& down) {
  std::vector<SweepPrinciple> out;
  const std::vector<std::pair<int, std::vector<std::string>>> groups{{5, {"inertia", "hand_mass"}}, {6, {"stiffness", "damping"}}};
  for (const auto& [id, kinds] : groups) {
    SweepPrinciple p;
    p.check.id = id;
    for (const auto& kind : kinds) {
      const auto k = static_cast<std::size_t>(std::find(s.kinds.begin(), s.kinds.end(), kind) - s.kinds.begin());
      if (k == s.kinds.size()) continue;
      auto of_kind = [&](const SweepCell& c) { return c.kind == k; };
      SweepKindEvidence e;
      e.kind = kind;
      e.cells = s.where[k].size() * s.scales.size();
      e.raising = static_cast<std::size_t>(std::count_if(up.begin(), up.end(), of_kind));
      e.lowering = static_cast<std::size_t>(std::count_if(down.begin(), down.end(), of_kind));
      const auto u = std::find_if(up.begin(), up.end(), of_kind);
      const auto d = std::find_if(down.begin(), down.end(), of_kind);
      if (u != up.end()) e.most_raising = *u;
      if (d != down.end()) e.most_lowering = *d;
      if (e.most_raising && e.most_lowering) p.check.holds = true;
      p.kinds.push_back(std::move(e));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

SweepStudy study_of_sweep(SweepResult sweep, const InterventionProblem& problem) {
  SweepStudy st;
  st.sweep = std::move(sweep);
  const SweepResult& s = st.sweep;
  st.summary = summarise_sweep(s, problem.objective);
  st.increases = extreme_cells(s, st.summary, true);
  st.decreases = extreme_cells(s, st.summary, false);
  st.principles = sweep_principles(s, st.increases, st.decreases);
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    std::vector<double> own;
    for (std::size_t w = 0; w < s.where[k].size(); ++w)
      own.push_back(s.kinds[k] == "hand_mass" ? problem.sweep.reference_mass_kg
                                              : own_diagonal_of(problem.model, s.kinds[k], problem.model.dof_index(s.where[k][w])));
    st.own_diagonal.push_back(std::move(own));
  }
  return st;
}

SweepStudy run_sweep_study(const InterventionProblem& problem) {
  InterventionProblem p = problem;
  const LoopSetting loop = close_loop(p);
  SweepStudy st = study_of_sweep(run_sweep(p.model, p.objective, p.sweep), p);
  st.loop = loop;
  return st;
}

SweepSize sweep_size(const InterventionProblem& problem) {
  SweepSize z;
  z.dofs = static_cast<double>(problem.model.dof_count());
  z.additions = 3.0 * z.dofs + (problem.sweep.include_hand_mass && problem.model.hand_jacobian ? 1.0 : 0.0);
  z.scales = static_cast<double>(problem.sweep.scales.size());
  z.frequencies = problem.sweep.frequencies_hz.empty()
                      ? defaults::grid_point_count(defaults::tremor_band_low_hz, defaults::tremor_band_high_hz, defaults::coarse_band_step_hz)
                      : static_cast<double>(problem.sweep.frequencies_hz.size());
  return z;
}

bool SweepSize::too_large() const { return ratios() > defaults::max_sweep_ratios; }

std::string SweepSize::expected() const {
  return "a sweep of at most " + defaults::count_text(defaults::max_sweep_ratios) + " tremor ratios (additions x scales x frequencies x DOF)";
}

std::string SweepSize::found() const {
  return defaults::count_text(ratios()) + " (" + defaults::count_text(additions) + " x " + defaults::count_text(scales) + " x " +
         defaults::count_text(frequencies) + " x " + defaults::count_text(dofs) + ")";
}

}  // namespace tremor
