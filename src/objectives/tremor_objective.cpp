#include "tremor/objectives/tremor_objective.hpp"

#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tremor {

namespace {

Eigen::MatrixXd output_map_of(const LimbModel& model, const TremorObjectiveSpec& s) {
  if (s.hand_output) return 1000.0 * model.hand_jacobian->topRows(3);  // m -> mm
  return Eigen::MatrixXd::Identity(model.dof_count(), model.dof_count());
}

// Everything about one frequency that the objective and its gradient need.
struct FrequencyTerms {
  Eigen::MatrixXcd unit;    // F = Z^-1 M diag(g1): response per newton of peak force (n x m)
  Eigen::MatrixXcd g;       // G = F diag(C)
  Eigen::VectorXd tremor;   // T_r
  Eigen::MatrixXcd weight;  // W^Y (outputs x m): dJ = Re sum W^Y o dY
};

// The terms at frequency f; `ws` (bound to this model) keeps the factorisation of Z(w) for the
// adjoint. G1 = diag(C) diag(h) is applied in two steps, h (activation_dynamics) first: the
// gradient in C needs F = Z^-1 M diag(h), which G / C would not give where C_k = 0.
void evaluate_frequency(const LimbModel& model, const TremorObjectiveSpec& s, const Eigen::MatrixXd& p, double f, bool weights,
                        ResponseWorkspace& ws, FrequencyTerms& t) {
  const double w = angular_frequency(f);
  const Eigen::Index m = model.muscle_count();
  ws.force(w, t.unit);  // Z^-1 M
  t.unit *= activation_dynamics(model, w).asDiagonal();
  t.g = t.unit * model.peak_forces_n().asDiagonal();
  const Eigen::MatrixXcd y = p.cast<Complex>() * t.g;
  const Eigen::Index r = y.rows();
  const Eigen::VectorXd& a = s.input_amplitude;
  // The outputs: each DOF on its own, or the hand's three axes as one output (a displacement
  // vector, measured by its Euclidean length so that the frame's orientation does not matter).
  const Eigen::Index groups = s.hand_output ? 1 : r, rows = s.hand_output ? r : 1;
  t.tremor.resize(groups);
  if (weights) t.weight.setZero(r, m);
  for (Eigen::Index g = 0; g < groups; ++g) {
    const Eigen::Index top = g * rows;
    const double wg = s.output_weights(g);
    // |Y_k| of one output: the modulus for a DOF, the Euclidean norm of the complex 3-vector at the hand.
    auto amplitude = [&](Eigen::Index k) { return rows == 1 ? std::abs(y(top, k)) : y.block(top, k, rows, 1).norm(); };
    switch (s.phases) {
      case PhaseAssumption::sum: {
        double sum = 0;
        for (Eigen::Index k = 0; k < m; ++k) {
          const double mag = amplitude(k);
          sum += a(k) * mag;
          if (weights && mag > 0)
            for (Eigen::Index i = top; i < top + rows; ++i) t.weight(i, k) = wg * a(k) * std::conj(y(i, k)) / mag;
        }
        t.tremor(g) = sum;
        break;
      }
      case PhaseAssumption::rms: {
        double sq = 0;
        for (Eigen::Index k = 0; k < m; ++k) sq += a(k) * a(k) * y.block(top, k, rows, 1).squaredNorm();
        const double root = std::sqrt(sq);
        t.tremor(g) = root;
        if (weights && root > 0)
          for (Eigen::Index k = 0; k < m; ++k)
            for (Eigen::Index i = top; i < top + rows; ++i) t.weight(i, k) = wg * a(k) * a(k) * std::conj(y(i, k)) / root;
        break;
      }
      case PhaseAssumption::given: {
        Eigen::VectorXcd total = Eigen::VectorXcd::Zero(rows);
        for (Eigen::Index k = 0; k < m; ++k)
          for (Eigen::Index i = 0; i < rows; ++i) total(i) += y(top + i, k) * a(k) * std::polar(1.0, s.input_phase_rad(k));
        const double mag = rows == 1 ? std::abs(total(0)) : total.norm();
        t.tremor(g) = mag;
        if (weights && mag > 0)
          for (Eigen::Index k = 0; k < m; ++k)
            for (Eigen::Index i = 0; i < rows; ++i)
              t.weight(top + i, k) = wg * std::conj(total(i)) / mag * a(k) * std::polar(1.0, s.input_phase_rad(k));
        break;
      }
    }
  }
}

// dZ/dx_j at angular frequency w.
Eigen::MatrixXcd dz_of(const ModelDirection& d, double w) {
  Eigen::MatrixXcd dz(d.inertia.rows(), d.inertia.cols());
  dz.real() = d.stiffness - w * w * d.inertia;
  dz.imag() = w * d.damping;
  return dz;
}

bool touches_impedance(const ModelDirection& d) {
  return d.inertia.squaredNorm() + d.damping.squaredNorm() + d.stiffness.squaredNorm() > 0;
}

// The gradient of a value V at angular frequency w with respect to every design variable, given
// wg (n x m) with dV = Re sum(wg o dG), the frequency's terms t and the workspace that factorised
// Z(w) (the absorbers' term included). Adjoint: dV = -Re sum(dZ o S^T) + the gain terms, with
// S = G Lambda^T and Lambda = Z^-T wg = Z^-1 wg (Z complex symmetric). An absorber adds
// dZ = dz r^T r, so its variables contribute -Re(dz r S r^T).
//
// In closed loop Z_cl = Z + Zr is not symmetric: Lambda = Z_cl^-T wg, and a gain C_k changes Zr
// too, by the rank-one dZr = M e_k gamma_k (S M^T)_k (reflex_loop.hpp), which adds
// -Re(gamma_k (S M^T)_k S M e_k) per unit of C_k.
void design_gradient(const DesignMap& map, const Eigen::VectorXd& x, double w, const Eigen::MatrixXcd& wg, const FrequencyTerms& t,
                     const ResponseWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) {
  Eigen::MatrixXcd s, lambda;
  bool have_s = false;
  const bool closed = map.base().closed_loop();
  auto need_s = [&] {
    if (have_s) return;
    if (closed) {
      ws.solve_transposed(wg, lambda);
    } else {
      ws.solve(wg, lambda);
    }
    s = t.g * lambda.transpose();
    have_s = true;
  };
  Eigen::VectorXcd gamma;
  Eigen::MatrixXd stretch;
  if (closed) {
    gamma = reflex_terms(map.base(), w).spindle_per_force;
    stretch = spindle_stretch_map(map.base());
  }
  for (Eigen::Index j = 0; j < map.size(); ++j) {
    const ModelDirection& d = map.direction(j);
    double dj = 0;
    if (touches_impedance(d)) {
      need_s();
      if (d.dof >= 0) {
        const Complex dz(d.stiffness(d.dof, d.dof) - w * w * d.inertia(d.dof, d.dof), w * d.damping(d.dof, d.dof));
        dj -= (dz * s(d.dof, d.dof)).real();
      } else {
        dj -= (dz_of(d, w).array() * s.transpose().array()).sum().real();
      }
    }
    for (Eigen::Index k = 0; k < d.peak_force.size(); ++k) {
      if (d.peak_force(k) == 0.0) continue;
      dj += d.peak_force(k) * (wg.col(k).array() * t.unit.col(k).array()).sum().real();
      if (closed) {
        need_s();
        const Complex through = (stretch.row(k).cast<Complex>() * s * map.base().moment_arm_m.col(k).cast<Complex>())(0, 0);
        dj -= d.peak_force(k) * (gamma(k) * through).real();
      }
    }
    out(j) = dj;
  }
  for (const AbsorberSite& a : map.absorbers()) {
    need_s();
    const Eigen::RowVectorXcd r = a.row.cast<Complex>();
    const Complex rsr = (r * s * r.transpose())(0, 0);
    const AbsorberTerms at = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
    out(a.mass) -= (at.dz_dinertia * a.inertia_per_kg * rsr).real();
    out(a.tuning) -= (at.dz_dtuning * rsr).real();
    out(a.damping_ratio) -= (at.dz_ddamping * rsr).real();
  }
}

}  // namespace

