#include "tremor/io/model_io.hpp"

#include "json_reader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tremor {

namespace {

using io_detail::Node;

constexpr const char* model_format = "tremor-limb-model/1";

ReflexFeedback read_feedback(const Node& node, Eigen::Index m) {
  node.expect_object();
  node.allow_only({"provenance", "spindle_gains", "derivative_to_proportional", "efferent_ms", "afferent_ms", "central_delay_ms",
                   "gto_gain_numerator", "gto_extra_delay_ms", "loop", "spindle_scale", "tendon_organ_scale", "command_at", "notes"});
  ReflexFeedback f;
  if (auto p = node.find("provenance")) f.provenance = p->string();
  f.spindle_gains = node.at("spindle_gains").matrix(m, m);
  f.derivative_to_proportional = node.at("derivative_to_proportional").non_negative_number();
  f.efferent_s = node.at("efferent_ms").vector(m) / 1000.0;
  f.afferent_s = node.at("afferent_ms").vector(m) / 1000.0;
  f.central_delay_s = node.find("central_delay_ms") ? node.at("central_delay_ms").non_negative_number() / 1000.0 : 0.0;
  f.gto_gain_numerator = node.at("gto_gain_numerator").non_negative_number();
  f.gto_extra_delay_s = node.find("gto_extra_delay_ms") ? node.at("gto_extra_delay_ms").non_negative_number() / 1000.0 : 0.0;
  if (auto l = node.find("loop")) {
    const std::string loop = l->string();
    if (loop != "open" && loop != "closed") l->fail("\"open\" or \"closed\"");
    f.closed = loop == "closed";
  }
  if (auto k = node.find("spindle_scale")) f.spindle_scale = k->non_negative_number();
  if (auto g = node.find("tendon_organ_scale")) f.gto_scale = g->non_negative_number();
  if (auto c = node.find("command_at")) {
    const std::string at = c->string();
    if (at != "muscle" && at != "spinal_cord") c->fail("\"muscle\" or \"spinal_cord\"");
    f.command = at == "muscle" ? CommandEntry::muscle : CommandEntry::spinal_cord;
  }
  return f;
}

LimbModel read_model(const Node& root) {
  root.expect_object();
  root.allow_only({"format", "name", "provenance", "dofs", "muscles", "t1_s", "t2_s", "moment_arm_m",
                   "inertia_kg_m2", "damping_N_m_s_per_rad", "stiffness_N_m_per_rad", "posture_rad",
                   "hand_jacobian", "hand_jacobian_provenance", "segment_lengths_m", "feedback", "notes"});
  const Node format = root.at("format");
  if (format.string() != model_format) format.fail("\"" + std::string(model_format) + "\"");
  LimbModel model;
  model.name = root.at("name").string();
  if (auto p = root.find("provenance")) model.provenance = p->string();
  model.dof_names = root.at("dofs").string_list();
  if (model.dof_names.empty()) root.at("dofs").fail("at least one DOF name");
  const double t1 = root.find("t1_s") ? root.at("t1_s").positive_number() : 0.030;
  const double t2 = root.find("t2_s") ? root.at("t2_s").positive_number() : 0.040;
  const Node muscles = root.at("muscles");
  if (muscles.size() == 0) muscles.fail("at least one muscle");
  for (std::size_t k = 0; k < muscles.size(); ++k) {
    const Node mu = muscles.at(k);
    mu.allow_only({"name", "t1_s", "t2_s", "peak_force_N", "meaning"});
    Muscle m;
    m.name = mu.at("name").string();
    m.t1_s = mu.find("t1_s") ? mu.at("t1_s").number() : t1;
    m.t2_s = mu.find("t2_s") ? mu.at("t2_s").number() : t2;
    m.peak_force_n = mu.at("peak_force_N").number();
    model.muscles.push_back(m);
  }
  const auto n = static_cast<Eigen::Index>(model.dof_names.size());
  const auto m = static_cast<Eigen::Index>(model.muscles.size());
  model.moment_arm_m = root.at("moment_arm_m").matrix(n, m);
  model.inertia = root.at("inertia_kg_m2").matrix(n, n);
  model.damping = root.at("damping_N_m_s_per_rad").matrix(n, n);
  model.stiffness = root.at("stiffness_N_m_per_rad").matrix(n, n);
  if (auto q = root.find("posture_rad")) model.posture_rad = q->vector(n);
  if (auto j = root.find("hand_jacobian")) model.hand_jacobian = j->matrix(6, n);
  if (auto jp = root.find("hand_jacobian_provenance")) model.hand_jacobian_provenance = jp->string();
  if (auto sl = root.find("segment_lengths_m")) {
    sl->expect_object();
    sl->allow_only({"upper_arm", "forearm", "wrist_to_hand"});
    UpperLimbLengths l;
    l.upper_arm_m = sl->at("upper_arm").positive_number();
    l.forearm_m = sl->at("forearm").positive_number();
    l.wrist_to_hand_m = sl->at("wrist_to_hand").positive_number();
    model.segment_lengths = l;
  }
  if (auto fb = root.find("feedback")) model.feedback = read_feedback(*fb, m);
  return model;
}

}  // namespace

