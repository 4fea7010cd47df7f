#include "tremor/report/core_outputs.hpp"

#include "tremor/report/files.hpp"
#include "json_writer.hpp"

#include <cmath>

namespace tremor {

using report_detail::to_json;
using report_detail::number_json;
using ojson = report_detail::Json;

std::string response_json(const LimbModel& model, const FrequencySweep& s) {
  const MagnitudePhase mp = magnitude_phase(s);
  ojson j;
  j["model"] = model.name;
  j["submodel"] = to_string(s.submodel);
  j["dofs"] = output_names(model, s.submodel);
  j["muscles"] = input_names(model, s.submodel);
  j["frequencies_hz"] = s.frequencies_hz;
  ojson mag = ojson::array(), ph = ojson::array(), re = ojson::array(), im = ojson::array();
  for (std::size_t f = 0; f < s.values.size(); ++f) {
    mag.push_back(to_json(mp.magnitude[f]));
    ph.push_back(to_json(mp.phase_deg[f]));
    re.push_back(to_json(Eigen::MatrixXd(s.values[f].real())));
    im.push_back(to_json(Eigen::MatrixXd(s.values[f].imag())));
  }
  j["magnitude"] = std::move(mag);
  j["phase_deg"] = std::move(ph);
  j["real"] = std::move(re);
  j["imag"] = std::move(im);
  return j.dump(1) + "\n";
}

std::string response_csv(const LimbModel& model, const FrequencySweep& s) {
  const MagnitudePhase mp = magnitude_phase(s);
  const auto outs = output_names(model, s.submodel);
  const auto ins = input_names(model, s.submodel);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < s.values.size(); ++f)
    for (Eigen::Index i = 0; i < s.values[f].rows(); ++i)
      for (Eigen::Index k = 0; k < s.values[f].cols(); ++k)
        rows.push_back({format_number(s.frequencies_hz[f]), outs[static_cast<std::size_t>(i)], ins[static_cast<std::size_t>(k)],
                        format_number(mp.magnitude[f](i, k)), format_number(mp.phase_deg[f](i, k)),
                        format_number(s.values[f](i, k).real()), format_number(s.values[f](i, k).imag())});
  return csv_table({"frequency_hz", "output", "input", "magnitude", "phase_deg", "real", "imag"}, rows);
}

std::string modes_json(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance,
                       const std::optional<ClosedLoopModes>& closed) {
  ojson j;
  j["model"] = model.name;
  j["dofs"] = model.dof_names;
  j["muscles"] = model.muscle_names();
  ojson poles = ojson::array();
  for (Eigen::Index r = 0; r < modes.poles.size(); ++r)
    poles.push_back({{"re", modes.poles(r).real()}, {"im", modes.poles(r).imag()}});
  j["poles"] = std::move(poles);
  j["natural_frequencies_hz"] = to_json(modes.natural_frequencies_hz);
  j["damping_ratios"] = to_json(modes.damping_ratios);
  j["resonance_hz"] = to_json(resonance);
  if (closed)
    j["reflex_loop"] = {{"spindle_scale", closed->spindle_scale},
                        {"tendon_organ_scale", closed->tendon_organ_scale},
                        {"margin", number_json(closed->margin.margin)},
                        {"margin_frequency_hz", number_json(closed->margin.frequency_hz)},
                        {"margin_confirmed", closed->margin.confirmed()},
                        {"unstable_poles", closed->count.unstable_poles},
                        {"modes_are_of", "the limb's impedance block (the closed loop with delays has infinitely many poles)"},
                        {"resonances_are_of", "the closed loop's |G|"}};
  return j.dump(1) + "\n";
}