Eigen::MatrixXd tremor_per_output(const LimbModel& model, const TremorObjectiveSpec& spec, const std::vector<double>& freqs) {
  const Eigen::MatrixXd p = output_map_of(model, spec);
  Eigen::MatrixXd out(spec.hand_output ? 1 : p.rows(), static_cast<Eigen::Index>(freqs.size()));  // the hand is one output
  ResponseWorkspace ws(model);
  FrequencyTerms t;
  for (std::size_t f = 0; f < freqs.size(); ++f) {
    evaluate_frequency(model, spec, p, freqs[f], false, ws, t);
    out.col(static_cast<Eigen::Index>(f)) = t.tremor;
  }
  return out;
}

Eigen::MatrixXd tremor_per_output(const DesignMap& map, const Eigen::VectorXd& x, const TremorObjectiveSpec& spec,
                                  const std::vector<double>& freqs) {
  const LimbModel model = map.apply(x);
  if (map.absorbers().empty()) return tremor_per_output(model, spec, freqs);
  const Eigen::MatrixXd p = output_map_of(model, spec);
  Eigen::MatrixXd out(spec.hand_output ? 1 : p.rows(), static_cast<Eigen::Index>(freqs.size()));
  ResponseWorkspace ws(model);
  FrequencyTerms t;
  for (std::size_t f = 0; f < freqs.size(); ++f) {
    ws.bind(map.at_frequency(model, x, angular_frequency(freqs[f])));
    evaluate_frequency(model, spec, p, freqs[f], false, ws, t);
    out.col(static_cast<Eigen::Index>(f)) = t.tremor;
  }
  return out;
}

