#include "tremor/response/frequency_response.hpp"

#include "tremor/model/defaults.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/response_batch.hpp"

#include "response_kernel.hpp"
#include "simd.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <optional>
#include <stdexcept>
#include <utility>

namespace tremor {

Submodel parse_submodel(const std::string& name) {
  if (name == "full") return Submodel::full;
  if (name == "excitation") return Submodel::excitation;
  if (name == "geometry") return Submodel::geometry;
  if (name == "impedance") return Submodel::impedance;
  if (name == "force") return Submodel::force;
  if (name == "loop") return Submodel::loop;
  if (name == "sensitivity") return Submodel::sensitivity;
  throw std::invalid_argument("unknown submodel '" + name +
                              "' (expected full, excitation, geometry, impedance, force, loop or sensitivity)");
}

std::string to_string(Submodel submodel) {
  switch (submodel) {
    case Submodel::full: return "full";
    case Submodel::excitation: return "excitation";
    case Submodel::geometry: return "geometry";
    case Submodel::impedance: return "impedance";
    case Submodel::force: return "force";
    case Submodel::loop: return "loop";
    case Submodel::sensitivity: return "sensitivity";
  }
  return "?";
}

std::vector<std::string> output_names(const LimbModel& model, Submodel submodel) {
  return submodel == Submodel::excitation ? model.muscle_names() : model.dof_names;
}

std::vector<std::string> input_names(const LimbModel& model, Submodel submodel) {
  const bool at_dof = submodel == Submodel::impedance || submodel == Submodel::loop || submodel == Submodel::sensitivity;
  return at_dof ? model.dof_names : model.muscle_names();
}

namespace {

// (1 + j w t1)(1 + j w t2), the denominator of G1: the muscle's two first-order activation lags.
// excitation_gains() divides C by it and activation_dynamics() divides 1, both in std::complex
// arithmetic, so that C h and G1 agree to rounding (the kernel's own G1 is formed lane-wise).
Complex activation_lags(const Muscle& mu, double omega) {
  return Complex(1.0, omega * mu.t1_s) * Complex(1.0, omega * mu.t2_s);
}

}  // namespace

Eigen::VectorXcd excitation_gains(const LimbModel& model, double omega) {
  Eigen::VectorXcd g(model.muscle_count());
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    g(k) = mu.peak_force_n / activation_lags(mu, omega);
  }
  if (model.closed_loop()) g = g.cwiseProduct(reflex_terms(model, omega).command_factor);
  return g;
}

Eigen::VectorXcd activation_dynamics(const LimbModel& model, double omega) {
  Eigen::VectorXcd h(model.muscle_count());
  for (Eigen::Index k = 0; k < h.size(); ++k) h(k) = 1.0 / activation_lags(model.muscles[static_cast<std::size_t>(k)], omega);
  if (model.closed_loop()) h = h.cwiseProduct(reflex_terms(model, omega).command_factor);
  return h;
}

Eigen::MatrixXcd dynamic_stiffness(const LimbModel& model, double omega) {
  Eigen::MatrixXcd z(model.dof_count(), model.dof_count());
  z.real() = model.stiffness - omega * omega * model.inertia;
  z.imag() = omega * model.damping;
  return z;
}

// ---------------------------------------------------------------------------------------------
// The response kernel. A frequency point of the 7 x 15 model is ~7 kflop, so Eigen's dynamic-size
// PartialPivLU (pointer chasing, scalar complex arithmetic, a separate solve pass) spends most of
// its time outside arithmetic. Here the numbers are laid out in blocks of 8 doubles, real and
// imaginary parts apart, so that row and column operations are a few vector multiply-adds.
//
// Two kernels. Any size: Gaussian elimination with partial pivoting on the rows of [Z | B] in
// memory, the pivot searched at every step. Up to 8 DOFs and 16 columns of B (the 7 x 15 model),
// the one that normally runs: the previous call's pivot order is tried. Z is then held by columns
// in registers, its rows in that order, and step k's pivot is row k; every multiplier is checked
// to be at most 1 in modulus (no candidate larger than its pivot), and only if a check fails is
// the point redone by the searching kernel. Along a frequency sweep the order rarely changes.
// Either way the pivots satisfy partial pivoting on the current Z.
//
// The model's matrices are laid out once, when the workspace is constructed or bound to a model;
// an evaluation reads only that layout (no comparison with the model, which it does not see).

