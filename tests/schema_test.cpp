// The JSON Schemas of the input formats (problems/schema/*-problem.schema.json and
// limb-model.schema.json): every shipped file validates, the schemas use only what the test checker
// implements and describe every property, and they are not vacuous: a broken document gives the
// checker's exact message, and the parser rejects the same document (or accepts the same
// alternatives).
#include "json_schema_check.hpp"
#include "test_support.hpp"

#include "tremor/io/analysis_problem.hpp"
#include "tremor/problem/input_error.hpp"
#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/model_io.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

using namespace tremor;
using nlohmann::json;

namespace {

const std::string intervention_format = "tremor-intervention-problem/1";
const std::string analysis_format = "tremor-analysis-problem/1";

json load_json(const std::string& relative) { return json::parse(test::read_text(test::source_path(relative))); }

json intervention_schema() { return load_json("problems/schema/intervention-problem.schema.json"); }
json analysis_schema() { return load_json("problems/schema/analysis-problem.schema.json"); }
json model_schema() { return load_json("problems/schema/limb-model.schema.json"); }

std::vector<std::string> shipped_problem_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("problems")))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The first problem with a schema: a keyword the checker does not implement (it would be silently
// ignored), a property without a description, or a $ref to a missing definition.
std::string schema_lint(const json& root, const json& s, const std::string& at) {
  static const std::set<std::string> keywords{
      "$schema", "title", "description", "examples", "$defs", "$ref", "type", "const", "enum", "required", "dependentRequired",
      "properties", "additionalProperties", "items", "minItems", "maxItems", "uniqueItems", "minimum", "maximum",
      "exclusiveMinimum", "exclusiveMaximum", "oneOf", "anyOf"};
  if (!s.is_object()) return at + ": a schema that is not an object";
  for (auto it = s.begin(); it != s.end(); ++it)
    if (!keywords.count(it.key())) return at + ": keyword " + it.key() + " is not implemented by the checker";
  if (s.contains("$ref")) {
    const std::string ref = s["$ref"];
    if (ref.rfind("#/$defs/", 0) != 0 || !root["$defs"].contains(ref.substr(8))) return at + ": dangling $ref " + ref;
  }
  if (s.contains("properties"))
    for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it) {
      const std::string p = at + "/properties/" + it.key();
      if (!it.value().contains("description") || !it.value()["description"].is_string() || it.value()["description"].get<std::string>().empty())
        return p + ": no description";
      if (auto e = schema_lint(root, it.value(), p); !e.empty()) return e;
    }
  if (s.contains("$defs"))
    for (auto it = s["$defs"].begin(); it != s["$defs"].end(); ++it)
      if (auto e = schema_lint(root, it.value(), at + "/$defs/" + it.key()); !e.empty()) return e;
  if (s.contains("items"))
    if (auto e = schema_lint(root, s["items"], at + "/items"); !e.empty()) return e;
  if (s.contains("additionalProperties") && s["additionalProperties"] != false)
    if (auto e = schema_lint(root, s["additionalProperties"], at + "/additionalProperties"); !e.empty()) return e;
  for (const char* k : {"oneOf", "anyOf"})
    if (s.contains(k))
      for (std::size_t i = 0; i < s[k].size(); ++i)
        if (auto e = schema_lint(root, s[k][i], at + "/" + k + "/" + std::to_string(i)); !e.empty()) return e;
  return "";
}

json::json_pointer ptr(const std::string& p) { return json::json_pointer(p); }

void erase_at(json& doc, const std::string& pointer) {
  const auto p = ptr(pointer);
  doc[p.parent_pointer()].erase(p.back());
}

// A shipped problem with its model paths made absolute, so that it loads from a temporary directory.
json relocatable_problem(const std::string& name) {
  json doc = load_json("problems/" + name + ".json");
  const auto absolute = [](json& path) { path = test::source_path("problems/" + path.get<std::string>()); };
  absolute(doc["model"]);
  if (doc.contains("postures"))
    for (auto& m : doc["postures"]["models"]) absolute(m);
  if (doc.contains("sensitivity") && doc["sensitivity"].contains("postures"))
    for (auto& p : doc["sensitivity"]["postures"]) absolute(p["model"]);
  return doc;
}

struct Mutation {
  std::string what;
  std::function<void(json&)> apply;
  std::string message;  ///< the checker's exact message
};