namespace {

// The spec measured at one coordinate y = r q (one output, weight 1): an absorber's attachment.
TremorObjectiveSpec at_coordinate(const TremorObjectiveSpec& spec) {
  TremorObjectiveSpec s = spec;
  s.hand_output = false;
  s.output_weights = Eigen::VectorXd::Ones(1);
  s.output_names = {"absorber coordinate"};
  return s;
}

double stroke_scale(const AbsorberSite& a) { return a.rotational ? 180.0 / 3.14159265358979323846 : 1000.0; }

}  // namespace

Eigen::MatrixXd absorber_strokes(const DesignMap& map, const Eigen::VectorXd& x, const TremorObjectiveSpec& spec,
                                 const std::vector<double>& freqs) {
  const LimbModel model = map.apply(x);
  const auto& absorbers = map.absorbers();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(absorbers.size()), static_cast<Eigen::Index>(freqs.size()));
  const TremorObjectiveSpec at_y = at_coordinate(spec);
  ResponseWorkspace ws(model);
  FrequencyTerms t;
  for (std::size_t f = 0; f < freqs.size(); ++f) {
    const double w = angular_frequency(freqs[f]);
    ws.bind(map.at_frequency(model, x, w));
    for (std::size_t b = 0; b < absorbers.size(); ++b) {
      const AbsorberSite& a = absorbers[b];
      evaluate_frequency(model, at_y, a.row, freqs[f], false, ws, t);
      const AbsorberTerms at = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
      out(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(f)) = stroke_scale(a) * std::abs(at.stroke) * t.tremor(0);
    }
  }
  return out;
}

double aggregate_frequencies(const TremorObjectiveSpec& s, const Eigen::VectorXd& jf, const Eigen::MatrixXd* djf, Eigen::VectorXd* grad) {
  const Eigen::Index nf = jf.size();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(nf, 1.0 / static_cast<double>(nf));
  if (!s.frequency_weights.empty() && (s.aggregation == FrequencyAggregation::weighted || s.aggregation == FrequencyAggregation::smooth_max ||
                                       s.aggregation == FrequencyAggregation::band_power)) {
    q = Eigen::Map<const Eigen::VectorXd>(s.frequency_weights.data(), nf);
    q /= q.sum();
  }
  switch (s.aggregation) {
    case FrequencyAggregation::single:
    case FrequencyAggregation::mean:
    case FrequencyAggregation::weighted: {
      if (grad && djf) *grad = *djf * q;
      return q.dot(jf);
    }
    case FrequencyAggregation::max: {
      Eigen::Index best = 0;
      const double v = jf.maxCoeff(&best);
      if (grad && djf) *grad = djf->col(best);
      return v;
    }
    case FrequencyAggregation::band_power: {
      // mean of J_f^2: dJ = sum_f q_f 2 J_f dJ_f
      if (grad && djf) *grad = *djf * (2.0 * q.array() * jf.array()).matrix();
      return q.dot(jf.cwiseProduct(jf));
    }
    case FrequencyAggregation::smooth_max: {
      const double pw = s.smooth_max_power;
      const double scale = jf.maxCoeff();  // factor out for range safety
      if (scale <= 0) {
        if (grad && djf) *grad = *djf * q;
        return 0.0;
      }
      const Eigen::ArrayXd r = jf.array() / scale;
      const double mean_p = (q.array() * r.pow(pw)).sum();
      const double value = scale * std::pow(mean_p, 1.0 / pw);
      if (grad && djf) {
        // dJ = (mean_p)^(1/p - 1) sum_f q_f r_f^(p-1) dJ_f
        const Eigen::VectorXd coef = (q.array() * r.pow(pw - 1.0)).matrix() * std::pow(mean_p, 1.0 / pw - 1.0);
        *grad = *djf * coef;
      }
      return value;
    }
  }
  return 0.0;
}