namespace {

using namespace simd;
using namespace response_kernel;

struct KernelSet {
  Outcome (*evaluate)(const KernelArguments&, bool try_previous_order);
  void (*reflex)(const ReflexArguments&);
};

#if defined(__GNUC__) && defined(__x86_64__)
Outcome evaluate_sse2(const KernelArguments& a, bool t) { return evaluate_response_with<Vector2>(a, t); }
void reflex_sse2(const ReflexArguments& a) { accumulate_reflex_with<Vector2>(a); }

KernelSet pick_kernels() {
  switch (widest_instruction_set()) {
    case InstructionSet::avx512: return {evaluate_avx512, accumulate_reflex_avx512};
    case InstructionSet::avx2: return {evaluate_avx2, accumulate_reflex_avx2};
    default: return {evaluate_sse2, reflex_sse2};
  }
}
#else
Outcome evaluate_portable(const KernelArguments& a, bool t) { return evaluate_response_with<double>(a, t); }
void reflex_portable(const ReflexArguments& a) { accumulate_reflex_with<double>(a); }
KernelSet pick_kernels() { return {evaluate_portable, reflex_portable}; }
#endif

// The CPU's kernels, chosen once per process (thread-safe static initialisation).
const KernelSet& kernels() {
  static const KernelSet set = pick_kernels();
  return set;
}

std::size_t blocks_for(Eigen::Index columns) { return static_cast<std::size_t>((columns + 7) / 8); }

/// Cache-line-aligned storage, so that no vector load of the kernel splits across two lines.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t alignment{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t count) { return static_cast<T*>(::operator new(count * sizeof(T), alignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, alignment); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};
/// Blocks of 8 doubles (one cache line), the unit of every row and column operation of the kernel.
using Blocks = std::vector<double, CacheLineAllocator<double>>;

enum class RightHandSide { moment_arms_times_gains, moment_arms, identity };

}  // namespace

// The bound model in the kernel's layout (the workspace's only copy of its numbers) and the state
// of the last evaluation, which solve() and lu() read.
struct ResponseWorkspace::Impl {
  Eigen::Index n = 0;  ///< DOFs of the bound model
  Eigen::Index m = 0;  ///< muscles

  // The bound model in blocks padded with zeros.
  Blocks z_source_rows;     ///< row i: K, I, D blocks (ceil(n/8) each)
  Blocks z_source_columns;  ///< n <= 8: column j: K, I, D blocks, rows in z_columns_order
  std::vector<int> z_columns_order;
  Blocks moment_arm_rows;   ///< row i: M blocks (ceil(m/8))
  Blocks identity_rows;     ///< row i: row i of the n x n identity
  Blocks muscle_lanes;      ///< t1, t2, C blocks

