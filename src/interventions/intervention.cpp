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
    case InterventionKind::attached_mass: return "attached_mass";
    case InterventionKind::tuned_absorber: return "tuned_absorber";
    case InterventionKind::viscoelastic_link: return "viscoelastic_link";
  }
  return "?";
}

std::string to_string(SiteKind kind) {
  switch (kind) {
    case SiteKind::dof: return "dof";
    case SiteKind::point: return "point";
    case SiteKind::rotation: return "rotation";
    case SiteKind::span: return "span";
  }
  return "?";
}

InterventionKind parse_intervention_kind(const std::string& name) {
  if (name == "joint_impedance") return InterventionKind::joint_impedance;
  if (name == "point_mass") return InterventionKind::point_mass;
  if (name == "muscle_gain") return InterventionKind::muscle_gain;
  if (name == "attached_mass") return InterventionKind::attached_mass;
  if (name == "tuned_absorber") return InterventionKind::tuned_absorber;
  if (name == "viscoelastic_link") return InterventionKind::viscoelastic_link;
  throw std::invalid_argument("unknown intervention kind '" + name +
                              "' (expected joint_impedance, point_mass, muscle_gain, attached_mass, tuned_absorber or viscoelastic_link)");
}

namespace {

std::string metres(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << v << " m";
  return s.str();
}

std::string point_label(const AttachmentPoint& p) {
  std::string out = to_string(p.segment) + " " + metres(p.distance_m);
  if (p.offset_m.squaredNorm() > 0) {
    std::ostringstream s;
    s.precision(3);
    s << " + (" << p.offset_m.x() << ", " << p.offset_m.y() << ", " << p.offset_m.z() << ") m";
    out += s.str();
  }
  return out;
}

std::string direction_label(const Eigen::Vector3d& u, bool segment_frame) {
  const char* axes[] = {"x", "y", "z"};
  std::string name;
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(u(a)) - 1.0) < 1e-12) name = std::string(u(a) < 0 ? "-" : "") + axes[a];
  if (name.empty()) {
    std::ostringstream s;
    s.precision(3);
    s << "(" << u.x() << ", " << u.y() << ", " << u.z() << ")";
    name = s.str();
  }
  return name + (segment_frame ? " (segment)" : "");
}

}  // namespace

std::string DeviceSite::label() const {
  switch (kind) {
    case SiteKind::dof: return dof;
    case SiteKind::point: return directed ? point_label(point) + " along " + direction_label(direction, segment_frame) : point_label(point);
    case SiteKind::rotation: return "about " + dof + " axis";
    case SiteKind::span: return point_label(point) + " to " + point_label(second);
  }
  return "?";
}

std::string Intervention::label() const { return to_string(kind) + "@" + where; }

AbsorberTerms absorber_terms(double inertia, double tuning_hz, double damping_ratio, double w) {
  // With k = m W^2 and c = 2 zeta m W (W = 2 pi f_a), z = m h and rho = w^2 / d, where
  //   h = -w^2 n / d,  n = W^2 + 2 j zeta W w,  d = W^2 - w^2 + 2 j zeta W w,
  // so dn/dW = dd/dW = 2 W + 2 j zeta w, dn/dzeta = dd/dzeta = 2 j W w, and d - n = -w^2.
  using C = std::complex<double>;
  const double big_w = 2.0 * 3.14159265358979323846 * tuning_hz;
  const C n(big_w * big_w, 2.0 * damping_ratio * big_w * w);
  const C d(big_w * big_w - w * w, 2.0 * damping_ratio * big_w * w);
  const C d2 = d * d;
  const C dd_dw(2.0 * big_w, 2.0 * damping_ratio * w), dd_dzeta(0.0, 2.0 * big_w * w);
  const double w2 = w * w, w4 = w2 * w2, dw_df = 2.0 * 3.14159265358979323846;
  AbsorberTerms t;
  const C h = -w2 * n / d;
  t.dz_dinertia = h;
  t.z = inertia * h;
  t.dz_dtuning = inertia * w4 * dd_dw / d2 * dw_df;
  t.dz_ddamping = inertia * w4 * dd_dzeta / d2;
  t.stroke = w2 / d;
  t.dstroke_dtuning = -w2 * dd_dw / d2 * dw_df;
  t.dstroke_ddamping = -w2 * dd_dzeta / d2;
  return t;
}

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

