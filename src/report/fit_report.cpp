#include "tremor/report/fit_report.hpp"

#include "json_writer.hpp"
#include "report_text.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace tremor {

namespace {

using report_detail::Json;

constexpr double rad_to_deg = 180.0 / 3.14159265358979323846;
constexpr double au_to_pct = 100.0;  // 1 a.u. = the muscle's peak force = 100 %MVC

Json degrees(const Eigen::VectorXd& v) { return report_detail::to_json(Eigen::VectorXd(v * rad_to_deg)); }

std::string status_of(const MuscleEstimate& e) { return e.pinned ? "pinned" : "not determined"; }

std::string pct(double a) { return report_detail::sig(a * au_to_pct, 3); }

}  // namespace

std::string fit_input_json(const FitInputResult& r) {
  Json j = Json::object();
  j["format"] = "tremor-fit-input-result/1";
  j["measurement"] = Json{{"name", r.measurement_name}, {"description", r.description}, {"file", r.measurement_path}};
  j["model"] = Json{{"name", r.model_name}, {"file", r.model_path}, {"closed_loop", r.closed_loop}};
  j["phases"] = to_string(r.phases);
  j["frequency_hz"] = r.frequency_hz;
  j["dofs"] = r.dofs;
  j["unmeasured_dofs"] = r.unmeasured_dofs;
  j["measured_deg"] = degrees(r.measured_rad);
  if (r.phases == PhaseAssumption::given) {
    j["measured_phase_deg"] = degrees(r.measured_phase_rad);
    j["reference_dof"] = r.reference_dof;
  }
  j["best_fit_deg"] = degrees(r.best_fit_rad);
  j["regularised_fit_deg"] = degrees(r.regularised_fit_rad);
  j["residual_deg"] = degrees(r.residual_rad);
  j["regularised_residual_deg"] = degrees(r.regularised_residual_rad);
  j["max_residual_deg"] = r.max_residual_rad * rad_to_deg;
  j["rms_residual_deg"] = r.rms_residual_rad * rad_to_deg;
  j["tolerance_deg"] = r.tolerance_rad * rad_to_deg;
  j["tolerance_is_default"] = r.tolerance_is_default;
  j["band_deg"] = r.band_rad * rad_to_deg;
  if (r.phases == PhaseAssumption::given) j["rotation_deg"] = r.rotation_rad * rad_to_deg;
  j["uniform_level_pct_mvc"] = r.uniform_level * au_to_pct;
  j["regularisation"] = r.regularisation;
  j["lambda"] = r.lambda;
  j["pinned_fraction"] = r.pinned_fraction;
  j["linear_programs"] = r.linear_programs;
  Json muscles = Json::array();
  for (const MuscleEstimate& e : r.muscles)
    muscles.push_back(Json{{"name", e.name},
                           {"best_pct_mvc", e.best * au_to_pct},
                           {"regularised_pct_mvc", e.regularised * au_to_pct},
                           {"lower_pct_mvc", e.lower * au_to_pct},
                           {"upper_pct_mvc", e.upper * au_to_pct},
                           {"status", status_of(e)}});
  j["muscles"] = muscles;
  if (r.phases == PhaseAssumption::given) j["input_phase_deg"] = degrees(r.input_phase_rad);
  if (r.spectrum) {
    const SeriesSpectrum& s = *r.spectrum;
    j["spectrum"] = Json{{"sample_rate_hz", s.sample_rate_hz}, {"duration_s", s.duration_s}, {"samples", s.samples},
                         {"segment_s", s.segment_s},           {"segments", s.segments},     {"resolution_hz", s.resolution_hz},
                         {"peak_hz", s.peak_hz},               {"band_low_hz", s.band_low_hz}, {"band_high_hz", s.band_high_hz},
                         {"reference_dof", s.reference_dof}};
  }
  return j.dump(2) + "\n";
}

