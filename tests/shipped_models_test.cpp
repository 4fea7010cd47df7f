// The shipped parameter sets (problems/models/*.json): they load, they hold the paper's names,
// forces and time constants, and they show the properties the papers report.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/time_domain.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace tremor;

namespace {

LimbModel published_default_model() { return load_model(test::source_path("problems/models/corie2019_default.json")); }

}  // namespace

TEST_CASE("every shipped model file loads, with the paper's DOF, muscles, forces and time constants", "[shipped]") {
  const auto files = test::shipped_model_files();
  std::vector<std::string> stems;
  for (const auto& f : files) stems.push_back(std::filesystem::path(f).stem().string());
  for (const char* expected : {"corie2019_default", "lab_posture_1", "lab_posture_2", "lab_posture_3", "lab_posture_4",
                               "average_posture_1", "average_posture_2", "average_posture_3", "average_posture_4",
                               "average_posture_5", "average_posture_6", "average_posture_7"})
    CHECK(std::count(stems.begin(), stems.end(), expected) == 1);

  // Peak forces of the 50th percentile male (Corie & Charles 2019), N.
  const double peak_force[15] = {1218.9, 1103.5, 201.6, 658.3, 525.1, 316.8, 771.8, 717.5,
                                 1177.4, 276.0,  557.2, 407.9, 479.8, 589.8, 192.9};
  for (std::size_t f = 0; f < files.size(); ++f) {
    INFO(files[f]);
    const LimbModel m = load_model(files[f]);
    CHECK(m.name == stems[f]);
    CHECK_FALSE(m.provenance.empty());
    CHECK(m.dof_names == test::paper_dof_names());
    CHECK(m.muscle_names() == test::paper_muscle_names());
    for (std::size_t k = 0; k < 15; ++k) {
      CHECK(m.muscles[k].peak_force_n == peak_force[k]);
      CHECK(m.muscles[k].t1_s == 0.030);
      CHECK(m.muscles[k].t2_s == 0.040);
    }
    CHECK(m.moment_arm_m.rows() == 7);
    CHECK(m.moment_arm_m.cols() == 15);
    // I, D, K symmetric (the averaged postures' I to round-off, 2e-16 relative), and positive
    // definite, D and K too.
    for (const Eigen::MatrixXd* a : {&m.inertia, &m.damping, &m.stiffness}) {
      CHECK((*a - a->transpose()).cwiseAbs().maxCoeff() <= 1e-15 * a->cwiseAbs().maxCoeff());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(*a).eigenvalues().minCoeff() > 0);
    }
    // M is block structured: the elbow, forearm and wrist muscles (columns 7-14) have no moment
    // arm at the shoulder, and the shoulder-only muscles (DELT1-3, PECM2) none at forearm and wrist.
    CHECK(m.moment_arm_m.block(0, 7, 3, 8).cwiseAbs().maxCoeff() == 0.0);
    CHECK(m.moment_arm_m.block(4, 0, 3, 4).cwiseAbs().maxCoeff() == 0.0);
    if (m.posture_rad.size() != 0) CHECK(m.posture_rad.size() == 7);
    if (m.hand_jacobian) {
      CHECK(m.hand_jacobian->rows() == 6);
      CHECK(m.hand_jacobian->cols() == 7);
    }
  }
}

TEST_CASE("the averaged postures carry posture and hand Jacobian; the default is elbow at 90 deg, forearm mid",
          "[shipped]") {
  for (int p = 1; p <= 7; ++p) {
    const LimbModel m = load_model(test::source_path("problems/models/average_posture_" + std::to_string(p) + ".json"));
    INFO(m.name);
    CHECK(m.posture_rad.size() == 7);
    REQUIRE(m.hand_jacobian.has_value());
    CHECK(m.hand_jacobian->cwiseAbs().maxCoeff() > 0.1);
  }
  const LimbModel d = published_default_model();
  REQUIRE(d.posture_rad.size() == 7);
  const double half_pi = 1.5707963267948966;
  CHECK(d.posture_rad(d.dof_index("EFE")) == Approx(half_pi).epsilon(1e-15));
  CHECK(d.posture_rad(d.dof_index("FPS")) == Approx(half_pi).epsilon(1e-15));
  for (const char* dof : {"SFE", "SAA", "SIER", "WFE", "WRUD"}) CHECK(d.posture_rad(d.dof_index(dof)) == 0.0);
}