// What the parser says of a document: "" when it loads, else the InputError text.
using Loader = std::function<void(const std::string& path)>;
std::string parser_error(const json& doc, const Loader& load, const std::string& dir, int index) {
  const std::string path = dir + "/case" + std::to_string(index) + ".json";
  test::write_text(path, doc.dump(2));
  const std::string e = test::message_of<InputError>([&] { load(path); });
  return e == "(no exception)" ? "" : e;
}

// Each mutation of `base` breaks the schema with its exact message and is refused by the parser.
void check_rejections(const json& schema, const json& base, const std::vector<Mutation>& mutations, const Loader& load,
                      const std::string& tag) {
  const std::string dir = test::temp_dir(tag);
  REQUIRE(parser_error(base, load, dir, -1) == "");
  int index = 0;
  for (const auto& m : mutations) {
    INFO(m.what);
    json doc = base;
    m.apply(doc);
    CHECK(test::schema_violation(schema, doc) == m.message);
    CHECK(parser_error(doc, load, dir, index++) != "");
  }
  std::filesystem::remove_all(dir);
}

// Each variant of `base` is valid for the schema and loads with the parser.
void check_acceptances(const json& schema, const json& base, const std::vector<Mutation>& variants, const Loader& load,
                       const std::string& tag) {
  const std::string dir = test::temp_dir(tag);
  int index = 0;
  for (const auto& v : variants) {
    INFO(v.what);
    json doc = base;
    v.apply(doc);
    CHECK(test::schema_violation(schema, doc) == "");
    CHECK(parser_error(doc, load, dir, index++) == "");
  }
  std::filesystem::remove_all(dir);
}

const Loader load_intervention = [](const std::string& p) { (void)load_intervention_problem(p); };
const Loader load_analysis = [](const std::string& p) { (void)load_analysis_problem(p); };
const Loader load_limb_model = [](const std::string& p) { (void)load_model(p); };

}  // namespace

TEST_CASE("every shipped problem validates against the schema of its format", "[schema]") {
  const json intervention = intervention_schema(), analysis = analysis_schema();
  int interventions = 0, analyses = 0;
  const auto files = shipped_problem_files();
  REQUIRE(files.size() >= 10);
  for (const auto& path : files) {
    INFO(path);
    const json doc = json::parse(test::read_text(path));
    REQUIRE(doc.contains("format"));
    const std::string format = doc.value("format", "");
    if (format == intervention_format) {
      ++interventions;
      CHECK(test::schema_violation(intervention, doc) == "");
    } else if (format == analysis_format) {
      ++analyses;
      CHECK(test::schema_violation(analysis, doc) == "");
    } else {
      FAIL("no schema for format " << format);
    }
  }
  CHECK(interventions >= 8);
  CHECK(analyses >= 3);
}

TEST_CASE("every shipped limb model validates against the limb-model schema", "[schema]") {
  const json schema = model_schema();
  const auto files = test::shipped_model_files();
  REQUIRE(files.size() >= 12);
  for (const auto& path : files) {
    INFO(path);
    CHECK(test::schema_violation(schema, json::parse(test::read_text(path))) == "");
  }
}

TEST_CASE("the input schemas use only checked keywords and describe every property", "[schema]") {
  for (const char* name : {"intervention-problem", "analysis-problem", "limb-model", "measurement"}) {
    INFO(name);
    const json schema = load_json(std::string("problems/schema/") + name + ".schema.json");
    CHECK(schema.value("$schema", "") == "https://json-schema.org/draft/2020-12/schema");
    CHECK(schema_lint(schema, schema, "") == "");
    // The document closes its top level, as the parser's allow_only list does.
    CHECK(schema.value("additionalProperties", true) == false);
  }
}