  // The last evaluation; solve() reuses its factorisation.
  double omega_rad_s = 0;
  bool factorised = false;
  bool pivot_order_known = false;  ///< pivot_rows holds the last pivot order, tried first next time
  std::size_t row_blocks = 0;      ///< blocks per row part (real or imaginary): Z then B
  /// The rows of [Z | B]: storage row s has 8 row_blocks real doubles from 16 s row_blocks, then
  /// as many imaginary ones. Afterwards storage row storage_rows[k] holds row k of U in its
  /// columns >= k (the entries left of k are not used) or, if upper_by_columns, storage row j
  /// holds column j of U with U(k, j) at column k.
  Blocks rows;
  bool upper_by_columns = false;
  Blocks gain_blocks;                 ///< real then imaginary blocks of G1's diagonal
  std::vector<int> pivot_rows;        ///< row of Z chosen as pivot at step k
  std::vector<int> storage_rows;      ///< storage row of step k
  std::vector<double> lower;          ///< multipliers of step k: real parts by storage row from
                                      ///< 2 k lower_stride, then imaginary parts
  std::size_t lower_stride = 0;
  std::vector<double> pivot_inverse;  ///< (real, imaginary) of 1 / U(k, k)
  Eigen::VectorXcd gains;             ///< G1's diagonal of the last full()
  // Filled on demand by the const lu(); the workspace reaches Impl through a pointer, so no
  // `mutable` is needed.
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
  bool lu_current = false;

  /// A closed-loop model: the reflexes' Zr(jw) is written into the layout's K and D (its real
  /// part added to K, its imaginary part over w to D) before each evaluation, and G1's columns
  /// take the command factor c_k (reflex_loop.hpp).
  struct Reflex {
    // Row-major: the limb's own K and D (n x n) and S M^T (m x n), their rows padded to blocks of
    // 8 columns, and M (n x m).
    std::vector<double> stiffness_rows, damping_rows, moment_arm_rows, stretch_rows;
    // Per muscle: t1, t2, C, te + ta, te (for a command at the spinal cord); and the loop's scalars.
    std::vector<double> t1, t2, peak_force, round_trip, efferent;
    double gto = 0, tendon_extra = 0, kp = 0, kd = 0;
    bool spinal = false;
    std::vector<std::size_t> active;  ///< muscles with a force and a spindle row: the others add nothing to Zr
    // Scratch of one evaluation: C_k gamma_k as real and imaginary parts (m).
    std::vector<double> weighted_re, weighted_im;
  };
  std::optional<Reflex> reflex;
  void close_loop(double omega);
  Eigen::VectorXcd command_factor;  ///< c_k at the last closed-loop evaluation

  void lay_out(const LimbModel& model);
  void evaluate(double omega, RightHandSide rhs, Eigen::MatrixXcd& out);
  /// K(i, j), I(i, j) or D(i, j) (part 0, 1, 2) as laid out.
  double source(int part, Eigen::Index i, Eigen::Index j) const {
    const std::size_t zb = blocks_for(n);
    return z_source_rows[8 * (3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(part)) * zb + static_cast<std::size_t>(j)];
  }
};

