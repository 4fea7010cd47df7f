// Subcommand derive-jacobian: a hand Jacobian for a model that ships none, from the joint axes of
// another model in the same posture and the segment lengths (see tremor/model/kinematics.hpp).
#include "cli_common.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/model/kinematics.hpp"
#include "tremor/report/files.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace tremor::cli {

namespace {

/// Shortest text that reads back as the same double (0.2853, not 0.28529999999999998).
std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

std::string joined(const Eigen::VectorXd& q) {
  std::string text;
  for (Eigen::Index i = 0; i < q.size(); ++i) text += (i == 0 ? "" : ", ") + shortest(q(i));
  return "[" + text + "]";
}

}  // namespace

Command add_derive_jacobian(CLI::App& app) {
  struct Opts {
    std::string model, axes_from, out;
    UpperLimbLengths lengths;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "derive-jacobian",
      "Derive the 6 x 7 hand Jacobian of a model from the kinematic chain: joint axes from the angular rows\n"
      "of another model's hand Jacobian in the same posture, joint positions from the segment lengths.\n"
      "Writes a copy of the model with hand_jacobian, hand_jacobian_provenance and segment_lengths_m set.");
  sub->add_option("--model", o->model, "Limb-model JSON file that receives the Jacobian")->required();
  sub->add_option("--axes-from", o->axes_from, "Limb-model JSON file in the same posture whose hand Jacobian gives the axes")
      ->required();
  sub->add_option("--upper-arm", o->lengths.upper_arm_m, "Shoulder centre to elbow (m)")
      ->capture_default_str()->check(positive_number("a positive length (m)"));
  sub->add_option("--forearm", o->lengths.forearm_m, "Elbow to wrist (m)")->capture_default_str()->check(positive_number("a positive length (m)"));
  sub->add_option("--hand", o->lengths.wrist_to_hand_m, "Wrist to hand centre of mass (m)")
      ->capture_default_str()->check(positive_number("a positive length (m)"));
  sub->add_option("--out", o->out, "Output model file (may be the --model file itself)")->required();
  return {sub, [o]() {
            LimbModel model = load_model(o->model);
            const LimbModel source = load_model(o->axes_from);
            if (model.dof_names != upper_limb_dof_names())
              throw InputError(o->model, "/dofs", "the upper-limb DOFs " + joined(upper_limb_dof_names()),
                               joined(model.dof_names));
            if (source.dof_names != model.dof_names)
              throw InputError(o->axes_from, "/dofs", "the DOF names of " + o->model + " (" + joined(model.dof_names) + ")",
                               joined(source.dof_names));
            if (!source.hand_jacobian)
              throw InputError(o->axes_from, "/hand_jacobian", "a hand Jacobian whose angular rows give the joint axes",
                               "none");
            if (model.posture_rad.size() > 0 && source.posture_rad.size() > 0 &&
                (model.posture_rad - source.posture_rad).cwiseAbs().maxCoeff() > 1e-9)
              throw InputError(o->axes_from, "/posture_rad", "the posture of " + o->model + " " + joined(model.posture_rad),
                               joined(source.posture_rad));
            const Eigen::Matrix3Xd axes = source.hand_jacobian->bottomRows(3);
            try {
              model.hand_jacobian = upper_limb_hand_jacobian(axes, o->lengths);
            } catch (const std::invalid_argument& e) {
              throw InputError(o->axes_from, "/hand_jacobian", "angular rows usable as joint axes", e.what());
            }
            const UpperLimbLengths& l = o->lengths;
            model.hand_jacobian_provenance =
                "Derived from the kinematic chain by tremor derive-jacobian, not taken from a source. Angular rows 4-6 "
                "(joint axes) copied from the hand Jacobian of " + source.name + " (" + o->axes_from +
                "), which is in the same posture. Linear rows 1-3: column i = axis_i x (p_hand - p_joint_i), with "
                "SFE, SAA and SIER at the shoulder centre, EFE and FPS at the elbow, WFE and WRUD at the wrist and "
                "the hand point at wrist + wrist-to-hand; segment directions upper arm = -axis(SIER), forearm = "
                "-axis(FPS), hand = axis(WRUD) x axis(WFE) (the rule that reproduces all seven averaged-posture "
                "Jacobians); lengths upper arm " + shortest(l.upper_arm_m) + " m, forearm " + shortest(l.forearm_m) +
                " m, wrist to hand centre of mass " + shortest(l.wrist_to_hand_m) +
                " m. Frame: right arm, origin at the shoulder centre, x forward, y up, z lateral. Command: tremor "
                "derive-jacobian --model " + o->model + " --axes-from " + o->axes_from + " --upper-arm " +
                shortest(l.upper_arm_m) + " --forearm " + shortest(l.forearm_m) + " --hand " +
                shortest(l.wrist_to_hand_m) + " --out " + o->out;
            model.segment_lengths = l;  // the lengths that built the Jacobian, so that devices can be placed on it
            write_file_atomically(o->out, model_to_json(model));
            return 0;
          }};
}

}  // namespace tremor::cli
