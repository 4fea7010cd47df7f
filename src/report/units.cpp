#include "units.hpp"

#include "report_text.hpp"

namespace tremor::report_detail {

std::string input_text(const TremorObjectiveSpec& s, std::size_t muscles, const std::optional<InputScaling>& scaling) {
  const bool uniform = s.input_amplitude.size() == 0 || (s.input_amplitude.array() == s.input_amplitude(0)).all();
  std::string t;
  if (uniform)
    t = "uniform input (" + sig(100 * (s.input_amplitude.size() ? s.input_amplitude(0) : 1.0), 3) + " %MVC in each of the " +
        std::to_string(muscles) + " muscles; 100 %MVC = 1 a.u., the muscle's full peak force)";
  else
    t = "per-muscle input amplitudes (largest " + sig(100 * s.input_amplitude.maxCoeff(), 3) + " %MVC; 100 %MVC = 1 a.u.)";
  if (scaling) {
    const PatientTremor& p = scaling->target;
    const std::string what = p.quantity == TremorQuantity::dof_angle ? p.dof + " angle"
                             : p.quantity == TremorQuantity::hand_displacement ? "hand displacement" : "hand acceleration";
    t += ", scaled by " + sig(scaling->scale, 4) + " so that the baseline's " + what + " matches the patient's " +
         (p.amplitudes.size() == 1 ? sig(p.amplitudes[0], 3) + " " + tremor::unit_of(p.quantity) + " " + tremor::to_string(p.statistic) + " at " +
                                         format_number(p.frequencies_hz[0], 6) + " Hz"
                                   : "spectrum at " + std::to_string(p.amplitudes.size()) + " frequencies (least squares, misfit " +
                                         sig(scaling->misfit_percent, 3) + "%)");
    if (!p.source.empty()) t += " (" + p.source + ")";
  }
  return t;
}

double hand_acceleration_m_s2(double displacement_mm, double frequency_hz) {
  const double w = 2.0 * 3.14159265358979323846 * frequency_hz;
  return w * w * displacement_mm / 1000.0;
}

Json input_scaling_json(const InputScaling& sc) {
  Json j;
  const PatientTremor& p = sc.target;
  j["quantity"] = p.quantity == TremorQuantity::dof_angle ? "dof_angle_deg"
                  : p.quantity == TremorQuantity::hand_displacement ? "hand_displacement_mm" : "hand_acceleration_m_s2";
  if (!p.dof.empty()) j["dof"] = p.dof;
  j["statistic"] = to_string(p.statistic);
  j["frequencies_hz"] = p.frequencies_hz;
  j["measured"] = p.amplitudes;
  j["model_after_scaling"] = sc.model_amplitudes;
  j["scale"] = sc.scale;
  j["misfit_percent"] = sc.misfit_percent;
  j["source"] = p.source;
  return j;
}

std::string fitted_input_sentence(const std::string& measurement_path) {
  return " The input is fitted to the patient's measured tremor (`" + measurement_path +
         "`: the regularised estimate of `tremor fit-input`), so the amplitudes are the patient's.";
}

}  // namespace tremor::report_detail