LimbModel parse_model(const std::string& text, const std::string& source) {
  const nlohmann::json doc = io_detail::parse_json_text(text, source);
  LimbModel model = read_model(Node(doc, source, ""));
  try {
    validate(model);
  } catch (const ModelError& e) {
    throw InputError(source, e.pointer(), e.expected(), e.found());
  }
  return model;
}

LimbModel load_model(const std::string& path) {
  // A directory opens as an empty stream on Linux; say what it is rather than "empty JSON".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "a readable model file", "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable model file", std::string("none could be opened (") + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model(text.str(), path);
}

std::string model_to_json(const LimbModel& model) {
  auto matrix = [](const Eigen::MatrixXd& a) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index j = 0; j < a.cols(); ++j) row.push_back(a(i, j));
      rows.push_back(row);
    }
    return rows;
  };
  nlohmann::ordered_json j;
  j["format"] = model_format;
  j["name"] = model.name;
  j["provenance"] = model.provenance;
  j["dofs"] = model.dof_names;
  j["muscles"] = nlohmann::json::array();
  for (const Muscle& mu : model.muscles)
    j["muscles"].push_back({{"name", mu.name}, {"t1_s", mu.t1_s}, {"t2_s", mu.t2_s}, {"peak_force_N", mu.peak_force_n}});
  j["moment_arm_m"] = matrix(model.moment_arm_m);
  j["inertia_kg_m2"] = matrix(model.inertia);
  j["damping_N_m_s_per_rad"] = matrix(model.damping);
  j["stiffness_N_m_per_rad"] = matrix(model.stiffness);
  if (model.posture_rad.size() > 0) j["posture_rad"] = std::vector<double>(model.posture_rad.begin(), model.posture_rad.end());
  if (model.hand_jacobian) {
    j["hand_jacobian"] = matrix(*model.hand_jacobian);
    j["hand_jacobian_provenance"] = model.hand_jacobian_provenance;
  }
  if (model.segment_lengths)
    j["segment_lengths_m"] = {{"upper_arm", model.segment_lengths->upper_arm_m},
                              {"forearm", model.segment_lengths->forearm_m},
                              {"wrist_to_hand", model.segment_lengths->wrist_to_hand_m}};
  if (model.feedback) {
    const ReflexFeedback& f = *model.feedback;
    auto ms = [](const Eigen::VectorXd& s) {
      std::vector<double> out;
      for (Eigen::Index k = 0; k < s.size(); ++k) out.push_back(1000.0 * s(k));
      return out;
    };
    nlohmann::ordered_json fb;
    fb["provenance"] = f.provenance;
    fb["spindle_gains"] = matrix(f.spindle_gains);
    fb["derivative_to_proportional"] = f.derivative_to_proportional;
    fb["efferent_ms"] = ms(f.efferent_s);
    fb["afferent_ms"] = ms(f.afferent_s);
    fb["central_delay_ms"] = 1000.0 * f.central_delay_s;
    fb["gto_gain_numerator"] = f.gto_gain_numerator;
    fb["gto_extra_delay_ms"] = 1000.0 * f.gto_extra_delay_s;
    fb["loop"] = f.closed ? "closed" : "open";
    fb["spindle_scale"] = f.spindle_scale;
    fb["tendon_organ_scale"] = f.gto_scale;
    fb["command_at"] = f.command == CommandEntry::muscle ? "muscle" : "spinal_cord";
    j["feedback"] = fb;
  }
  return j.dump(2) + "\n";
}

}  // namespace tremor
