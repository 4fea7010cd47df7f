// The reflex loop (issue "reflex loop"): the closed-loop G with exact delays, checked against a
// closed form, the muscle-space route without push-through, and the open-loop model at zero gain.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/reflex_loop.hpp"
#include "tremor/response/response_batch.hpp"

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <cmath>
#include <complex>

using namespace tremor;

namespace {

LimbModel lab_posture(int i) { return load_model(test::source_path("problems/models/lab_posture_" + std::to_string(i) + ".json")); }

}  // namespace

TEST_CASE("the lab postures carry the source's feedback parameters, in milliseconds and the models' muscle order", "[reflex]") {
  const LimbModel m = lab_posture(1);
  REQUIRE(m.feedback);
  const ReflexFeedback& f = *m.feedback;
  CHECK_FALSE(f.closed);
  CHECK(f.spindle_scale == 0.0);
  const Eigen::Index fcu = m.muscle_index("FCU"), ecr = m.muscle_index("ECR");
  CHECK(f.spindle_gains(fcu, fcu) == Approx(2.5587));
  CHECK(f.spindle_gains(m.muscle_index("DELT1"), ecr) == Approx(0.38));
  CHECK(f.afferent_delay_s(fcu) == Approx(0.02017996285 + 0.00075));
  CHECK(f.efferent_delay_s(m.muscle_index("DELT1")) == Approx(0.01630949865 + 0.00075));
  CHECK(f.gto_extra_delay_s == Approx(0.0025));
  for (int i = 2; i <= 4; ++i) CHECK(lab_posture(i).feedback->spindle_gains == f.spindle_gains);
  // The model file round-trips with its feedback.
  const LimbModel back = parse_model(model_to_json(m), "round trip");
  REQUIRE(back.feedback);
  CHECK(back.feedback->efferent_s.isApprox(f.efferent_s, 1e-14));
  CHECK(back.feedback->spindle_gains == f.spindle_gains);
}

TEST_CASE("a feedback block is validated: sizes, finite values, delays not negative", "[reflex]") {
  LimbModel m = lab_posture(1);
  m.feedback->afferent_s(3) = -0.001;
  CHECK(test::message_of<ModelError>([&] { validate(m); }) ==
        "/feedback/afferent_ms/3: expected a non-negative delay (ms), found -1");
  m = lab_posture(1);
  m.feedback->spindle_gains.resize(14, 15);
  CHECK(test::message_of<ModelError>([&] { validate(m); }) ==
        "/feedback/spindle_gains: expected a muscle x muscle matrix of size 15x15, found size 14x15");
  m = lab_posture(1);
  m.feedback->spindle_scale = std::nan("");
  CHECK(test::message_of<ModelError>([&] { validate(m); }).rfind("/feedback/spindle_scale: expected a non-negative", 0) == 0);
}

TEST_CASE("closed loop at zero spindle and tendon-organ gain is the open-loop model to rounding", "[reflex][response]") {
  const LimbModel open = lab_posture(1);
  const LimbModel closed = with_loop(open, true, 0.0, 0.0);
  for (double hz : {0.0, 0.5, 4.0, 5.25, 12.0, 40.0}) {
    const double w = angular_frequency(hz);
    for (Submodel sm : {Submodel::full, Submodel::force, Submodel::impedance, Submodel::excitation})
      CHECK(test::max_relative_difference(transfer_matrix(closed, hz, sm), transfer_matrix(open, hz, sm), 1e-300) < 1e-13);
    CHECK(loop_transfer(closed, w).norm() == 0.0);
  }
}