namespace {

// The arm's chain for devices on a segment: the joint axes are the hand Jacobian's angular rows,
// the lengths the model's segment_lengths (validate() checked that they agree).
struct ArmKinematics {
  Eigen::Matrix3Xd axes;
  UpperLimbLengths lengths;
};

ArmKinematics arm_kinematics(const LimbModel& m, const std::string& who) {
  if (!m.hand_jacobian || !m.segment_lengths)
    throw DesignError(who + ": the model '" + m.name + "' has no " +
                      (!m.hand_jacobian ? std::string("hand_jacobian (its angular rows are the joint axes)") : std::string("segment_lengths_m")) +
                      ", so a device cannot be placed on a segment (give segment_lengths_m {upper_arm, forearm, wrist_to_hand} in the "
                      "model file, or act on a DOF)");
  return {m.hand_jacobian->bottomRows(3), *m.segment_lengths};
}

Eigen::MatrixXd point_jacobian(const ArmKinematics& k, const AttachmentPoint& p, const std::string& who) {
  try {
    return attachment_jacobian(k.axes, p, k.lengths);
  } catch (const std::invalid_argument& e) {
    throw DesignError(who + ": " + e.what());
  }
}

Eigen::Vector3d point_position(const ArmKinematics& k, const AttachmentPoint& p) {
  return attachment_position(upper_limb_chain(k.axes, k.lengths), p);
}

// The segment a joint turns: the shoulder's three DOF the upper arm, the elbow's two the forearm,
// the wrist's two the hand.
Segment segment_of_joint(Eigen::Index dof) { return dof < 3 ? Segment::upper_arm : dof < 5 ? Segment::forearm : Segment::hand; }

// A direction in the world frame: as given, or from the segment's frame (DeviceSite::direction).
Eigen::Vector3d world_direction(const ArmKinematics& k, const DeviceSite& site) {
  if (!site.segment_frame) return site.direction;
  const UpperLimbChain chain = upper_limb_chain(k.axes, k.lengths);
  const Segment seg = site.point.segment;
  const Eigen::Vector3d x = seg == Segment::upper_arm ? chain.upper_arm_dir : seg == Segment::forearm ? chain.forearm_dir : chain.hand_dir;
  const Eigen::Vector3d flexion = k.axes.col(seg == Segment::upper_arm ? 0 : seg == Segment::forearm ? 3 : 5);
  const Eigen::Vector3d y = (flexion - flexion.dot(x) * x).normalized();
  Eigen::Matrix3d frame;
  frame << x, y, x.cross(y);
  return frame * site.direction;
}

}  // namespace

Eigen::MatrixXd device_jacobian(const LimbModel& model, const AttachmentPoint& point, const std::string& who) {
  return point_jacobian(arm_kinematics(model, who), point, who);
}