// Every array is assign()ed to its new size: a workspace bound again to a model of the same size
// (a loop over designs) keeps its allocations.
void ResponseWorkspace::Impl::lay_out(const LimbModel& model) {
  n = model.dof_count();
  m = model.muscle_count();
  const std::size_t zb = blocks_for(n), mb = blocks_for(m), row_count = static_cast<std::size_t>(n);
  // Column col of a block row starting at block first_block is double 8 first_block + col.
  auto put = [](Blocks& blocks, std::size_t first_block, Eigen::Index col, double value) {
    blocks[8 * first_block + static_cast<std::size_t>(col)] = value;
  };
  z_source_rows.assign(8 * 3 * row_count * zb, 0.0);
  moment_arm_rows.assign(8 * row_count * mb, 0.0);
  identity_rows.assign(8 * row_count * zb, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t z_first = 3 * static_cast<std::size_t>(i) * zb;
    for (Eigen::Index j = 0; j < n; ++j) {
      put(z_source_rows, z_first, j, model.stiffness(i, j));
      put(z_source_rows, z_first + zb, j, model.inertia(i, j));
      put(z_source_rows, z_first + 2 * zb, j, model.damping(i, j));
    }
    for (Eigen::Index k = 0; k < m; ++k) put(moment_arm_rows, static_cast<std::size_t>(i) * mb, k, model.moment_arm_m(i, k));
    put(identity_rows, static_cast<std::size_t>(i) * zb, i, 1.0);
  }
  muscle_lanes.assign(8 * 3 * mb, 0.0);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
    put(muscle_lanes, 0, k, mu.t1_s);
    put(muscle_lanes, mb, k, mu.t2_s);
    put(muscle_lanes, 2 * mb, k, mu.peak_force_n);
  }
  gain_blocks.assign(8 * 2 * mb, 0.0);
  rows.assign(8 * 2 * row_count * (zb + std::max({zb, mb, std::size_t{2}})), 0.0);
  pivot_rows.assign(row_count, 0);
  storage_rows.assign(row_count, 0);
  lower_stride = 8 * zb;
  lower.assign(2 * row_count * lower_stride, 0.0);
  z_source_columns.clear();
  z_columns_order.clear();
  pivot_inverse.assign(2 * row_count, 0.0);
  gains.setZero(m);
  reflex.reset();
  if (model.closed_loop()) {
    const ReflexFeedback& f = *model.feedback;
    Reflex r;
    // Rows padded with zeros to whole blocks of 8 columns (`padded`; M unpadded).
    const auto rows_of = [](const Eigen::MatrixXd& a, std::size_t padded) {
      std::vector<double> out(static_cast<std::size_t>(a.rows()) * padded, 0.0);
      for (Eigen::Index i = 0; i < a.rows(); ++i)
        for (Eigen::Index j = 0; j < a.cols(); ++j) out[static_cast<std::size_t>(i) * padded + static_cast<std::size_t>(j)] = a(i, j);
      return out;
    };
    r.stiffness_rows = rows_of(model.stiffness, 8 * zb);
    r.damping_rows = rows_of(model.damping, 8 * zb);
    r.moment_arm_rows = rows_of(model.moment_arm_m, static_cast<std::size_t>(m));
    r.stretch_rows = rows_of(spindle_stretch_map(model), 8 * zb);
    for (Eigen::Index k = 0; k < m; ++k) {
      const Muscle& mu = model.muscles[static_cast<std::size_t>(k)];
      r.t1.push_back(mu.t1_s);
      r.t2.push_back(mu.t2_s);
      r.peak_force.push_back(mu.peak_force_n);
      r.round_trip.push_back(f.efferent_delay_s(k) + f.afferent_delay_s(k));
      r.efferent.push_back(f.efferent_delay_s(k));
    }
    r.gto = f.gto_scale * f.gto_gain_numerator;
    r.tendon_extra = f.gto_extra_delay_s;
    r.kp = f.spindle_scale;
    r.kd = f.spindle_scale * f.derivative_to_proportional;
    r.spinal = f.command == CommandEntry::spinal_cord;
    for (Eigen::Index k = 0; k < m; ++k)
      if (model.muscles[static_cast<std::size_t>(k)].peak_force_n != 0.0 && f.spindle_gains.row(k).cwiseAbs().maxCoeff() > 0.0)
        r.active.push_back(static_cast<std::size_t>(k));
    r.weighted_re.assign(static_cast<std::size_t>(m), 0.0);
    r.weighted_im.assign(static_cast<std::size_t>(m), 0.0);
    reflex = std::move(r);
    command_factor.resize(m);
  }
  pivot_order_known = false;
  factorised = false;
  lu_current = false;
}