std::string fit_input_markdown(const FitInputResult& r) {
  using report_detail::sig;
  std::string md = "# Tremorogenic input fitted to " + r.measurement_name + "\n\n";
  if (!r.description.empty()) md += r.description + "\n\n";
  md += "Model: " + r.model_name + (r.closed_loop ? " (reflex loop closed: closed-loop G)" : " (open loop)") + ". Measurement: `" +
        r.measurement_path + "`.\n\n";
  md += "Input amplitudes are in %MVC: 100 %MVC is 1 a.u. of the model, the muscle's full peak force. Tremor is in degrees.\n\n";
  md += "## Measurement\n\n";
  if (r.spectrum) {
    const SeriesSpectrum& s = *r.spectrum;
    md += "A time series of " + std::to_string(s.samples) + " samples at " + sig(s.sample_rate_hz, 4) + " Hz (" + sig(s.duration_s, 4) +
          " s). Welch's method (Hann window, segments of " + sig(s.segment_s, 3) + " s overlapping by half, " +
          std::to_string(s.segments) + " averaged; bins of " + sig(s.resolution_hz, 3) + " Hz; FFT by Eigen's FFT module): the tremor peak in " +
          report_detail::plain(defaults::tremor_band_low_hz) + "-" + report_detail::plain(defaults::tremor_band_high_hz) + " Hz is at " +
          sig(s.peak_hz, 4) + " Hz (refined by a parabola through the log-PSD), and each DOF's amplitude is sqrt(2 x band power) over " +
          sig(s.band_low_hz, 3) + "-" + sig(s.band_high_hz, 3) + " Hz.";
    if (r.phases == PhaseAssumption::given) md += " Phases are those of the cross spectra at the peak's bin, relative to " + s.reference_dof + ".";
    md += " The PSD is in spectrum.csv.\n\n";
  } else {
    md += "Amplitudes per DOF at " + sig(r.frequency_hz, 4) + " Hz.\n\n";
  }
  md += "Phase assumption: **" + to_string(r.phases) + "**: ";
  switch (r.phases) {
    case PhaseAssumption::sum:
      md += "the muscles' contributions add in phase (T_r = sum_k |Y_rk| a_k); the fit is a non-negative least-squares fit on |Y|.\n\n";
      break;
    case PhaseAssumption::rms:
      md += "independent random phases (T_r^2 = sum_k |Y_rk|^2 a_k^2); the fit is a non-negative least-squares fit of the squares, in "
            "b_k = a_k^2.\n\n";
      break;
    case PhaseAssumption::given:
      md += "the measured phases (relative to " + r.reference_dof +
            ") are fitted with complex phasors, T_r = |sum_k Y_rk a_k exp(j phi_k)|, the input phases phi_k as the measurement gives them "
            "(0 where it does not: a common drive). The measured phases are relative, so the fit includes a common rotation, found by a "
            "scan of the circle refined by golden-section search: " +
            sig(r.rotation_rad * rad_to_deg, 4) + " degrees.\n\n";
      break;
  }
  if (!r.unmeasured_dofs.empty())
    md += "Not measured (not fitted): " + report_detail::join(r.unmeasured_dofs) + ".\n\n";
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.dofs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    std::vector<std::string> row{r.dofs[i], sig(r.measured_rad(k) * rad_to_deg, 4)};
    if (r.phases == PhaseAssumption::given) row.push_back(sig(r.measured_phase_rad(k) * rad_to_deg, 4));
    row.push_back(sig(r.best_fit_rad(k) * rad_to_deg, 4));
    row.push_back(sig(r.residual_rad(k) * rad_to_deg, 3));
    row.push_back(sig(r.regularised_fit_rad(k) * rad_to_deg, 4));
    row.push_back(sig(r.regularised_residual_rad(k) * rad_to_deg, 3));
    rows.push_back(row);
  }
  std::vector<std::string> header{"DOF", "measured (deg)"};
  if (r.phases == PhaseAssumption::given) header.push_back("phase (deg)");
  for (const char* h : {"best fit (deg)", "residual (deg)", "regularised fit (deg)", "residual (deg)"}) header.push_back(h);
  md += report_detail::md_table(header, rows) + "\n";
  md += (r.phases == PhaseAssumption::given ? "A residual is the modulus of the complex difference. " : "") + std::string("Best fit: largest residual ") +
        sig(r.max_residual_rad * rad_to_deg, 3) + " deg, RMS " + sig(r.rms_residual_rad * rad_to_deg, 3) + " deg.\n\n";
  md += "## Inputs\n\n";
  if (r.dofs.size() < r.muscles.size())
    md += std::to_string(r.dofs.size()) + " measured amplitudes cannot determine " + std::to_string(r.muscles.size()) + " inputs. ";
  md += "Each muscle's **range** is the least and the greatest a_k over every "
        "input a >= 0 whose tremor lies within the band of " +
        sig(r.band_rad * rad_to_deg, 3) + " deg of every measured DOF (the best fit's largest residual plus the measurement tolerance of " +
        sig(r.tolerance_rad * rad_to_deg, 3) + " deg" + (r.tolerance_is_default ? ", by default 2% of the largest amplitude" : "") +
        "): two linear programs per muscle (" + std::to_string(r.linear_programs) + " in all)";
  if (r.phases == PhaseAssumption::rms) md += ", exact in b = a^2";
  if (r.phases == PhaseAssumption::given)
    md += ", at the best rotation, with each complex residual inside the octagon around the disc of that radius (up to 8% wider)";
  md += ". A muscle is **pinned** when its range is narrower than " + report_detail::percent(r.pinned_fraction, 0) +
        " of the larger of its midpoint and the uniform level (" + pct(r.uniform_level) +
        " %MVC, the best input equal in every muscle); otherwise the data do not determine it.\n\n";
  md += "The **regularised** estimate minimises ||A a - t||^2 + lambda ||a - a_bar 1||^2 over a >= 0 (A, t the fit's matrix and target" +
        std::string(r.phases == PhaseAssumption::rms ? ", in b = a^2" : "") + "), toward the uniform level, with lambda = " +
        sig(r.lambda, 3) + " (" + sig(r.regularisation, 3) + " times the mean squared column norm of A). It is the estimate an "
        "intervention problem uses when it names this measurement.\n\n";
  std::vector<std::vector<std::string>> mrows;
  for (const MuscleEstimate& e : r.muscles) {
    mrows.push_back({e.name, pct(e.best), pct(e.regularised), pct(e.lower), std::isfinite(e.upper) ? pct(e.upper) : "unbounded",
                     status_of(e)});
  }
  md += report_detail::md_table({"muscle", "best fit (%MVC)", "regularised (%MVC)", "range low (%MVC)", "range high (%MVC)", "the data"},
                                mrows) +
        "\n";
  bool unbounded = false;
  for (const MuscleEstimate& e : r.muscles) unbounded = unbounded || !std::isfinite(e.upper);
  if (unbounded)
    md += "An unbounded range: some non-negative combination of inputs leaves every measured DOF unchanged (opposing muscles whose "
          "contributions cancel), so the data set no upper limit on those muscles.\n\n";
  std::vector<std::string> pinned_names, open_names;
  for (const MuscleEstimate& e : r.muscles) (e.pinned ? pinned_names : open_names).push_back(e.name);
  md += "Pinned down by the data: " + (pinned_names.empty() ? std::string("none") : report_detail::join_and(pinned_names)) +
        ". Not determined: " + (open_names.empty() ? std::string("none") : report_detail::join_and(open_names)) + ".\n\n";
  md += "## Files\n\n"
        "- fit_input.json: every number above (format tremor-fit-input-result/1).\n"
        "- muscles.csv: muscle, best_pct_mvc, regularised_pct_mvc, lower_pct_mvc, upper_pct_mvc (inf when unbounded), status.\n"
        "- dofs.csv: dof, measured_deg, best_fit_deg, residual_deg, regularised_fit_deg, regularised_residual_deg, and gain columns "
        "|Y_rk| per muscle in degrees per %MVC.\n";
  if (r.spectrum) md += "- spectrum.csv: frequency_hz, then the PSD of each DOF in deg^2/Hz (Welch, up to 20 Hz).\n";
  return md;
}