Eigen::RowVectorXd device_row(const LimbModel& m, const DeviceSite& site, const std::string& who) {
  const Eigen::Index n = m.dof_count();
  auto dof_of = [&](const std::string& name) {
    try {
      return m.dof_index(name);
    } catch (const std::invalid_argument& e) {
      throw DesignError(who + ": " + e.what());
    }
  };
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(n);
  switch (site.kind) {
    case SiteKind::dof: r(dof_of(site.dof)) = 1.0; break;
    case SiteKind::point: {
      if (!(std::abs(site.direction.norm() - 1.0) <= 1e-9)) throw DesignError(who + ": the direction must be a unit vector");
      const ArmKinematics k = arm_kinematics(m, who);
      r = world_direction(k, site).transpose() * point_jacobian(k, site.point, who).topRows(3);
      break;
    }
    case SiteKind::rotation: {
      const ArmKinematics k = arm_kinematics(m, who);
      const Eigen::Index i = dof_of(site.dof);
      AttachmentPoint on;
      on.segment = segment_of_joint(i);
      r = k.axes.col(i).transpose() * point_jacobian(k, on, who).bottomRows(3);
      break;
    }
    case SiteKind::span: {
      const ArmKinematics k = arm_kinematics(m, who);
      const Eigen::Vector3d gap = point_position(k, site.second) - point_position(k, site.point);
      if (!(gap.norm() > 1e-6)) throw DesignError(who + ": the link's two ends are at the same place");
      r = gap.normalized().transpose() *
          (point_jacobian(k, site.second, who).topRows(3) - point_jacobian(k, site.point, who).topRows(3));
      break;
    }
  }
  if (!(r.norm() > 1e-12))
    throw DesignError(who + ": no joint moves the device's coordinate (" + site.label() + "), so it would do nothing");
  return r;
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
    // The row of the coordinate a device acts on, once per intervention.
    Eigen::RowVectorXd row;
    if (iv.kind == InterventionKind::attached_mass && iv.site.kind != SiteKind::point)
      throw DesignError(who + ": an attached mass goes at a point on a segment");
    if (iv.kind == InterventionKind::viscoelastic_link && iv.site.kind != SiteKind::dof && iv.site.kind != SiteKind::span)
      throw DesignError(who + ": a link spans one DOF or joins two points");
    if (iv.kind == InterventionKind::tuned_absorber && iv.site.kind == SiteKind::span)
      throw DesignError(who + ": an absorber acts at a point, about an axis or on a DOF, not between two points");
    if (iv.kind == InterventionKind::tuned_absorber || iv.kind == InterventionKind::viscoelastic_link) row = device_row(base_, iv.site, who);
    if (iv.kind == InterventionKind::tuned_absorber) {
      AbsorberSite a;
      a.label = iv.label();
      a.row = row;
      a.rotational = iv.site.kind != SiteKind::point;
      if (a.rotational) {
        if (!(iv.radius_of_gyration_m > 0 && std::isfinite(iv.radius_of_gyration_m)))
          throw DesignError(who + ": a rotational absorber needs a positive radius of gyration (its inertia is mass times its square)");
        a.inertia_per_kg = iv.radius_of_gyration_m * iv.radius_of_gyration_m;
      }
      Eigen::Index j = static_cast<Eigen::Index>(directions_.size());
      for (const auto& v : iv.variables) {
        Eigen::Index* slot = v.name == "mass" ? &a.mass : v.name == "tuning_hz" ? &a.tuning : v.name == "damping_ratio" ? &a.damping_ratio : nullptr;
        if (slot == nullptr) throw DesignError(who + ": unknown variable '" + v.name + "' (expected mass, tuning_hz and damping_ratio)");
        if (*slot >= 0) throw DesignError(who + ": variable '" + v.name + "' given twice");
        *slot = j++;
        if (v.name == "tuning_hz" && !(v.lower > 0)) throw DesignError(who + ".tuning_hz: lower bound must be positive (Hz)");
      }
      if (a.mass < 0 || a.tuning < 0 || a.damping_ratio < 0)
        throw DesignError(who + ": an absorber needs all three variables, mass, tuning_hz and damping_ratio (fix one by equal bounds)");
      absorbers_.push_back(a);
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
        case InterventionKind::attached_mass: {
          if (v.name != "mass") throw DesignError(who + ": unknown variable '" + v.name + "' (expected mass)");
          const Eigen::MatrixXd jac = device_jacobian(base_, iv.site.point, who);
          const Eigen::MatrixXd jv = jac.topRows(3), jw = jac.bottomRows(3);
          const Eigen::Matrix3d per_kg = iv.inertia_per_kg_m2 ? *iv.inertia_per_kg_m2
                                                              : Eigen::Matrix3d(iv.radius_of_gyration_m * iv.radius_of_gyration_m * Eigen::Matrix3d::Identity());
          d.inertia = jv.transpose() * jv + jw.transpose() * per_kg * jw;
          d.inertia = 0.5 * (d.inertia + d.inertia.transpose()).eval();
          unit_mass = 1.0;
          break;
        }
        case InterventionKind::viscoelastic_link: {
          const Eigen::MatrixXd rr = row.transpose() * row;
          if (v.name == "stiffness") d.stiffness = rr;
          else if (v.name == "damping") d.damping = rr;
          else throw DesignError(who + ": unknown variable '" + v.name + "' (expected stiffness or damping)");
          if (iv.site.kind == SiteKind::dof) d.dof = base_.dof_index(iv.site.dof);
          break;
        }
        case InterventionKind::tuned_absorber: {
          // No constant direction: the absorber's term depends on frequency (dynamic_stiffness()).
          if (v.name == "mass") unit_mass = 1.0;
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
  // Absorbers are passive: with I, D and K of the limb positive definite, an absorber of positive
  // mass and stiffness and non-negative damping whose row is not zero leaves the augmented model
  // asymptotically stable (its I and K stay positive definite, D positive semi-definite, and no
  // motion of the absorber alone escapes the limb's damping). Otherwise the augmented model is checked.
  if (provably_physical(x)) return m;
  try {
    validate(m);
    if (!absorbers_.empty()) validate(augmented_model(x));
  } catch (const ModelError& e) {
    std::ostringstream s;
    s << "the design makes the model unphysical (" << e.what() << ")";
    throw DesignError(s.str());
  }
  return m;
}

Eigen::MatrixXcd DesignMap::dynamic_stiffness(const Eigen::VectorXd& x, double omega) const {
  const Eigen::Index n = base_.dof_count();
  Eigen::MatrixXcd z = Eigen::MatrixXcd::Zero(n, n);
  for (const AbsorberSite& a : absorbers_) {
    const AbsorberTerms t = absorber_terms(a.inertia(x), x(a.tuning), x(a.damping_ratio), omega);
    z += t.z * (a.row.transpose() * a.row).cast<std::complex<double>>();
  }
  return z;
}

LimbModel DesignMap::at_frequency(const LimbModel& applied, const Eigen::VectorXd& x, double omega) const {
  if (absorbers_.empty()) return applied;
  LimbModel m = applied;
  const Eigen::MatrixXcd z = dynamic_stiffness(x, omega);
  m.stiffness += z.real();
  if (omega > 0) m.damping += z.imag() / omega;  // z is zero at w = 0
  return m;
}

LimbModel DesignMap::augmented_model(const Eigen::VectorXd& x) const {
  LimbModel limb = apply(x);
  if (absorbers_.empty()) return limb;
  std::vector<const AbsorberSite*> present;  // an absorber of zero mass adds nothing, and no DOF
  for (const AbsorberSite& a : absorbers_)
    if (a.inertia(x) > 0) present.push_back(&a);
  const Eigen::Index n = limb.dof_count(), na = static_cast<Eigen::Index>(present.size()), total = n + na;
  LimbModel m = limb;
  m.name = limb.name + " with absorbers";
  auto grow = [&](const Eigen::MatrixXd& a) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(total, total);
    out.topLeftCorner(n, n) = a;
    return out;
  };
  m.inertia = grow(limb.inertia);
  m.damping = grow(limb.damping);
  m.stiffness = grow(limb.stiffness);
  m.moment_arm_m = Eigen::MatrixXd::Zero(total, limb.muscle_count());
  m.moment_arm_m.topRows(n) = limb.moment_arm_m;
  if (limb.hand_jacobian) {
    m.hand_jacobian = Eigen::MatrixXd::Zero(6, total);
    m.hand_jacobian->leftCols(n) = *limb.hand_jacobian;
  }
  if (limb.posture_rad.size() == n) {
    m.posture_rad = Eigen::VectorXd::Zero(total);
    m.posture_rad.head(n) = limb.posture_rad;
  }
  m.segment_lengths.reset();
  for (Eigen::Index i = 0; i < na; ++i) {
    const AbsorberSite& a = *present[static_cast<std::size_t>(i)];
    const double inertia = a.inertia(x), big_w = 2.0 * 3.14159265358979323846 * x(a.tuning);
    const double k = inertia * big_w * big_w, c = 2.0 * x(a.damping_ratio) * inertia * big_w;
    const Eigen::Index z = n + i;
    m.dof_names.push_back("absorber: " + a.label);
    m.inertia(z, z) = inertia;
    // The spring and damper act on z - r q.
    for (auto [matrix, coefficient] : {std::pair{&m.stiffness, k}, std::pair{&m.damping, c}}) {
      matrix->topLeftCorner(n, n) += coefficient * a.row.transpose() * a.row;
      matrix->block(0, z, n, 1) -= coefficient * a.row.transpose();
      matrix->block(z, 0, 1, n) -= coefficient * a.row;
      (*matrix)(z, z) += coefficient;
    }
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