// The terms of reflex_terms() (reflex_loop.hpp), formed here without temporaries: this runs
// before every closed-loop evaluation. The tendon organs' delay exp(-j w (te + ta + t_gto)) is the
// round trip's times the one shared exp(-j w t_gto).
void ResponseWorkspace::Impl::close_loop(double omega) {
  Reflex& r = *reflex;
  const auto mm = static_cast<std::size_t>(m);
  // exp(-j x) from one sincos where the C library has it (glibc), not std::polar's two calls.
  const auto delay = [](double x) {
#if defined(__GLIBC__)
    double sine, cosine;
    ::sincos(x, &sine, &cosine);
    return Complex(cosine, -sine);
#else
    return std::polar(1.0, -x);
#endif
  };
  // In real arithmetic (std::complex's products check for NaN and infinity on every call; these
  // operands are finite): h = 1 / ((1 + j w t1)(1 + j w t2)), trip = exp(-j w (te + ta)),
  // 1 / w_k = 1 / (1 + g gamma h trip exp(-j w t_gto)), gamma_k C_k = C_k h trip (kP + j w kD) / w_k.
  const Complex extra = delay(omega * r.tendon_extra);
  const double pd_re = r.kp, pd_im = omega * r.kd, w2 = omega * omega;
  for (std::size_t k = 0; k < mm; ++k) {
    const double den_re = 1.0 - w2 * r.t1[k] * r.t2[k], den_im = omega * (r.t1[k] + r.t2[k]);
    const double den = den_re * den_re + den_im * den_im;
    const double h_re = den_re / den, h_im = -den_im / den;
    const Complex trip = delay(omega * r.round_trip[k]);
    const double ht_re = h_re * trip.real() - h_im * trip.imag(), ht_im = h_re * trip.imag() + h_im * trip.real();
    const double loop_re = 1.0 + r.gto * (ht_re * extra.real() - ht_im * extra.imag());
    const double loop_im = r.gto * (ht_re * extra.imag() + ht_im * extra.real());
    const double loop_norm = loop_re * loop_re + loop_im * loop_im;
    const double inv_re = loop_re / loop_norm, inv_im = -loop_im / loop_norm;
    const double a_re = ht_re * pd_re - ht_im * pd_im, a_im = ht_re * pd_im + ht_im * pd_re;
    r.weighted_re[k] = r.peak_force[k] * (a_re * inv_re - a_im * inv_im);
    r.weighted_im[k] = r.peak_force[k] * (a_re * inv_im + a_im * inv_re);
    const Complex inverse_return(inv_re, inv_im);
    command_factor(static_cast<Eigen::Index>(k)) = r.spinal ? inverse_return * delay(omega * r.efferent[k]) : inverse_return;
  }
  // Zr = M diag(C gamma) (S M^T) into the layout's K and D rows (its real part added to K, its
  // imaginary part over w to D; at w = 0 every factor is real and D keeps its own value), by the
  // CPU's widest kernel.
  ReflexArguments a;
  a.n = static_cast<int>(n);
  a.m = static_cast<int>(m);
  a.blocks = static_cast<int>(blocks_for(n));
  a.moment_arm = r.moment_arm_rows.data();
  a.weight_re = r.weighted_re.data();
  a.weight_im = r.weighted_im.data();
  a.active = r.active.data();
  a.active_count = static_cast<int>(r.active.size());
  a.stretch = r.stretch_rows.data();
  a.stiffness = r.stiffness_rows.data();
  a.damping = r.damping_rows.data();
  a.inverse_omega = omega != 0.0 ? 1.0 / omega : 0.0;
  a.z_source = z_source_rows.data();
  kernels().reflex(a);
  // The column layout (up to 8 DOFs) takes the same entries in its row order, when it has one.
  if (!z_columns_order.empty()) {
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index s = 0; s < n; ++s) {
        const Eigen::Index i = z_columns_order[static_cast<std::size_t>(s)];
        const std::size_t at = 8 * 3 * static_cast<std::size_t>(j) + static_cast<std::size_t>(s);
        z_source_columns[at] = source(0, i, j);
        z_source_columns[at + 16] = source(2, i, j);
      }
  }
}