TEST_CASE("the intervention-problem schema rejects what the parser rejects, with the checker's exact message", "[schema]") {
  const json schema = intervention_schema();
  const json base = relocatable_problem("default");
  REQUIRE(test::schema_violation(schema, base) == "");
  const std::vector<Mutation> mutations{
      {"an unknown key", [](json& d) { d["objectve"] = json::object(); }, ": unexpected key objectve"},
      {"an unknown nested key", [](json& d) { d[ptr("/objective/frequency/bandwidth")] = 2; },
       "/objective/frequency: unexpected key bandwidth"},
      {"a wrong type", [](json& d) { d[ptr("/search/seed")] = "2026"; }, "/search/seed: expected type \"integer\", found \"2026\""},
      {"a float for an integer", [](json& d) { d[ptr("/search/multistart")] = 3.5; },
       "/search/multistart: expected type \"integer\", found 3.5"},
      {"a missing required key", [](json& d) { d.erase("model"); }, ": missing required key model"},
      {"no objective", [](json& d) { d.erase("objective"); }, ": missing required key objective"},
      {"an objective without its frequency", [](json& d) { erase_at(d, "/objective/frequency"); },
       "/objective: missing required key frequency"},
      {"a missing band limit", [](json& d) { erase_at(d, "/constraints/voluntary/band_hz/low"); },
       "/constraints/voluntary/band_hz: missing required key low"},
      {"a bad enum value", [](json& d) { d[ptr("/objective/phases")] = "median"; },
       "/objective/phases: expected one of [\"sum\",\"rms\",\"given\"], found \"median\""},
      {"a bad aggregation", [](json& d) { d[ptr("/objective/frequency/aggregation")] = "average"; },
       "/objective/frequency/aggregation: expected one of [\"single\",\"mean\",\"weighted\",\"max\",\"smooth_max\",\"band_power\"], found \"average\""},
      {"a bad kind", [](json& d) { d[ptr("/candidates/0/kind")] = "brace"; },
       "/candidates/0/kind: expected one of [\"joint_impedance\",\"point_mass\",\"muscle_gain\",\"attached_mass\",\"tuned_absorber\",\"viscoelastic_link\"], found \"brace\""},
      {"a bad format", [](json& d) { d["format"] = "tremor-intervention-problem/2"; }, "/format: expected \"tremor-intervention-problem/1\""},
      {"search without candidates", [](json& d) { d.erase("candidates"); }, ": missing key candidates, required with search"},
      {"a zero single frequency", [](json& d) { d[ptr("/objective/frequency/frequency_hz")] = 0; },
       "/objective/frequency/frequency_hz: not above the exclusive minimum"},
      {"a voluntary loss of 1", [](json& d) { d[ptr("/constraints/voluntary/max_loss")] = 1; },
       "/constraints/voluntary/max_loss: not below the exclusive maximum"},
      {"too many starts", [](json& d) { d[ptr("/search/multistart")] = 1001; }, "/search/multistart: above the maximum"},
      {"a grid aggregation without a grid", [](json& d) { d[ptr("/objective/frequency")] = {{"aggregation", "mean"}}; },
       "/objective/frequency: expected exactly one alternative of oneOf to match, 0 did"},
      {"weighted without weights", [](json& d) {
         d[ptr("/objective/frequency")] = {{"aggregation", "weighted"}, {"frequencies_hz", {5, 6}}};
       }, "/objective/frequency: expected exactly one alternative of oneOf to match, 0 did"},
      {"given phases without input phases", [](json& d) { d[ptr("/objective/phases")] = "given"; },
       "/objective: expected exactly one alternative of oneOf to match, 0 did"},
      {"dofs neither \"all\" nor a list", [](json& d) { d[ptr("/candidates/0/dofs")] = "some"; },
       "/candidates/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"an empty list of dofs", [](json& d) { d[ptr("/candidates/0/dofs")] = json::array(); },
       "/candidates/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"a negative bare amount", [](json& d) { d[ptr("/candidates/0/damping")] = -1; },
       "/candidates/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"an unknown key in an amount", [](json& d) { d[ptr("/candidates/0/damping/max")] = 2; },
       "/candidates/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"a joint impedance adding nothing", [](json& d) {
         erase_at(d, "/candidates/0/damping");
         erase_at(d, "/candidates/0/stiffness");
       }, "/candidates/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"a key of another kind", [](json& d) { d[ptr("/candidates/1/dofs")] = "all"; },
       "/candidates/1: expected exactly one alternative of oneOf to match, 0 did"},
      {"a reduction above the whole gain", [](json& d) { d[ptr("/candidates/2/reduction/upper")] = 1.5; },
       "/candidates/2: expected exactly one alternative of oneOf to match, 0 did"},
      {"a fixed intervention without a value", [](json& d) {
         d["interventions"] = json::array({{{"kind", "joint_impedance"}, {"dof", "WFE"}, {"damping", json::object({{"upper", 0.2}})}}});
       }, "/interventions/0: expected exactly one alternative of oneOf to match, 0 did"},
      {"a bad combine", [](json& d) {
         d["postures"] = {{"models", json::array({d["model"]})}, {"combine", "best"}};
       }, "/postures/combine: expected one of [\"mean\",\"worst\"], found \"best\""},
  };
  check_rejections(schema, base, mutations, load_intervention, "schema-intervention");
}