std::string modes_text(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance,
                       const std::optional<ClosedLoopModes>& closed) {
  std::string out;
  if (closed) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "Reflex loop closed: spindle scale kP = %.6g, tendon organs %s. Spindle-gain margin of the limb: kP = %.6g, lost at "
                  "%.4f Hz (%s by the Nyquist count); at this kP %d closed-loop poles in the right half-plane (%s).\n"
                  "The modes below are the limb's impedance block (with delays the closed loop has infinitely many poles); the "
                  "resonances are those of the closed loop's |G|.\n\n",
                  closed->spindle_scale, closed->tendon_organ_scale > 0 ? "on" : "off", closed->margin.margin, closed->margin.frequency_hz,
                  closed->margin.confirmed() ? "confirmed" : "not confirmed", closed->count.unstable_poles,
                  closed->count.stable() ? "stable" : "unstable");
    out += line;
  }
  out += "Impedance modes of " + model.name + " (det(I s^2 + D s + K) = 0):\n";
  out += "  mode  natural_Hz  damping_ratio\n";
  for (Eigen::Index r = 0; r < modes.poles.size(); ++r) {
    char line[96];
    std::snprintf(line, sizeof line, "  %4ld  %10.4f  %13.4f\n", static_cast<long>(r + 1), modes.natural_frequencies_hz(r),
                  modes.damping_ratios(r));
    out += line;
  }
  out += "\nResonance (Hz) of |G| for each pair, rows DOF, columns muscle:\n       ";
  for (const auto& mname : model.muscle_names()) {
    char c[16];
    std::snprintf(c, sizeof c, "%9s", mname.substr(0, 8).c_str());
    out += c;
  }
  out += "\n";
  for (Eigen::Index i = 0; i < resonance.rows(); ++i) {
    char c[16];
    std::snprintf(c, sizeof c, "%-7s", model.dof_names[static_cast<std::size_t>(i)].c_str());
    out += c;
    for (Eigen::Index k = 0; k < resonance.cols(); ++k) {
      std::snprintf(c, sizeof c, "%9.3f", resonance(i, k));
      out += c;
    }
    out += "\n";
  }
  return out;
}

std::string impulse_json(const LimbModel& model, const ImpulseResponses& imp) {
  ojson j;
  j["model"] = model.name;
  j["dofs"] = model.dof_names;
  j["muscles"] = model.muscle_names();
  j["dt_s"] = imp.time_s.size() > 1 ? imp.time_s(1) - imp.time_s(0) : 0.0;
  j["duration_s"] = imp.time_s.size() ? imp.time_s(imp.time_s.size() - 1) : 0.0;
  j["settling_time_s"] = to_json(imp.settling_time_s);
  if (imp.closed_loop) {
    j["delays"] = "closed reflex loop: delays rounded to the time step; each impulse a triangle of unit area and width dt";
    j["max_delay_rounding_s"] = imp.max_delay_rounding_s;
  }
  return j.dump(1) + "\n";
}

std::string impulse_csv(const LimbModel& model, const ImpulseResponses& imp) {
  std::vector<std::string> header{"time_s"};
  const auto muscles = model.muscle_names();
  for (std::size_t k = 0; k < muscles.size(); ++k)
    for (const auto& d : model.dof_names) header.push_back(muscles[k] + "->" + d);
  std::vector<std::vector<std::string>> rows;
  rows.reserve(static_cast<std::size_t>(imp.time_s.size()));
  for (Eigen::Index t = 0; t < imp.time_s.size(); ++t) {
    std::vector<std::string> r{format_number(imp.time_s(t), 12)};
    for (const auto& y : imp.displacement)
      for (Eigen::Index i = 0; i < y.cols(); ++i) r.push_back(format_number(y(t, i), 10));
    rows.push_back(std::move(r));
  }
  return csv_table(header, rows);
}

std::string simulation_csv(const LimbModel& model, const Simulation& sim) {
  std::vector<std::string> header{"time_s"};
  const auto muscles = model.muscle_names();
  for (const auto& m : muscles) header.push_back("activity_" + m);
  for (const auto& m : muscles) header.push_back("force_" + m + "_N");
  for (const auto& d : model.dof_names) header.push_back("torque_" + d + "_Nm");
  for (const auto& d : model.dof_names) header.push_back("displacement_" + d + "_rad");
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index t = 0; t < sim.time_s.size(); ++t) {
    std::vector<std::string> r{format_number(sim.time_s(t), 12)};
    for (const Eigen::MatrixXd* block : {&sim.activity, &sim.force_n, &sim.torque_n_m, &sim.displacement})
      for (Eigen::Index c = 0; c < block->cols(); ++c) r.push_back(format_number((*block)(t, c), 10));
    rows.push_back(std::move(r));
  }
  return csv_table(header, rows);
}

std::string matrix_json(const Eigen::MatrixXd& a) { return to_json(a).dump(); }

}  // namespace tremor