TEST_CASE("reciprocity: the impedance block G3 is symmetric on every shipped model", "[shipped][response]") {
  for (const auto& file : test::shipped_model_files()) {
    const LimbModel m = load_model(file);
    for (double f : {0.0, 0.7, 2.0, 5.0, 8.0, 12.0}) {
      INFO(file << " at " << f << " Hz");
      const Eigen::MatrixXcd g3 = transfer_matrix(m, f, Submodel::impedance);
      const double asym = (g3 - g3.transpose()).cwiseAbs().maxCoeff() / g3.cwiseAbs().maxCoeff();
      CHECK(asym < 1e-13);
      // Coupling is real: the off-diagonal part is not negligible.
      Eigen::MatrixXcd off = g3;
      off.diagonal().setZero();
      CHECK(off.cwiseAbs().maxCoeff() > 0.05 * g3.cwiseAbs().maxCoeff());
    }
  }
  // A non-reciprocal system (asymmetric D, built here without validate()) is not symmetric.
  LimbModel m = test::two_dof_model();
  m.damping(0, 1) = 0.1;
  const Eigen::MatrixXcd g3 = transfer_matrix(m, 2.0, Submodel::impedance);
  CHECK(std::abs(g3(0, 1) - g3(1, 0)) > 1e-3 * g3.cwiseAbs().maxCoeff());
}