void ResponseWorkspace::Impl::evaluate(double omega, RightHandSide rhs, Eigen::MatrixXcd& out) {
  if (reflex) close_loop(omega);
  const Eigen::Index columns = rhs == RightHandSide::identity ? n : m;
  const std::size_t zb = blocks_for(n), bb = blocks_for(columns);
  row_blocks = zb + std::max<std::size_t>(bb, 2);  // the small kernel's rows hold 16 columns of B
  if (out.rows() != n || out.cols() != columns) out.resize(n, columns);
  const bool apply_gains = rhs == RightHandSide::moment_arms_times_gains;

  // Up to 8 DOFs the kernel takes Z by columns, its rows in the order it tries (the last pivot
  // order), laid out again from the rows whenever that order has changed.
  if (n <= 8 && pivot_order_known && z_columns_order != pivot_rows) {
    z_columns_order = pivot_rows;
    z_source_columns.assign(8 * 3 * static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index s = 0; s < n; ++s) {
        const Eigen::Index i = pivot_rows[static_cast<std::size_t>(s)];
        const std::size_t at = 8 * 3 * static_cast<std::size_t>(j) + static_cast<std::size_t>(s);
        for (int part = 0; part < 3; ++part) z_source_columns[at + 8 * static_cast<std::size_t>(part)] = source(part, i, j);
      }
  }

  KernelArguments a;
  a.n = static_cast<int>(n);
  a.columns = static_cast<int>(columns);
  a.z_blocks = static_cast<int>(zb);
  a.rhs_blocks = static_cast<int>(bb);
  a.row_blocks = static_cast<int>(row_blocks);
  a.omega = omega;
  a.apply_gains = apply_gains;
  a.z_source = z_source_rows.data();
  a.z_columns = z_source_columns.data();
  a.rhs_source = (rhs == RightHandSide::identity ? identity_rows : moment_arm_rows).data();
  a.muscles = muscle_lanes.data();
  a.gains = gain_blocks.data();
  a.gains_out = gains.data();
  a.rows = rows.data();
  a.pivot_rows = pivot_rows.data();
  a.storage_rows = storage_rows.data();
  a.lower = lower.data();
  a.lower_stride = static_cast<int>(lower_stride);
  a.upper_by_columns = &upper_by_columns;
  a.pivot_inverse = pivot_inverse.data();
  a.out = out.data();
  kernels().evaluate(a, pivot_order_known);
  if (reflex && apply_gains)
    for (Eigen::Index k = 0; k < m; ++k) {
      out.col(k) *= command_factor(k);
      gains(k) *= command_factor(k);
    }

  pivot_order_known = true;
  omega_rad_s = omega;
  factorised = true;
  lu_current = false;
}

ResponseWorkspace::ResponseWorkspace(const LimbModel& model) : impl_(std::make_unique<Impl>()) { impl_->lay_out(model); }

ResponseWorkspace::~ResponseWorkspace() = default;
ResponseWorkspace::ResponseWorkspace(ResponseWorkspace&&) noexcept = default;
ResponseWorkspace& ResponseWorkspace::operator=(ResponseWorkspace&&) noexcept = default;

ResponseWorkspace::ResponseWorkspace(const ResponseWorkspace& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}