DesignEvaluator::DesignEvaluator(DesignMap map, TremorObjectiveSpec spec, ConstraintSpec constraints,
                                 std::optional<LocusCrossing> reflex_crossing)
    : map_(std::move(map)), spec_(resolve(spec, map_.base())), constraints_(std::move(constraints)) {
  output_map_ = output_map_of(map_.base(), spec_);
  if (constraints_.voluntary) {
    const auto& vf = constraints_.voluntary->frequencies_hz;
    if (!(constraints_.voluntary->max_loss >= 0 && constraints_.voluntary->max_loss < 1))
      throw std::invalid_argument("voluntary max_loss must lie in [0, 1)");
    const LimbModel& b = map_.base();
    base_voluntary_.resize(b.dof_count(), static_cast<Eigen::Index>(vf.size()));
    for (std::size_t f = 0; f < vf.size(); ++f) {
      const Eigen::MatrixXcd g3 = transfer_matrix(b, vf[f], Submodel::impedance);
      base_voluntary_.col(static_cast<Eigen::Index>(f)) = g3.diagonal().cwiseAbs();
      for (const std::string& dof : b.dof_names)
        constraint_names_.push_back("voluntary " + dof + " at " + std::to_string(vf[f]).substr(0, 4) + " Hz");
    }
  }
  if (constraints_.max_added_mass_kg) constraint_names_.push_back("added mass");
  if (constraints_.max_weakness_n) constraint_names_.push_back("weakness");
  const auto& absorbers = map_.absorbers();
  for (std::size_t b = 0; b < absorbers.size(); ++b) {
    const AbsorberSite& a = absorbers[b];
    const std::optional<double>& bound = a.rotational ? constraints_.max_stroke_deg : constraints_.max_stroke_mm;
    if (!bound) continue;
    for (std::size_t f = 0; f < spec_.frequencies_hz.size(); ++f) {
      stroke_rows_.push_back({b, f, *bound, stroke_scale(a)});
      constraint_names_.push_back("stroke " + a.label + " at " + std::to_string(spec_.frequencies_hz[f]).substr(0, 5) + " Hz");
    }
  }
  if (constraints_.min_reflex_margin) {
    if (!map_.base().closed_loop()) throw std::invalid_argument("a reflex-margin constraint needs a closed-loop model");
    if (reflex_crossing) {
      base_crossing_ = *reflex_crossing;
    } else {
      // Only the first crossing is needed (its stability is the studies' to confirm): no Nyquist counts.
      const SpindleMargin margin = spindle_margin(loop_model(map_.design().values()), false);
      if (!std::isfinite(margin.margin) || margin.crossings.empty())
        throw std::invalid_argument("a reflex-margin constraint on a loop whose loci never cross the negative real axis");
      base_crossing_ = margin.crossings.front();
    }
    constraint_names_.push_back("reflex margin");
  }
}

LimbModel DesignEvaluator::loop_model(const Eigen::VectorXd& x) const {
  return map_.absorbers().empty() ? map_.apply(x) : map_.augmented_model(x);
}

double DesignEvaluator::margin_constraint(const Eigen::VectorXd& x) const {
  const LocusCrossing c = follow_crossing(loop_model(x), *base_crossing_);
  return *constraints_.min_reflex_margin * map_.base().feedback->spindle_scale / c.gain - 1.0;
}

Eigen::VectorXd DesignEvaluator::objective_per_frequency(const Eigen::VectorXd& x, Eigen::MatrixXd* gradient) const {
  const LimbModel model = map_.apply_checked(x);
  const auto nf = static_cast<Eigen::Index>(spec_.frequencies_hz.size());
  const bool absorbers = !map_.absorbers().empty();
  Eigen::VectorXd jf(nf);
  if (gradient) gradient->setZero(map_.size(), nf);
  ResponseWorkspace ws(model);
  FrequencyTerms t;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double hz = spec_.frequencies_hz[static_cast<std::size_t>(f)];
    const double w = angular_frequency(hz);
    if (absorbers) ws.bind(map_.at_frequency(model, x, w));
    evaluate_frequency(model, spec_, output_map_, hz, gradient != nullptr, ws, t);
    jf(f) = spec_.output_weights.dot(t.tremor);
    if (!gradient) continue;
    const Eigen::MatrixXcd wg = output_map_.transpose().cast<Complex>() * t.weight;  // W (n x m): dJ = Re sum W o dG
    design_gradient(map_, x, w, wg, t, ws, gradient->col(f));
  }
  return jf;
}