TEST_CASE("default posture: the SFE row of M is near zero and SFE moves only by coupling", "[shipped][response]") {
  const LimbModel m = published_default_model();
  const Eigen::Index sfe = m.dof_index("SFE");
  const double sfe_arm = m.moment_arm_m.row(sfe).cwiseAbs().maxCoeff();
  double other_rows = 1e300;
  for (Eigen::Index i = 0; i < m.dof_count(); ++i)
    if (i != sfe) other_rows = std::min(other_rows, m.moment_arm_m.row(i).cwiseAbs().maxCoeff());
  INFO("largest |M| in the SFE row " << sfe_arm << " m, smallest row maximum elsewhere " << other_rows << " m");
  CHECK(sfe_arm == Approx(3.90675e-5).epsilon(1e-12));  // DELT1, 0.04 mm
  CHECK(other_rows == Approx(0.00961).epsilon(1e-12));  // SIER's largest (PECM2); the others reach 1.5-8 cm
  CHECK(sfe_arm < 5e-3 * other_rows);

  // G_force = Z^-1 M: SFE's row splits into its own torque [Z^-1]_00 M_0k and what the other DOF's
  // torques bring through the coupled impedance. The own share is at most 15% over 4-12 Hz
  // (DELT1; 10.1% at 8 Hz).
  for (double f : {4.0, 8.0, 12.0}) {
    const Eigen::MatrixXcd zinv = dynamic_stiffness(m, angular_frequency(f)).inverse();
    const Eigen::MatrixXcd gf = transfer_matrix(m, f, Submodel::force);
    REQUIRE(test::max_relative_difference(gf, zinv * m.moment_arm_m.cast<Complex>(), 1e-12 * gf.cwiseAbs().maxCoeff()) < 1e-10);
    double worst_share = 0;
    for (Eigen::Index k = 0; k < m.muscle_count(); ++k) {
      const double own = std::abs(zinv(sfe, sfe) * m.moment_arm_m(sfe, k));
      worst_share = std::max(worst_share, own / std::abs(gf(sfe, k)));
    }
    INFO(f << " Hz: largest share of SFE's own torque " << worst_share);
    CHECK(worst_share < 0.16);
    if (f == 8.0) CHECK(worst_share == Approx(0.1014).margin(1e-4));
    // Elbow and wrist muscles (no SFE moment arm at all) still move SFE, through coupling.
    CHECK(std::abs(gf(sfe, m.muscle_index("BRD"))) > 0.2 * gf.row(sfe).cwiseAbs().maxCoeff());
  }
  // In the lab and averaged P1 postures (the same posture) the SFE row is exactly zero, so that
  // row of G_force is pure coupling: it vanishes when the coupling of I, D and K is removed.
  for (const char* name : {"lab_posture_1", "average_posture_1"}) {
    LimbModel p = load_model(test::source_path(std::string("problems/models/") + name + ".json"));
    INFO(name);
    CHECK(p.moment_arm_m.row(sfe).cwiseAbs().maxCoeff() == 0.0);
    CHECK(transfer_matrix(p, 8.0, Submodel::force).row(sfe).cwiseAbs().minCoeff() > 0);
    p.inertia = Eigen::MatrixXd(p.inertia.diagonal().asDiagonal());
    p.damping = Eigen::MatrixXd(p.damping.diagonal().asDiagonal());
    p.stiffness = Eigen::MatrixXd(p.stiffness.diagonal().asDiagonal());
    CHECK(transfer_matrix(p, 8.0, Submodel::force).row(sfe).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("default model: resonance peaks below 4 Hz, natural frequencies below 12 Hz", "[shipped][modes]") {
  const LimbModel m = published_default_model();
  const Eigen::MatrixXd res = resonance_frequencies(m);
  INFO("resonance (Hz)\n" << res);
  // Every pair peaks below the 4-12 Hz tremor band (the paper's finding); the highest is
  // BIClong -> WFE at 3.10 Hz, the lowest non-zero peaks sit at the slowest mode, 0.6 Hz.
  CHECK(res.maxCoeff() < 4.0);
  Eigen::Index imax = 0, kmax = 0;
  CHECK(res.maxCoeff(&imax, &kmax) == Approx(3.1000).margin(5e-4));
  CHECK(m.dof_names[static_cast<std::size_t>(imax)] == "WFE");
  CHECK(m.muscles[static_cast<std::size_t>(kmax)].name == "BIClong");
  double lowest = 1e9;
  for (Eigen::Index i = 0; i < res.rows(); ++i)
    for (Eigen::Index k = 0; k < res.cols(); ++k)
      if (res(i, k) > 0) lowest = std::min(lowest, res(i, k));
  CHECK(lowest == Approx(0.5924).margin(5e-4));
  // The force and impedance submodels peak below 3.3 Hz as well.
  CHECK(resonance_frequencies(m, Submodel::force).maxCoeff() == Approx(3.2427).margin(5e-4));
  const Eigen::MatrixXd imp = resonance_frequencies(m, Submodel::impedance);
  CHECK(imp.maxCoeff() == Approx(2.9846).margin(5e-4));
  CHECK((imp - imp.transpose()).cwiseAbs().maxCoeff() < 1e-5);  // reciprocity of G3 again

  const ImpedanceModes md = impedance_modes(m);
  INFO("natural frequencies (Hz) " << md.natural_frequencies_hz.transpose() << "\ndamping ratios "
                                   << md.damping_ratios.transpose());
  REQUIRE(md.poles.size() == 7);  // seven underdamped modes
  CHECK(md.natural_frequencies_hz.maxCoeff() < 12.0);
  const double fn[7] = {0.6676, 1.0787, 1.6325, 1.8976, 3.0498, 4.5633, 8.4993};
  const double zeta[7] = {0.1467, 0.2350, 0.3133, 0.3982, 0.2696, 0.5383, 0.8400};
  for (int r = 0; r < 7; ++r) {
    CHECK(md.natural_frequencies_hz(r) == Approx(fn[r]).margin(1e-4));
    CHECK(md.damping_ratios(r) == Approx(zeta[r]).margin(1e-4));
  }
  // The slowest decay, -Re of the slowest mode: 0.6155 1/s.
  CHECK(slowest_decay_rate(m) == Approx(0.61554).margin(1e-5));
}

TEST_CASE("default model, uniform input: tremor grows proximal to distal and lands distally", "[shipped][response]") {
  // Principle 4 of the paper: with equal activity in every muscle, the per-DOF sums of |G_ik| at
  // 8 Hz increase from SFE to WRUD, and every muscle's largest tremor is in FPS, WFE or WRUD
  // throughout 4-12 Hz.
  const LimbModel m = published_default_model();
  const Eigen::MatrixXd g8 = transfer_matrix(m, 8.0).cwiseAbs();
  const Eigen::VectorXd rows = g8.rowwise().sum();
  INFO("row sums of |G| at 8 Hz (rad/a.u.) " << rows.transpose());
  for (Eigen::Index i = 0; i + 1 < rows.size(); ++i) CHECK(rows(i) < rows(i + 1));
  CHECK(rows(0) == Approx(0.08283).epsilon(1e-3));
  CHECK(rows(6) == Approx(2.3324).epsilon(1e-3));
  CHECK(rows(6) / rows(0) > 25.0);
  const Eigen::Index fps = m.dof_index("FPS");
  for (double f : frequency_grid(4.0, 12.0, 0.5)) {
    const Eigen::MatrixXd g = transfer_matrix(m, f).cwiseAbs();
    for (Eigen::Index k = 0; k < m.muscle_count(); ++k) {
      Eigen::Index where = 0;
      g.col(k).maxCoeff(&where);
      INFO(f << " Hz, muscle " << m.muscles[static_cast<std::size_t>(k)].name);
      CHECK(where >= fps);
    }
  }
}

TEST_CASE("default model: impulse settling times shrink proximal to distal", "[shipped][time]") {
  const LimbModel m = published_default_model();
  const ImpulseResponses ir = impulse_responses(m);
  REQUIRE(ir.settling_time_s.allFinite());
  const Eigen::VectorXd mean = ir.settling_time_s.rowwise().mean();
  INFO("mean settling time per DOF (s) " << mean.transpose());
  const double shoulder = mean.head(3).mean(), distal = mean.tail(3).mean();
  CHECK(shoulder == Approx(4.907).margin(0.01));
  CHECK(distal == Approx(2.435).margin(0.01));
  CHECK(mean(m.dof_index("SAA")) > mean(m.dof_index("EFE")));
  // Every settling time lies within the record; the fastest pair settles in 0.37 s.
  CHECK(ir.settling_time_s.maxCoeff() < ir.time_s(ir.time_s.size() - 1));
  CHECK(ir.settling_time_s.minCoeff() > 0.3);
}
