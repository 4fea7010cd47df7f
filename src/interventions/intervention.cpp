#include "tremor/interventions/intervention.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tremor {

std::string to_string(InterventionKind kind) {
  switch (kind) {
    case InterventionKind::joint_impedance: return "joint_impedance";
    case InterventionKind::point_mass: return "point_mass";
    case InterventionKind::muscle_gain: return "muscle_gain";
  }
  return "?";
}

InterventionKind parse_intervention_kind(const std::string& name) {
  if (name == "joint_impedance") return InterventionKind::joint_impedance;
  if (name == "point_mass") return InterventionKind::point_mass;
  if (name == "muscle_gain") return InterventionKind::muscle_gain;
  throw std::invalid_argument("unknown intervention kind '" + name + "' (expected joint_impedance, point_mass or muscle_gain)");
}

std::string Intervention::label() const { return to_string(kind) + "@" + where; }

Eigen::Index Design::variable_count() const {
  Eigen::Index n = 0;
  for (const auto& i : interventions) n += static_cast<Eigen::Index>(i.variables.size());
  return n;
}

namespace {
template <class F>
Eigen::VectorXd collect(const Design& d, F f) {
  Eigen::VectorXd out(d.variable_count());
  Eigen::Index j = 0;
  for (const auto& i : d.interventions)
    for (const auto& v : i.variables) out(j++) = f(v);
  return out;
}
}  // namespace

Eigen::VectorXd Design::values() const { return collect(*this, [](const DesignVariable& v) { return v.value; }); }
Eigen::VectorXd Design::lower_bounds() const { return collect(*this, [](const DesignVariable& v) { return v.lower; }); }
Eigen::VectorXd Design::upper_bounds() const { return collect(*this, [](const DesignVariable& v) { return v.upper; }); }

std::vector<std::string> Design::variable_labels() const {
  std::vector<std::string> out;
  for (const auto& i : interventions)
    for (const auto& v : i.variables) out.push_back(i.label() + "." + v.name);
  return out;
}

DesignMap::DesignMap(const LimbModel& base, Design design) : base_(base), design_(std::move(design)) {
  const Eigen::Index n = base_.dof_count(), m = base_.muscle_count();
  std::vector<double> mass, weakness;
  for (const auto& iv : design_.interventions) {
    const std::string who = iv.label();
    if (iv.variables.empty()) throw DesignError(who + ": no design variable");
    for (const auto& v : iv.variables) {
      if (!(std::isfinite(v.lower) && std::isfinite(v.upper)))
        throw DesignError(who + "." + v.name + ": bounds must be finite");
      if (v.lower < 0) throw DesignError(who + "." + v.name + ": lower bound must be non-negative, got " + std::to_string(v.lower));
      if (v.lower > v.upper)
        throw DesignError(who + "." + v.name + ": bounds reversed (lower " + std::to_string(v.lower) + " > upper " + std::to_string(v.upper) + ")");
    }
    for (const auto& v : iv.variables) {
      ModelDirection d;
      d.inertia = Eigen::MatrixXd::Zero(n, n);
      d.damping = Eigen::MatrixXd::Zero(n, n);
      d.stiffness = Eigen::MatrixXd::Zero(n, n);
      d.peak_force = Eigen::VectorXd::Zero(m);
      double unit_mass = 0, unit_weakness = 0;
      switch (iv.kind) {
        case InterventionKind::joint_impedance: {
          Eigen::Index i = 0;
          try {
            i = base_.dof_index(iv.where);
          } catch (const std::invalid_argument& e) {
            throw DesignError(who + ": " + e.what());
          }
          d.dof = i;
          if (v.name == "inertia") d.inertia(i, i) = 1.0;
          else if (v.name == "damping") d.damping(i, i) = 1.0;
          else if (v.name == "stiffness") d.stiffness(i, i) = 1.0;
          else throw DesignError(who + ": unknown variable '" + v.name + "' (expected inertia, damping or stiffness)");
          break;
        }
        case InterventionKind::point_mass: {
          if (!base_.hand_jacobian)
            throw DesignError(who + ": the model '" + base_.name + "' has no hand Jacobian, so a mass at the hand cannot be placed");
          if (v.name != "mass") throw DesignError(who + ": unknown variable '" + v.name + "' (expected mass)");
          const Eigen::MatrixXd& jac = *base_.hand_jacobian;
          const Eigen::MatrixXd jv = jac.topRows(3), jw = jac.bottomRows(3);
          const double rho2 = iv.radius_of_gyration_m * iv.radius_of_gyration_m;
          // Kinetic energy of a mass m at the hand: (m/2) |Jv q'|^2 + (m rho^2 / 2) |Jw q'|^2.
          d.inertia = jv.transpose() * jv + rho2 * (jw.transpose() * jw);
          unit_mass = 1.0;
          break;
        }
        case InterventionKind::muscle_gain: {
          Eigen::Index k = 0;
          try {
            k = base_.muscle_index(iv.where);
          } catch (const std::invalid_argument& e) {
            throw DesignError(who + ": " + e.what());
          }
          if (v.name != "reduction") throw DesignError(who + ": unknown variable '" + v.name + "' (expected reduction)");
          if (v.upper > 1.0) throw DesignError(who + ".reduction: upper bound must be at most 1 (full removal), got " + std::to_string(v.upper));
          d.peak_force(k) = -base_.muscles[static_cast<std::size_t>(k)].peak_force_n;
          unit_weakness = base_.muscles[static_cast<std::size_t>(k)].peak_force_n;
          break;
        }
      }
      directions_.push_back(std::move(d));
      mass.push_back(unit_mass);
      weakness.push_back(unit_weakness);
    }
  }
  lower_ = design_.lower_bounds();
  upper_ = design_.upper_bounds();
  // Eigenvalue bounds for provably_physical(); the directions are PSD by construction (unit
  // diagonal entries, Jv^T Jv + rho^2 Jw^T Jw) and bounds are non-negative (checked above).
  auto extremes = [](const Eigen::MatrixXd& a, double& lo, double& hi) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a, Eigen::EigenvaluesOnly);
    lo = eig.eigenvalues().minCoeff();
    hi = eig.eigenvalues().maxCoeff();
  };
  double lmax_k = 0;
  extremes(base_.inertia, lmin_i_, lmax_i_);
  extremes(base_.damping, lmin_d_, lmax_d_);
  extremes(base_.stiffness, lmin_k_, lmax_k);
  base_definite_ = lmin_i_ > 0 && lmin_d_ > 0 && lmin_k_ > 0;
  norm_di_.resize(static_cast<Eigen::Index>(directions_.size()));
  norm_dd_.resize(norm_di_.size());
  for (std::size_t j = 0; j < directions_.size(); ++j) {
    double lo = 0, hi = 0;
    extremes(directions_[j].inertia, lo, hi);
    norm_di_(static_cast<Eigen::Index>(j)) = std::max(std::abs(lo), std::abs(hi));
    extremes(directions_[j].damping, lo, hi);
    norm_dd_(static_cast<Eigen::Index>(j)) = std::max(std::abs(lo), std::abs(hi));
  }
  mass_per_unit_ = Eigen::Map<Eigen::VectorXd>(mass.data(), static_cast<Eigen::Index>(mass.size()));
  weakness_per_unit_ = Eigen::Map<Eigen::VectorXd>(weakness.data(), static_cast<Eigen::Index>(weakness.size()));
}