void write_fit_input_report(const FitInputResult& r, const ResultsFolder& folder) {
  folder.write("fit_input.json", fit_input_json(r));
  std::vector<std::vector<std::string>> mrows;
  for (const MuscleEstimate& e : r.muscles)
    mrows.push_back({e.name, format_number(e.best * au_to_pct), format_number(e.regularised * au_to_pct), format_number(e.lower * au_to_pct),
                     format_number(e.upper * au_to_pct), status_of(e)});
  folder.write("muscles.csv",
               csv_table({"muscle", "best_pct_mvc", "regularised_pct_mvc", "lower_pct_mvc", "upper_pct_mvc", "status"}, mrows));
  std::vector<std::string> header{"dof", "measured_deg", "best_fit_deg", "residual_deg", "regularised_fit_deg", "regularised_residual_deg"};
  for (const MuscleEstimate& e : r.muscles) header.push_back("gain_" + e.name + "_deg_per_pct_mvc");
  std::vector<std::vector<std::string>> drows;
  for (std::size_t i = 0; i < r.dofs.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    std::vector<std::string> row{r.dofs[i],
                                 format_number(r.measured_rad(k) * rad_to_deg),
                                 format_number(r.best_fit_rad(k) * rad_to_deg),
                                 format_number(r.residual_rad(k) * rad_to_deg),
                                 format_number(r.regularised_fit_rad(k) * rad_to_deg),
                                 format_number(r.regularised_residual_rad(k) * rad_to_deg)};
    for (Eigen::Index m = 0; m < r.gain_rad_per_au.cols(); ++m) row.push_back(format_number(r.gain_rad_per_au(k, m) * rad_to_deg / au_to_pct));
    drows.push_back(row);
  }
  folder.write("dofs.csv", csv_table(header, drows));
  if (r.spectrum) {
    std::vector<std::string> sh{"frequency_hz"};
    for (const auto& d : r.dofs) sh.push_back(d + "_deg2_per_hz");
    std::vector<std::vector<std::string>> srows;
    const SeriesSpectrum& s = *r.spectrum;
    for (std::size_t f = 0; f < s.frequencies_hz.size(); ++f) {
      std::vector<std::string> row{format_number(s.frequencies_hz[f])};
      for (Eigen::Index c = 0; c < s.psd_rad2_per_hz.cols(); ++c)
        row.push_back(format_number(s.psd_rad2_per_hz(static_cast<Eigen::Index>(f), c) * rad_to_deg * rad_to_deg));
      srows.push_back(row);
    }
    folder.write("spectrum.csv", csv_table(sh, srows));
  }
  folder.write("report.md", fit_input_markdown(r));
}

}  // namespace tremor