ResponseWorkspace& ResponseWorkspace::operator=(const ResponseWorkspace& other) {
  if (this == &other) return *this;
  if (!other.impl_) {
    impl_.reset();
  } else if (impl_) {
    *impl_ = *other.impl_;  // into the existing allocations
  } else {
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

void ResponseWorkspace::bind(const LimbModel& model) {
  if (!impl_) impl_ = std::make_unique<Impl>();  // a moved-from workspace
  impl_->lay_out(model);
}

void ResponseWorkspace::full(double omega, Eigen::MatrixXcd& out) {
  impl_->evaluate(omega, RightHandSide::moment_arms_times_gains, out);
}

void ResponseWorkspace::force(double omega, Eigen::MatrixXcd& out) { impl_->evaluate(omega, RightHandSide::moment_arms, out); }

void ResponseWorkspace::impedance(double omega, Eigen::MatrixXcd& out) { impl_->evaluate(omega, RightHandSide::identity, out); }

const Eigen::VectorXcd& ResponseWorkspace::last_excitation_gains() const { return impl_->gains; }

namespace {

// The factors of the last evaluation as the kernel left them: P Z = L U.
struct Factors {
  const ResponseWorkspace::Impl& s;
  std::size_t row_doubles;
  static std::size_t step(Eigen::Index k) { return static_cast<std::size_t>(k); }
  Complex u(Eigen::Index k, Eigen::Index j) const {
    const std::size_t at = s.upper_by_columns ? 2 * step(j) * row_doubles + step(k)
                                              : 2 * static_cast<std::size_t>(s.storage_rows[step(k)]) * row_doubles + step(j);
    return Complex(s.rows[at], s.rows[at + row_doubles]);
  }
  Complex l(Eigen::Index k, Eigen::Index j) const {  // step j's multiplier of step k's row
    const std::size_t at = 2 * step(j) * s.lower_stride + static_cast<std::size_t>(s.storage_rows[step(k)]);
    return Complex(s.lower[at], s.lower[at + s.lower_stride]);
  }
  Complex inverse(Eigen::Index k) const { return Complex(s.pivot_inverse[2 * step(k)], s.pivot_inverse[2 * step(k) + 1]); }
  Eigen::Index pivot(Eigen::Index k) const { return s.pivot_rows[step(k)]; }
};

}  // namespace

const ResponseWorkspace::Impl& ResponseWorkspace::factorised_impl(const Eigen::MatrixXcd& rhs, const char* who) const {
  const Impl& s = *impl_;
  if (!s.factorised) throw std::logic_error(std::string("ResponseWorkspace::") + who + " before full(), force() or impedance()");
  if (rhs.rows() != s.n) throw std::logic_error(std::string("ResponseWorkspace::") + who + ": the right-hand side needs one row per DOF");
  return s;
}

void ResponseWorkspace::solve(const Eigen::MatrixXcd& rhs, Eigen::MatrixXcd& out) const {
  const Factors f{factorised_impl(rhs, "solve"), 8 * impl_->row_blocks};
  const Eigen::Index n = impl_->n;
  Eigen::MatrixXcd x(n, rhs.cols());  // rhs and out may be the same matrix
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    // L y = P b ...
    for (Eigen::Index k = 0; k < n; ++k) {
      Complex y = rhs(f.pivot(k), c);
      for (Eigen::Index j = 0; j < k; ++j) y -= f.l(k, j) * x(j, c);
      x(k, c) = y;
    }
    // ... then U x = y.
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      Complex sum = x(k, c);
      for (Eigen::Index j = k + 1; j < n; ++j) sum -= f.u(k, j) * x(j, c);
      x(k, c) = sum * f.inverse(k);
    }
  }
  out = std::move(x);
}

void ResponseWorkspace::solve_transposed(const Eigen::MatrixXcd& rhs, Eigen::MatrixXcd& out) const {
  const Factors f{factorised_impl(rhs, "solve_transposed"), 8 * impl_->row_blocks};
  const Eigen::Index n = impl_->n;
  Eigen::MatrixXcd v(n, rhs.cols()), x(n, rhs.cols());
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    // Z^T = U^T L^T P: U^T v = b ...
    for (Eigen::Index k = 0; k < n; ++k) {
      Complex sum = rhs(k, c);
      for (Eigen::Index j = 0; j < k; ++j) sum -= f.u(j, k) * v(j, c);
      v(k, c) = sum * f.inverse(k);
    }
    // ... L^T w = v (in v) ...
    for (Eigen::Index k = n - 1; k >= 0; --k)
      for (Eigen::Index j = k + 1; j < n; ++j) v(k, c) -= f.l(j, k) * v(j, c);
    // ... x = P^T w.
    for (Eigen::Index k = 0; k < n; ++k) x(f.pivot(k), c) = v(k, c);
  }
  out = std::move(x);
}