TEST_CASE("the intervention-problem schema accepts the alternatives the parser accepts", "[schema]") {
  const json schema = intervention_schema();
  const json base = relocatable_problem("default");
  const std::vector<Mutation> variants{
      {"bare-number amounts and a dofs list", [](json& d) {
         d[ptr("/candidates/0/dofs")] = {"WFE", "FPS"};
         d[ptr("/candidates/0/damping")] = 2;
         d[ptr("/candidates/2/reduction")] = 0.5;
       }, ""},
      {"fixed interventions of every kind, bare and with bounds", [](json& d) {
         d["interventions"] = json::array({
             {{"kind", "joint_impedance"}, {"dof", "WFE"}, {"damping", 0.01}, {"inertia", json::object({{"value", 0.001}})}, {"label", "orthosis"}},
             {{"kind", "point_mass"}, {"mass_kg", {{"value", 0.3}, {"lower", 0}, {"upper", 0.5}}}},
             {{"kind", "muscle_gain"}, {"muscle", "FCU"}, {"reduction", 0.2}}});
       }, ""},
      {"a weighted list of frequencies", [](json& d) {
         d[ptr("/objective/frequency")] = {{"aggregation", "weighted"}, {"frequencies_hz", {5, 6, 7}}, {"weights", {1, 2, 1}}};
       }, ""},
      {"a smooth max over a band", [](json& d) {
         d[ptr("/objective/frequency")] = {{"aggregation", "smooth_max"}, {"band_hz", {{"low", 4}, {"high", 12}}}, {"power", 4}};
       }, ""},
      {"a max with both a band and a list (the band wins)", [](json& d) {
         d[ptr("/objective/frequency")] = {{"aggregation", "max"}, {"band_hz", {{"low", 4}, {"high", 8}}}, {"frequencies_hz", json::array({6})}};
       }, ""},
      {"given phases and amplitudes, weighted DOF", [](json& d) {
         d[ptr("/objective/phases")] = "given";
         d[ptr("/objective/input")] = {{"amplitudes", {{"FCU", 1.0}, {"ECU", 0.5}}}, {"default_amplitude", 0.1}, {"phases_deg", json::object({{"FCU", 90}})}};
         d[ptr("/objective/output")] = {{"dof_weights", {{"WFE", 1.0}, {"FPS", 0.5}}}};
       }, ""},
      {"postures and a sweep", [](json& d) {
         d["postures"] = {{"models", json::array({d["model"]})}, {"combine", "mean"}};
         d["sweep"] = {{"scales", json::array({1})}, {"reference_mass_kg", 0.2}, {"hand_mass", false}, {"band_hz", {{"low", 5}, {"high", 6}}}};
         d["notes"] = {{"any", "value"}};
         d["reference_answer"] = 42;
       }, ""},
      {"every optimiser and search setting", [](json& d) {
         d[ptr("/search/optimiser")] = {{"library", "nlopt"}, {"algorithm", "LD_MMA"}, {"local_algorithm", "LD_LBFGS"},
                                        {"relative_tolerance", 1e-6}, {"max_evaluations", 10}, {"verbose", false}};
         d[ptr("/constraints/tolerance")] = 1e-8;
         d[ptr("/search/threads")] = 1;
       }, ""},
      {"the Ipopt library", [](json& d) { d[ptr("/search/optimiser")] = {{"library", "ipopt"}, {"max_evaluations", 10}}; }, ""},
  };
  check_acceptances(schema, base, variants, load_intervention, "schema-intervention-ok");
}