double DesignEvaluator::objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  Eigen::MatrixXd djf;
  const Eigen::VectorXd jf = objective_per_frequency(x, gradient ? &djf : nullptr);
  return aggregate_frequencies(spec_, jf, gradient ? &djf : nullptr, gradient);
}

ConstraintValues DesignEvaluator::constraints(const Eigen::VectorXd& x, bool with_jacobian) const {
  ConstraintValues out;
  out.names = constraint_names_;
  out.values.resize(constraint_count());
  constraints(x, out.values, with_jacobian ? &out.jacobian : nullptr);
  return out;
}

void DesignEvaluator::constraints(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> values,
                                  Eigen::MatrixXd* jacobian) const {
  const Eigen::Index nx = map_.size();
  if (jacobian) jacobian->setZero(constraint_count(), nx);
  Eigen::Index row = 0;
  if (constraints_.voluntary) {
    const LimbModel model = map_.apply_checked(x);
    const auto& vf = constraints_.voluntary->frequencies_hz;
    const double keep = 1.0 - constraints_.voluntary->max_loss;
    const Eigen::Index n = model.dof_count();
    ResponseWorkspace ws(model);
    Eigen::MatrixXcd g3;
    const bool closed = model.closed_loop();
    const Eigen::MatrixXd stretch = closed ? spindle_stretch_map(model) : Eigen::MatrixXd();
    for (std::size_t f = 0; f < vf.size(); ++f) {
      const double w = angular_frequency(vf[f]);
      if (!map_.absorbers().empty()) ws.bind(map_.at_frequency(model, x, w));
      ws.impedance(w, g3);
      const Eigen::VectorXcd gamma = closed ? reflex_terms(model, w).spindle_per_force : Eigen::VectorXcd();
      for (Eigen::Index i = 0; i < n; ++i) {
        const Complex gii = g3(i, i);
        const double mag = std::abs(gii);
        values(row) = keep * base_voluntary_(i, static_cast<Eigen::Index>(f)) - mag;
        if (jacobian && mag > 0 && closed) {
          // dG3_ii = -G3_i. dZ G3_.i (G3 = Z_cl^-1 is not symmetric in closed loop), dZ including
          // the reflexes' rank-one change with a gain C_k.
          const Eigen::RowVectorXcd left = g3.row(i);
          const Eigen::VectorXcd right = g3.col(i);
          auto add = [&](Eigen::Index var, Complex dgii) { (*jacobian)(row, var) += -(std::conj(gii) * dgii).real() / mag; };
          for (Eigen::Index j = 0; j < nx; ++j) {
            const ModelDirection& d = map_.direction(j);
            if (touches_impedance(d)) add(j, -(left * dz_of(d, w) * right)(0, 0));
            for (Eigen::Index k = 0; k < d.peak_force.size(); ++k)
              if (d.peak_force(k) != 0.0)
                add(j, -d.peak_force(k) * gamma(k) * (left * model.moment_arm_m.col(k).cast<Complex>())(0, 0) *
                           (stretch.row(k).cast<Complex>() * right)(0, 0));
          }
          for (const AbsorberSite& a : map_.absorbers()) {
            const Complex lr = (left * a.row.transpose().cast<Complex>())(0, 0), rr = (a.row.cast<Complex>() * right)(0, 0);
            const AbsorberTerms at = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
            add(a.mass, -at.dz_dinertia * a.inertia_per_kg * lr * rr);
            add(a.tuning, -at.dz_dtuning * lr * rr);
            add(a.damping_ratio, -at.dz_ddamping * lr * rr);
          }
        } else if (jacobian && mag > 0) {
          for (Eigen::Index j = 0; j < nx; ++j) {
            const ModelDirection& d = map_.direction(j);
            if (!touches_impedance(d)) continue;
            // dG3 = -G3 dZ G3, so dG3_ii = -g_i^T dZ g_i with g_i the i-th column (G3 symmetric).
            Complex dgii;
            if (d.dof >= 0) {
              const Complex dz(d.stiffness(d.dof, d.dof) - w * w * d.inertia(d.dof, d.dof), w * d.damping(d.dof, d.dof));
              dgii = -dz * g3(d.dof, i) * g3(d.dof, i);
            } else {
              dgii = -(g3.col(i).transpose() * dz_of(d, w) * g3.col(i))(0, 0);
            }
            (*jacobian)(row, j) = -(std::conj(gii) * dgii).real() / mag;
          }
          // An absorber: dG3_ii = -dz (r g_i)^2.
          for (const AbsorberSite& a : map_.absorbers()) {
            const Complex rg = (a.row.cast<Complex>() * g3.col(i))(0, 0);
            const AbsorberTerms at = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
            auto add = [&](Eigen::Index var, Complex dz) { (*jacobian)(row, var) += (std::conj(gii) * dz * rg * rg).real() / mag; };
            add(a.mass, at.dz_dinertia * a.inertia_per_kg);
            add(a.tuning, at.dz_dtuning);
            add(a.damping_ratio, at.dz_ddamping);
          }
        }
        ++row;
      }
    }
  }
  if (constraints_.max_added_mass_kg) {
    Eigen::VectorXd g;
    values(row) = map_.added_mass_kg(x, jacobian ? &g : nullptr) - *constraints_.max_added_mass_kg;
    if (jacobian) jacobian->row(row) = g.transpose();
    ++row;
  }
  if (constraints_.max_weakness_n) {
    Eigen::VectorXd g;
    values(row) = map_.weakness_n(x, jacobian ? &g : nullptr) - *constraints_.max_weakness_n;
    if (jacobian) jacobian->row(row) = g.transpose();
    ++row;
  }
  if (base_crossing_) {
    // The last row (after the strokes).
    const Eigen::Index last = constraint_count() - 1;
    values(last) = margin_constraint(x);
    if (jacobian) {
      const Eigen::VectorXd lo = map_.design().lower_bounds(), hi = map_.design().upper_bounds();
      for (Eigen::Index j = 0; j < nx; ++j) {
        // Central differences, the step a millionth of the variable's range, kept within its bounds.
        const double h = 1e-6 * std::max(hi(j) - lo(j), 1e-12);
        Eigen::VectorXd up = x, down = x;
        up(j) = std::min(x(j) + h, hi(j));
        down(j) = std::max(x(j) - h, lo(j));
        if (up(j) > down(j)) (*jacobian)(last, j) = (margin_constraint(up) - margin_constraint(down)) / (up(j) - down(j));
      }
    }
  }
  if (stroke_rows_.empty()) return;
  // Stroke = scale |rho| T_y: T_y the tremor of the absorber's coordinate (its gradient by the
  // adjoint, as the objective's), rho = (z - y) / y depending on the absorber's own tuning and damping.
  const LimbModel model = map_.apply_checked(x);
  const TremorObjectiveSpec at_y = at_coordinate(spec_);
  ResponseWorkspace ws(model);
  FrequencyTerms t;
  Eigen::VectorXd d_tremor(nx);
  std::size_t bound_frequency = spec_.frequencies_hz.size();
  for (const StrokeRow& sr : stroke_rows_) {
    const double hz = spec_.frequencies_hz[sr.frequency], w = angular_frequency(hz);
    if (sr.frequency != bound_frequency) {
      ws.bind(map_.at_frequency(model, x, w));
      bound_frequency = sr.frequency;
    }
    const AbsorberSite& a = map_.absorbers()[sr.absorber];
    evaluate_frequency(model, at_y, a.row, hz, jacobian != nullptr, ws, t);
    const AbsorberTerms at = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), w);
    const double rho = std::abs(at.stroke), tremor = t.tremor(0);
    values(row) = sr.scale * rho * tremor - sr.bound;
    if (jacobian) {
      const Eigen::MatrixXcd wg = a.row.transpose().cast<Complex>() * t.weight;
      design_gradient(map_, x, w, wg, t, ws, d_tremor);
      jacobian->row(row) = sr.scale * rho * d_tremor.transpose();
      if (rho > 0) {
        (*jacobian)(row, a.tuning) += sr.scale * tremor * (std::conj(at.stroke) * at.dstroke_dtuning).real() / rho;
        (*jacobian)(row, a.damping_ratio) += sr.scale * tremor * (std::conj(at.stroke) * at.dstroke_ddamping).real() / rho;
      }
    }
    ++row;
  }
}

}  // namespace tremor