TEST_CASE("the push-through closed loop (7 x 7) equals the muscle-space loop (15 x 15) with exact delays", "[reflex][response]") {
  for (int posture : {1, 3}) {
    for (CommandEntry entry : {CommandEntry::muscle, CommandEntry::spinal_cord}) {
      LimbModel m = with_loop(lab_posture(posture), true, 0.3, 1.0);
      m.feedback->command = entry;
      ResponseWorkspace ws(m);
      Eigen::MatrixXcd g;
      std::vector<double> omegas;
      for (double hz : {0.0, 1.0, 4.5, 6.0, 9.5, 12.0, 30.0}) {
        const double w = angular_frequency(hz);
        omegas.push_back(w);
        ws.full(w, g);
        const Eigen::MatrixXcd reference = closed_loop_by_muscles(m, w);
        CHECK((g - reference).norm() <= 1e-11 * reference.norm());
        // G = G3_cl G2 G1_cl, each closed-loop submodel from its own call.
        const Eigen::MatrixXcd product = transfer_matrix(m, hz, Submodel::impedance) * m.moment_arm_m.cast<Complex>() *
                                         transfer_matrix(m, hz, Submodel::excitation);
        CHECK((product - reference).norm() <= 1e-11 * reference.norm());
      }
      // The batch (a sweep) closes the loop too.
      std::vector<Eigen::MatrixXcd> batch;
      ResponseBatch(m).full(omegas, batch);
      for (std::size_t f = 0; f < omegas.size(); ++f) {
        const Eigen::MatrixXcd reference = closed_loop_by_muscles(m, omegas[f]);
        CHECK((batch[f] - reference).norm() <= 1e-11 * reference.norm());
      }
    }
  }
}

TEST_CASE("one DOF, one muscle: the closed-loop G has its closed form", "[reflex][response]") {
  const double te = 0.008, ta = 0.012, tc = 0.002, tg = 0.0025, kp = 40.0, s = 0.7;
  LimbModel m = with_loop(test::one_dof_reflex_model(s, te, ta, tc, tg), true, kp, 1.0);
  REQUIRE_NOTHROW(validate(m));
  const double i = m.inertia(0, 0), d = m.damping(0, 0), k = m.stiffness(0, 0), r = m.moment_arm_m(0, 0);
  const double c = m.muscles[0].peak_force_n;
  for (double hz : {0.0, 3.0, 7.0, 15.0}) {
    const double w = angular_frequency(hz);
    const Complex jw(0.0, w);
    const Complex h = 1.0 / ((1.0 + jw * 0.03) * (1.0 + jw * 0.04));
    const double eff = te + tc / 2, aff = ta + tc / 2;
    const Complex tendon = 1.0 + 1.27 * h * std::exp(-jw * (eff + aff + tg));
    const Complex spindle = h * std::exp(-jw * (eff + aff)) * (kp + 0.1 * kp * jw) / tendon;
    const Complex expected = r * c * h / tendon / (k - w * w * i + jw * d + r * c * spindle * s * r);
    CHECK(std::abs(transfer_matrix(m, hz)(0, 0) - expected) <= 1e-13 * std::abs(expected));
  }
}

TEST_CASE("the loop transfer and the sensitivity: (I + L) S = I, and Z_cl = Z (I + L)", "[reflex][response]") {
  const LimbModel m = with_loop(lab_posture(2), true, 0.25, 1.0);
  for (double hz : {0.0, 5.0, 11.0}) {
    const double w = angular_frequency(hz);
    const Eigen::MatrixXcd l = loop_transfer(m, w), sens = loop_sensitivity(m, w);
    const Eigen::MatrixXcd eye = Eigen::MatrixXcd::Identity(7, 7);
    CHECK(((eye + l) * sens - eye).norm() < 1e-10);
    Eigen::MatrixXcd g3;
    ResponseWorkspace(m).impedance(w, g3);
    CHECK((g3 * dynamic_stiffness(m, w) * (eye + l) - eye).norm() < 1e-10);
  }
}

TEST_CASE("solve_transposed solves with Z^T by the closed loop's factorisation (Z not symmetric)", "[reflex][response]") {
  const LimbModel m = with_loop(lab_posture(1), true, 0.4, 1.0);
  ResponseWorkspace ws(m);
  Eigen::MatrixXcd g, x;
  const double w = angular_frequency(6.0);
  ws.impedance(w, g);  // Z_cl^-1
  const Eigen::MatrixXcd z = g.inverse();
  REQUIRE((z - z.transpose()).norm() > 1e-3 * z.norm());  // the reflexes make it unsymmetric
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(7, 3);
  ws.solve_transposed(b, x);
  CHECK((z.transpose() * x - b).norm() < 1e-10 * b.norm());
  ws.solve(b, x);
  CHECK((z * x - b).norm() < 1e-10 * b.norm());
}