TEST_CASE("the analysis-problem schema rejects what the parser rejects, with the checker's exact message", "[schema]") {
  const json schema = analysis_schema();
  const json base = relocatable_problem("corie2019");
  REQUIRE(test::schema_violation(schema, base) == "");
  const std::vector<Mutation> mutations{
      {"an unknown key", [](json& d) { d["band"] = json::object(); }, ": unexpected key band"},
      {"an unknown nested key", [](json& d) { d[ptr("/sensitivity/harmonic")] = 10; }, "/sensitivity: unexpected key harmonic"},
      {"a wrong type", [](json& d) { d["reference_frequency_hz"] = "8"; },
       "/reference_frequency_hz: expected type \"number\", found \"8\""},
      {"a missing required key", [](json& d) { d.erase("name"); }, ": missing required key name"},
      {"a posture without a model", [](json& d) { erase_at(d, "/sensitivity/postures/0/model"); },
       "/sensitivity/postures/0: missing required key model"},
      {"a bad enum value", [](json& d) { d[ptr("/time_domain/shape")] = "square"; },
       "/time_domain/shape: expected one of [\"triangle\",\"rectangle\",\"squared_sine\",\"double_squared_sine\",\"sine\"], found \"square\""},
      {"a bad input", [](json& d) { d["input"] = "force"; }, "/input: expected one of [\"muscle\",\"torque\"], found \"force\""},
      {"a bad analysis", [](json& d) { d["analyses"] = {"magnitude", "magnitud"}; },
       "/analyses/1: expected one of [\"time_domain\",\"impulse\",\"magnitude\",\"phasors\",\"magnitude_table\",\"top_contributors\","
       "\"coupling\",\"sensitivity\",\"principles\",\"reflex\"], found \"magnitud\""},
      {"three time constants", [](json& d) { d[ptr("/sensitivity/time_constants_ms/0")] = {15, 40, 80}; },
       "/sensitivity/time_constants_ms/0: too many items"},
      {"a zero time constant", [](json& d) { d[ptr("/sensitivity/time_constants_ms/0/0")] = 0; },
       "/sensitivity/time_constants_ms/0/0: not above the exclusive minimum"},
      {"no harmonics", [](json& d) { d[ptr("/sensitivity/harmonics")] = 0; }, "/sensitivity/harmonics: below the minimum"},
      {"an unknown key in a pulse shape", [](json& d) { d[ptr("/sensitivity/pulse_shapes/0/width")] = 0.1; },
       "/sensitivity/pulse_shapes/0: unexpected key width"},
      {"a zero band top", [](json& d) { d[ptr("/band_hz/high")] = 0; d[ptr("/band_hz/low")] = 0; },
       "/band_hz/high: not above the exclusive minimum"},
  };
  check_rejections(schema, base, mutations, load_analysis, "schema-analysis");
}

TEST_CASE("the limb-model schema rejects what the parser rejects, with the checker's exact message", "[schema]") {
  const json schema = model_schema();
  const json base = load_json("problems/models/corie2019_default.json");
  const std::vector<Mutation> mutations{
      {"an unknown key", [](json& d) { d["mass_kg"] = 1; }, ": unexpected key mass_kg"},
      {"an unknown muscle key", [](json& d) { d[ptr("/muscles/0/peak_force")] = 1; }, "/muscles/0: unexpected key peak_force"},
      {"a wrong type", [](json& d) { d[ptr("/inertia_kg_m2/0/0")] = "0.1"; },
       "/inertia_kg_m2/0/0: expected type \"number\", found \"0.1\""},
      {"a missing required key", [](json& d) { d.erase("stiffness_N_m_per_rad"); }, ": missing required key stiffness_N_m_per_rad"},
      {"a muscle without a peak force", [](json& d) { erase_at(d, "/muscles/3/peak_force_N"); },
       "/muscles/3: missing required key peak_force_N"},
      {"a bad format", [](json& d) { d["format"] = "tremor-limb-model/2"; }, "/format: expected \"tremor-limb-model/1\""},
      {"a repeated DOF", [](json& d) { d[ptr("/dofs/1")] = d[ptr("/dofs/0")]; }, "/dofs/1: repeats item 0"},
      {"no DOF", [](json& d) { d["dofs"] = json::array(); }, "/dofs: too few items"},
      {"a five-row hand Jacobian", [](json& d) { d["hand_jacobian"].erase(5); }, "/hand_jacobian: too few items"},
      {"a zero time constant", [](json& d) { d[ptr("/muscles/0/t1_s")] = 0; }, "/muscles/0/t1_s: not above the exclusive minimum"},
      {"a negative peak force", [](json& d) { d[ptr("/muscles/0/peak_force_N")] = -1; }, "/muscles/0/peak_force_N: below the minimum"},
  };
  check_rejections(schema, base, mutations, load_limb_model, "schema-model");
}