const Eigen::PartialPivLU<Eigen::MatrixXcd>& ResponseWorkspace::lu() const {
  Impl& s = *impl_;
  if (!s.factorised) throw std::logic_error("ResponseWorkspace::lu before full(), force() or impedance()");
  if (!s.lu_current) {
    // Z = K - w^2 I + j w D from the layout, entry by entry as dynamic_stiffness() forms it.
    const double w = s.omega_rad_s, w2 = w * w;
    Eigen::MatrixXcd z(s.n, s.n);
    for (Eigen::Index j = 0; j < s.n; ++j)
      for (Eigen::Index i = 0; i < s.n; ++i) z(i, j) = Complex(s.source(0, i, j) - w2 * s.source(1, i, j), w * s.source(2, i, j));
    s.lu.compute(z);
    s.lu_current = true;
  }
  return s.lu;
}

Eigen::MatrixXcd transfer_matrix(const LimbModel& model, double frequency_hz, Submodel submodel) {
  const double w = angular_frequency(frequency_hz);
  Eigen::MatrixXcd out;
  switch (submodel) {
    case Submodel::excitation: return excitation_gains(model, w).asDiagonal();
    case Submodel::geometry: return model.moment_arm_m.cast<Complex>();
    case Submodel::impedance: ResponseWorkspace(model).impedance(w, out); return out;
    case Submodel::force: ResponseWorkspace(model).force(w, out); return out;
    case Submodel::full: ResponseWorkspace(model).full(w, out); return out;
    case Submodel::loop: return loop_transfer(model, w);
    case Submodel::sensitivity: return loop_sensitivity(model, w);
  }
  return out;
}

FrequencySweep sweep(const LimbModel& model, const std::vector<double>& frequencies_hz, Submodel submodel) {
  FrequencySweep s;
  s.submodel = submodel;
  s.frequencies_hz = frequencies_hz;
  s.values.resize(frequencies_hz.size());
  if (submodel == Submodel::full) {
    std::vector<double> omegas;
    omegas.reserve(frequencies_hz.size());
    for (double hz : frequencies_hz) omegas.push_back(angular_frequency(hz));
    ResponseBatch(model).full(omegas, s.values);
    return s;
  }
  ResponseWorkspace ws(model);
  for (std::size_t f = 0; f < frequencies_hz.size(); ++f) {
    const double w = angular_frequency(frequencies_hz[f]);
    switch (submodel) {
      case Submodel::full: break;  // computed above, a batch of frequencies at a time
      case Submodel::force: ws.force(w, s.values[f]); break;
      case Submodel::impedance: ws.impedance(w, s.values[f]); break;
      case Submodel::excitation: s.values[f] = excitation_gains(model, w).asDiagonal(); break;
      case Submodel::geometry: s.values[f] = model.moment_arm_m.cast<Complex>(); break;
      case Submodel::loop: s.values[f] = loop_transfer(model, w); break;
      case Submodel::sensitivity: s.values[f] = loop_sensitivity(model, w); break;
    }
  }
  return s;
}

MagnitudePhase magnitude_phase(const FrequencySweep& s) {
  MagnitudePhase out;
  const std::size_t nf = s.values.size();
  out.magnitude.resize(nf);
  out.phase_deg.resize(nf);
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (std::size_t f = 0; f < nf; ++f) {
    out.magnitude[f] = s.values[f].cwiseAbs();
    Eigen::MatrixXd wrapped = s.values[f].unaryExpr([](const Complex& c) { return std::arg(c); }) * deg;
    if (f == 0) {
      out.phase_deg[f] = wrapped;
      continue;
    }
    // Unwrap: choose the 360-degree multiple closest to the previous frequency's phase.
    const Eigen::MatrixXd& prev = out.phase_deg[f - 1];
    out.phase_deg[f] = wrapped + 360.0 * ((prev - wrapped) / 360.0).array().round().matrix();
  }
  return out;
}

}  // namespace tremor
