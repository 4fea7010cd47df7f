// G(jw) of a one-DOF, one-muscle model through the installed tremor::response, against the
// closed form G = M C / ((K - w^2 I + j w D)(1 + j w t1)(1 + j w t2)).
#include "tremor/response/frequency_response.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

int main() {
  tremor::LimbModel model;
  model.name = "one joint";
  model.dof_names = {"J"};
  model.muscles = {{"M", 0.03, 0.04, 100.0}};
  model.moment_arm_m = Eigen::MatrixXd::Constant(1, 1, 0.02);
  model.inertia = Eigen::MatrixXd::Constant(1, 1, 0.01);
  model.damping = Eigen::MatrixXd::Constant(1, 1, 0.1);
  model.stiffness = Eigen::MatrixXd::Constant(1, 1, 2.0);
  tremor::validate(model);
  const double f = 8.0, w = tremor::angular_frequency(f);
  const std::complex<double> j(0, 1);
  const std::complex<double> expected = 0.02 * 100.0 / ((2.0 - w * w * 0.01 + j * w * 0.1) * (1.0 + j * w * 0.03) * (1.0 + j * w * 0.04));
  const std::complex<double> g = tremor::transfer_matrix(model, f)(0, 0);
  const double error = std::abs(g - expected) / std::abs(expected);
  std::printf("G(j 2pi 8 Hz) = %.6e %+.6ej, relative error %.1e\n", g.real(), g.imag(), error);
  return error < 1e-12 ? 0 : 1;
}