LimbModel DesignMap::apply(const Eigen::VectorXd& x) const {
  if (x.size() != size())
    throw std::invalid_argument("design vector: expected " + std::to_string(size()) + " values, got " + std::to_string(x.size()));
  LimbModel m = base_;
  for (Eigen::Index j = 0; j < size(); ++j) {
    if (x(j) == 0.0) continue;
    const ModelDirection& d = direction(j);
    if (d.dof >= 0) {
      m.inertia(d.dof, d.dof) += x(j) * d.inertia(d.dof, d.dof);
      m.damping(d.dof, d.dof) += x(j) * d.damping(d.dof, d.dof);
      m.stiffness(d.dof, d.dof) += x(j) * d.stiffness(d.dof, d.dof);
    } else {
      m.inertia += x(j) * d.inertia;
      m.damping += x(j) * d.damping;
      m.stiffness += x(j) * d.stiffness;
    }
    for (Eigen::Index k = 0; k < d.peak_force.size(); ++k)
      if (d.peak_force(k) != 0.0) m.muscles[static_cast<std::size_t>(k)].peak_force_n += x(j) * d.peak_force(k);
  }
  return m;
}

bool DesignMap::provably_physical(const Eigen::VectorXd& x) const {
  if (!base_definite_ || x.size() != lower_.size()) return false;
  if (!((x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all())) return false;
  const ValidationOptions v;
  const double lmax_i = lmax_i_ + norm_di_.dot(x), lmax_d = lmax_d_ + norm_dd_.dot(x);
  const double safety = 10.0;
  if (!(lmin_i_ / lmax_i > safety * v.definiteness_tolerance)) return false;
  const double decay = std::min(lmin_d_ / (2 * lmax_i), lmin_k_ / lmax_d);
  return decay > safety * v.stability_margin;
}

LimbModel DesignMap::apply_checked(const Eigen::VectorXd& x) const {
  LimbModel m = apply(x);
  if (provably_physical(x)) return m;
  try {
    validate(m);
  } catch (const ModelError& e) {
    std::ostringstream s;
    s << "the design makes the model unphysical (" << e.what() << ")";
    throw DesignError(s.str());
  }
  return m;
}

double DesignMap::added_mass_kg(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  if (gradient) *gradient = mass_per_unit_;
  return mass_per_unit_.dot(x);
}

double DesignMap::weakness_n(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  if (gradient) *gradient = weakness_per_unit_;
  return weakness_per_unit_.dot(x);
}

}  // namespace tremor
