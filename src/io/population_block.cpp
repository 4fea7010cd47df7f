#include "population_block.hpp"

#include "tremor/io/model_io.hpp"

#include <filesystem>
#include <limits>
#include <sstream>

namespace tremor::io_detail {

namespace {

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

UniformRange read_range(const Node& node) {
  node.expect_object();
  node.allow_only({"low", "high"});
  UniformRange r{node.at("low").positive_number(), node.at("high").positive_number()};
  if (r.high < r.low) node.at("high").fail("a value of at least low (" + text(r.low) + ")");
  return r;
}

double read_spread(const Node& node, double highest) {
  const double v = node.non_negative_number();
  if (v > highest) node.fail("a spread of at most " + text(highest));
  return v;
}

}  // namespace

void read_population(const Node& node, InterventionProblem& p) {
  node.expect_object();
  node.allow_only({"subjects", "seed", "postures", "t1_s", "t2_s", "log_sd", "segment_length_sd", "input", "robust",
                   "helped_reduction_percent", "reoptimise", "max_evaluations", "subject_table_designs", "notes"});
  if (!p.search) node.fail("\"candidates\" and \"search\" beside a population (it judges the ranking of `optimise`)", "no candidates");
  if (p.loop.closed) node.fail("an open loop (virtual populations in closed loop are not supported)", "\"loop\": \"closed\"");
  PopulationProblem pop;
  PopulationSpec& s = pop.sample;
  s.subjects = static_cast<std::size_t>(node.at("subjects").integer(1, 100000));
  if (auto seed = node.find("seed")) s.seed = static_cast<std::uint64_t>(seed->integer(0, std::numeric_limits<long>::max()));
  if (auto ps = node.find("postures")) {
    if (ps->size() == 0) ps->fail("at least one posture model");
    for (std::size_t i = 0; i < ps->size(); ++i) {
      const Node item = ps->at(i);
      const std::string path = io_detail::resolve_path(p.directory, item.string());
      NamedModel nm;
      nm.model = load_model(path);
      nm.label = nm.model.name;
      if (nm.model.dof_names != p.model.dof_names || nm.model.muscle_names() != p.model.muscle_names())
        item.fail("a model with the same DOF and muscles as " + p.model_path, "other names in " + path);
      p.input_files.push_back(path);
      pop.postures.push_back(std::move(nm));
    }
  }
  if (auto t = node.find("t1_s")) s.t1_s = read_range(*t);
  if (auto t = node.find("t2_s")) s.t2_s = read_range(*t);
  if (auto l = node.find("log_sd")) {
    l->expect_object();
    l->allow_only({"inertia", "damping", "stiffness", "peak_force"});
    if (auto v = l->find("inertia")) s.inertia_log_sd = read_spread(*v, 2);
    if (auto v = l->find("damping")) s.damping_log_sd = read_spread(*v, 2);
    if (auto v = l->find("stiffness")) s.stiffness_log_sd = read_spread(*v, 2);
    if (auto v = l->find("peak_force")) s.peak_force_log_sd = read_spread(*v, 2);
  }
  if (auto v = node.find("segment_length_sd")) {
    s.segment_length_sd = read_spread(*v, 0.5);
    if (s.segment_length_sd > 0) {
      auto check = [&](const LimbModel& m, const std::string& where) {
        if (!m.segment_lengths || !m.hand_jacobian)
          v->fail("segment lengths and a hand Jacobian in every posture (the lengths are varied)", "none in " + where);
      };
      if (pop.postures.empty()) check(p.model, p.model_path);
      for (const NamedModel& nm : pop.postures) check(nm.model, nm.label);
    }
  }
  if (auto in = node.find("input")) {
    in->expect_object();
    in->allow_only({"log_sd"});
    if (auto v = in->find("log_sd")) s.input_log_sd = read_spread(*v, 2);
  }
  if (auto r = node.find("robust")) {
    r->expect_object();
    r->allow_only({"measure", "level", "smoothing"});
    if (auto m = r->find("measure")) {
      const std::string name = m->string();
      if (name == "mean") pop.robust.measure = RobustMeasure::mean;
      else if (name == "cvar") pop.robust.measure = RobustMeasure::cvar;
      else if (name == "worst") pop.robust.measure = RobustMeasure::worst;
      else m->fail("\"mean\", \"cvar\" or \"worst\"");
    }
    if (auto l = r->find("level")) {
      pop.robust.level = l->number();
      if (!(pop.robust.level > 0 && pop.robust.level < 1)) l->fail("a level strictly between 0 and 1");
    }
    if (auto e = r->find("smoothing")) {
      pop.robust.smoothing = e->positive_number();
      if (pop.robust.smoothing > 0.1) e->fail("a smoothing of at most 0.1 (a share of each subject's baseline)");
    }
  }
  if (auto h = node.find("helped_reduction_percent")) {
    pop.helped_reduction_percent = h->non_negative_number();
    if (pop.helped_reduction_percent > 100) h->fail("a percentage of at most 100");
  }
  if (auto r = node.find("reoptimise")) pop.reoptimise = static_cast<int>(r->integer(0, 100000));
  if (auto e = node.find("max_evaluations")) pop.max_evaluations = static_cast<int>(e->integer(1, 100000));
  if (auto d = node.find("subject_table_designs")) pop.subject_table_designs = static_cast<int>(d->integer(1, 100));
  p.population = std::move(pop);
}

}  // namespace tremor::io_detail
