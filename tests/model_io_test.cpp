// Limb-model files: reading, writing, and every refusal of load_model/parse_model with its exact
// text "FILE: POINTER: expected X, found Y".
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace tremor;
using nlohmann::json;

namespace {

// A small valid model written by hand (not by model_to_json), with the optional keys exercised:
// file-wide t1/t2, a per-muscle override of each, a muscle "meaning" and top-level "notes".
const char* const base_text = R"({
  "format": "tremor-limb-model/1",
  "name": "two",
  "provenance": "hand-written for the tests",
  "dofs": ["P", "Q"],
  "t1_s": 0.025,
  "t2_s": 0.045,
  "muscles": [
    {"name": "A", "peak_force_N": 200},
    {"name": "B", "peak_force_N": 100, "t1_s": 0.015},
    {"name": "C", "peak_force_N": 150, "t2_s": 0.08, "meaning": "shared"}
  ],
  "moment_arm_m": [[0.03, 0, 0.01], [0, 0.015, 0.012]],
  "inertia_kg_m2": [[0.05, 0.004], [0.004, 0.008]],
  "damping_N_m_s_per_rad": [[0.3, 0], [0, 0.05]],
  "stiffness_N_m_per_rad": [[6, 0], [0, 1.5]],
  "notes": "free text"
})";

json base() { return json::parse(base_text); }

// The document with the value at `pointer` replaced (or added).
std::string with(const std::string& pointer, const json& value) {
  json j = base();
  j[json::json_pointer(pointer)] = value;
  return j.dump(2);
}

// The document without the member at `pointer`.
std::string without(const std::string& pointer) {
  json j = base();
  const json::json_pointer p(pointer);
  j[p.parent_pointer()].erase(p.back());
  return j.dump(2);
}

std::string refusal(const std::string& text) {
  return test::message_of<InputError>([&] { (void)parse_model(text, "m.json"); });
}

}  // namespace

TEST_CASE("parse_model reads every field, with file-wide and per-muscle time constants", "[io]") {
  const LimbModel m = parse_model(base_text, "m.json");
  CHECK(m.name == "two");
  CHECK(m.provenance == "hand-written for the tests");
  CHECK(m.dof_names == std::vector<std::string>{"P", "Q"});
  REQUIRE(m.muscle_count() == 3);
  CHECK(m.muscle_names() == std::vector<std::string>{"A", "B", "C"});
  CHECK(m.muscles[0].t1_s == 0.025);
  CHECK(m.muscles[0].t2_s == 0.045);
  CHECK(m.muscles[1].t1_s == 0.015);
  CHECK(m.muscles[1].t2_s == 0.045);
  CHECK(m.muscles[2].t1_s == 0.025);
  CHECK(m.muscles[2].t2_s == 0.08);
  CHECK(m.peak_forces_n() == Eigen::Vector3d(200, 100, 150));
  Eigen::MatrixXd moment(2, 3), inertia(2, 2), damping(2, 2), stiffness(2, 2);
  moment << 0.03, 0, 0.01, 0, 0.015, 0.012;
  inertia << 0.05, 0.004, 0.004, 0.008;
  damping << 0.3, 0, 0, 0.05;
  stiffness << 6, 0, 0, 1.5;
  CHECK(m.moment_arm_m == moment);
  CHECK(m.inertia == inertia);
  CHECK(m.damping == damping);
  CHECK(m.stiffness == stiffness);
  CHECK(m.posture_rad.size() == 0);
  CHECK_FALSE(m.hand_jacobian.has_value());

  // Without file-wide values the paper's 30 and 40 ms apply.
  json j = base();
  j.erase("t1_s");
  j.erase("t2_s");
  const LimbModel d = parse_model(j.dump(), "m.json");
  CHECK(d.muscles[0].t1_s == 0.030);
  CHECK(d.muscles[0].t2_s == 0.040);
  CHECK(d.muscles[1].t1_s == 0.015);
  // null is not "absent": an optional key holding null is refused at its pointer.
  CHECK_THROWS_WITH(parse_model(with("/posture_rad", nullptr), "m.json"),
                    "m.json: /posture_rad: expected a value (leave the key out for the default), found null");

  const LimbModel p = parse_model(with("/posture_rad", {0.1, -0.2}), "m.json");
  CHECK(p.posture_rad == Eigen::Vector2d(0.1, -0.2));
}

TEST_CASE("model_to_json round-trips exactly through parse_model", "[io]") {
  std::vector<LimbModel> models{parse_model(base_text, "m.json"), test::two_dof_model(), test::one_dof_model()};
  models[1].posture_rad = Eigen::Vector2d(0.3, 1.0 / 3.0);
  models[1].hand_jacobian = Eigen::MatrixXd::Random(6, 2);
  models[1].hand_jacobian_provenance = "random";
  for (const auto& file : test::shipped_model_files()) models.push_back(load_model(file));
  for (const LimbModel& a : models) {
    INFO(a.name);
    const LimbModel b = parse_model(model_to_json(a), "round-trip");
    CHECK(b.name == a.name);
    CHECK(b.provenance == a.provenance);
    CHECK(b.dof_names == a.dof_names);
    REQUIRE(b.muscle_count() == a.muscle_count());
    for (std::size_t k = 0; k < a.muscles.size(); ++k) {
      CHECK(b.muscles[k].name == a.muscles[k].name);
      CHECK(b.muscles[k].t1_s == a.muscles[k].t1_s);
      CHECK(b.muscles[k].t2_s == a.muscles[k].t2_s);
      CHECK(b.muscles[k].peak_force_n == a.muscles[k].peak_force_n);
    }
    CHECK(b.moment_arm_m == a.moment_arm_m);
    CHECK(b.inertia == a.inertia);
    CHECK(b.damping == a.damping);
    CHECK(b.stiffness == a.stiffness);
    CHECK(b.posture_rad == a.posture_rad);
    REQUIRE(b.hand_jacobian.has_value() == a.hand_jacobian.has_value());
    if (a.hand_jacobian) {
      CHECK(*b.hand_jacobian == *a.hand_jacobian);
      CHECK(b.hand_jacobian_provenance == a.hand_jacobian_provenance);
    }
  }
}

TEST_CASE("InputError texts and parts", "[io]") {
  const InputError e("f.json", "/a/0", "x", "y");
  CHECK(std::string(e.what()) == "f.json: /a/0: expected x, found y");
  CHECK(e.file() == "f.json");
  CHECK(e.pointer() == "/a/0");
  CHECK(e.expected() == "x");
  CHECK(e.found() == "y");
  CHECK(std::string(InputError("f.json", "", "x", "y").what()) == "f.json: (document): expected x, found y");
}

TEST_CASE("model files: missing keys", "[io]") {
  CHECK(refusal(without("/inertia_kg_m2")) ==
        "m.json: /inertia_kg_m2: expected a value for required key 'inertia_kg_m2', found no such key");
  CHECK(refusal(without("/format")) == "m.json: /format: expected a value for required key 'format', found no such key");
  CHECK(refusal(without("/name")) == "m.json: /name: expected a value for required key 'name', found no such key");
  CHECK(refusal(without("/dofs")) == "m.json: /dofs: expected a value for required key 'dofs', found no such key");
  CHECK(refusal(without("/muscles/1/peak_force_N")) ==
        "m.json: /muscles/1/peak_force_N: expected a value for required key 'peak_force_N', found no such key");
  CHECK(refusal(without("/muscles/2/name")) ==
        "m.json: /muscles/2/name: expected a value for required key 'name', found no such key");
  CHECK(refusal(without("/stiffness_N_m_per_rad")) ==
        "m.json: /stiffness_N_m_per_rad: expected a value for required key 'stiffness_N_m_per_rad', found no such key");
}

TEST_CASE("model files: wrong types", "[io]") {
  CHECK(refusal("[1]") == "m.json: (document): expected an object, found an array of 1");
  CHECK(refusal("\"model\"") == "m.json: (document): expected an object, found a string \"model\"");
  CHECK(refusal(with("/name", 5)) == "m.json: /name: expected a string, found 5");
  CHECK(refusal(with("/name", nullptr)) == "m.json: /name: expected a string, found null");
  CHECK(refusal(with("/dofs", "P")) == "m.json: /dofs: expected an array, found a string \"P\"");
  CHECK(refusal(with("/dofs/0", 1)) == "m.json: /dofs/0: expected a string, found 1");
  CHECK(refusal(with("/muscles", json::object())) == "m.json: /muscles: expected an array, found an object");
  CHECK(refusal(with("/muscles/0", "A")) == "m.json: /muscles/0: expected an object, found a string \"A\"");
  CHECK(refusal(with("/muscles/1/peak_force_N", "100 N")) ==
        "m.json: /muscles/1/peak_force_N: expected a number, found a string \"100 N\"");
  CHECK(refusal(with("/inertia_kg_m2/1/0", "x")) == "m.json: /inertia_kg_m2/1/0: expected a number, found a string \"x\"");
  CHECK(refusal(with("/inertia_kg_m2/1/0", true)) == "m.json: /inertia_kg_m2/1/0: expected a number, found true");
  CHECK(refusal(with("/damping_N_m_s_per_rad/0/0", nullptr)) ==
        "m.json: /damping_N_m_s_per_rad/0/0: expected a number, found null");
  CHECK(refusal(with("/inertia_kg_m2/1", 5)) == "m.json: /inertia_kg_m2/1: expected an array, found 5");
  CHECK(refusal(with("/stiffness_N_m_per_rad", 6.5)) == "m.json: /stiffness_N_m_per_rad: expected an array, found 6.5");
  CHECK(refusal(with("/t1_s", "30 ms")) == "m.json: /t1_s: expected a number, found a string \"30 ms\"");
  CHECK(refusal(with("/provenance", json::array())) == "m.json: /provenance: expected a string, found an array of 0");
  // Long strings are cut to 60 characters in "found".
  const std::string long_format(100, 'x');
  CHECK(refusal(with("/format", long_format)) ==
        "m.json: /format: expected \"tremor-limb-model/1\", found a string \"" + std::string(56, 'x') + "...\"");
}

TEST_CASE("model files: format tag, unknown keys", "[io]") {
  CHECK(refusal(with("/format", "tremor-limb-model/2")) ==
        "m.json: /format: expected \"tremor-limb-model/1\", found a string \"tremor-limb-model/2\"");
  CHECK(refusal(with("/inertia", 1)) ==
        "m.json: /inertia: expected one of the keys format, name, provenance, dofs, muscles, t1_s, t2_s, moment_arm_m, "
        "inertia_kg_m2, damping_N_m_s_per_rad, stiffness_N_m_per_rad, posture_rad, hand_jacobian, "
        "hand_jacobian_provenance, segment_lengths_m, feedback, notes, found unknown key 'inertia'");
  CHECK(refusal(with("/muscles/0/peak_force", 1)) ==
        "m.json: /muscles/0/peak_force: expected one of the keys name, t1_s, t2_s, peak_force_N, meaning, "
        "found unknown key 'peak_force'");
  // RFC 6901 escaping of '~' and '/' in the pointer.
  json j = base();
  j["a/b~c"] = 1;
  CHECK(refusal(j.dump()).rfind("m.json: /a~1b~0c: expected one of the keys ", 0) == 0);
}

TEST_CASE("model files: sizes", "[io]") {
  CHECK(refusal(with("/dofs", json::array())) == "m.json: /dofs: expected at least one DOF name, found an array of 0");
  CHECK(refusal(with("/muscles", json::array())) == "m.json: /muscles: expected at least one muscle, found an array of 0");
  CHECK(refusal(with("/moment_arm_m/2", {0, 0, 0})) ==
        "m.json: /moment_arm_m: expected an array of 2 rows, found an array of 3");
  CHECK(refusal(with("/moment_arm_m/1", {0, 0.015})) ==
        "m.json: /moment_arm_m/1: expected a row of 3 numbers, found an array of 2");
  CHECK(refusal(with("/inertia_kg_m2", json::array())) ==
        "m.json: /inertia_kg_m2: expected an array of 2 rows, found an array of 0");
  CHECK(refusal(with("/damping_N_m_s_per_rad/0", {0.3, 0, 0})) ==
        "m.json: /damping_N_m_s_per_rad/0: expected a row of 2 numbers, found an array of 3");
  CHECK(refusal(with("/posture_rad", {0, 0, 0})) == "m.json: /posture_rad: expected an array of 2 numbers, found an array of 3");
  CHECK(refusal(with("/hand_jacobian", json::array({{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}}))) ==
        "m.json: /hand_jacobian: expected an array of 6 rows, found an array of 5");
  CHECK(refusal(with("/hand_jacobian", json::array({{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0}}))) ==
        "m.json: /hand_jacobian/5: expected a row of 2 numbers, found an array of 1");
}

TEST_CASE("model files: time constants and forces", "[io]") {
  CHECK(refusal(with("/t1_s", 0)) == "m.json: /t1_s: expected a positive number, found 0");
  CHECK(refusal(with("/t2_s", -0.04)) == "m.json: /t2_s: expected a positive number, found -0.04");
  // A per-muscle value is checked by validate(), which names the same entry.
  CHECK(refusal(with("/muscles/1/t1_s", 0)) == "m.json: /muscles/1/t1_s: expected a positive time constant (s), found 0");
  CHECK(refusal(with("/muscles/2/t2_s", -0.08)) ==
        "m.json: /muscles/2/t2_s: expected a positive time constant (s), found -0.08");
  CHECK(refusal(with("/muscles/2/peak_force_N", -150)) ==
        "m.json: /muscles/2/peak_force_N: expected a non-negative peak force (N), found -150");
}

TEST_CASE("model files: unphysical models are refused with the entry named", "[io]") {
  CHECK(refusal(with("/inertia_kg_m2/0/1", 0.005)) ==
        "m.json: /inertia_kg_m2/0/1: expected a symmetric matrix (entry equal to /1/0 = 0.004), found 0.005");
  CHECK(refusal(with("/inertia_kg_m2", {{0.05, 0}, {0, -0.01}})) ==
        "m.json: /inertia_kg_m2: expected a positive definite inertia matrix, found smallest eigenvalue -0.2 times the largest");
  CHECK(refusal(with("/damping_N_m_s_per_rad", {{0.3, 0}, {0, -0.05}})) ==
        "m.json: /damping_N_m_s_per_rad: expected a positive semi-definite damping matrix, found smallest eigenvalue "
        "-0.166667 times the largest");
  CHECK(refusal(with("/stiffness_N_m_per_rad", {{6, 0}, {0, -1.5}})) ==
        "m.json: /stiffness_N_m_per_rad: expected a positive semi-definite stiffness matrix, found smallest eigenvalue "
        "-0.25 times the largest");
  CHECK(refusal(with("/stiffness_N_m_per_rad", {{0, 0}, {0, 0}})) ==
        "m.json: /stiffness_N_m_per_rad: expected an asymptotically stable impedance (every pole with negative real "
        "part), found a pole with real part 0 1/s");
  CHECK(refusal(with("/dofs", {"P", "P"})) == "m.json: /dofs/1: expected a name not used before, found 'P' again");
  CHECK(refusal(with("/muscles/2/name", "A")) == "m.json: /muscles/2/name: expected a name not used before, found 'A' again");
}

TEST_CASE("model files: JSON has no NaN or infinity, and overflowing numbers are input errors", "[io]") {
  const std::string doc = base().dump();
  const auto at = doc.find("0.008");
  REQUIRE(at != std::string::npos);
  for (const char* literal : {"NaN", "Infinity", "-Infinity", "nan"}) {
    const std::string text = doc.substr(0, at) + literal + doc.substr(at + 5);
    INFO(literal);
    const std::string msg = refusal(text);
    CHECK(msg.rfind("m.json: (document): expected valid JSON, found a syntax error at line 1, column ", 0) == 0);
  }
  // 1e400 overflows a double: nlohmann reports it as out_of_range, which must still be an InputError,
  // at the pointer of the number (the element I[1][1] replaced above).
  const std::string overflow = doc.substr(0, at) + "1e400" + doc.substr(at + 5);
  CHECK(refusal(overflow) ==
        "m.json: /inertia_kg_m2/1/1: expected a number within the range of double (about 1.8e308), found a number that "
        "overflows a double (number overflow parsing '1e400')");
  // The same at the first element of an array and as an object's value.
  CHECK_THAT(refusal(R"({"a": [1e400]})"), Catch::StartsWith("m.json: /a/0: expected a number within the range of double"));
  CHECK_THAT(refusal(R"({"a": {"b": 1, "c": -1e999}})"), Catch::StartsWith("m.json: /a/c: expected a number within the range"));
}

TEST_CASE("JSON inputs: a duplicate key and too deep a nesting are refused at their pointer", "[io]") {
  const auto refusal_of = refusal;
  CHECK(refusal_of(R"({"format": "tremor-limb-model/1", "t1_s": 0.03, "t1_s": 0.02})") ==
        "m.json: /t1_s: expected each key once in an object, found the key 't1_s' again");
  CHECK(refusal_of(R"({"muscles": [{"name": "A"}, {"name": "B", "name": "C"}]})") ==
        "m.json: /muscles/1/name: expected each key once in an object, found the key 'name' again");
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  CHECK_THAT(refusal_of(deep), Catch::EndsWith("expected at most 64 levels of nesting, found deeper nesting"));
}

TEST_CASE("model files: malformed JSON is located by line and column", "[io]") {
  // The column is that of the character at which the parser gives up (1-based).
  CHECK(refusal("{\"a\": 1,}") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 1, column 9 (syntax error while parsing "
        "object key - unexpected '}'; expected string literal)");
  CHECK(refusal("{\n\"a\": [1, 2,\n   ]}") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 3, column 4 (syntax error while parsing "
        "value - unexpected ']'; expected '[', '{', or a literal)");
  CHECK(refusal("{\r\n  \"a\": 1\r\n  \"b\": 2}") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 3, column 5 (syntax error while parsing "
        "object - unexpected string literal; expected '}')");
  CHECK(refusal("{\"a\": 1}\n  x") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 2, column 3 (syntax error while parsing "
        "value - invalid literal; last read: '1}<U+000A>  x'; expected end of input)");
  // nlohmann's explanation is kept whole, including its "last read: ..." part.
  CHECK(refusal("{\"a\": tru}") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 1, column 10 (syntax error while parsing "
        "value - invalid literal; last read: '\"a\": tru}')");
  CHECK(refusal("") ==
        "m.json: (document): expected valid JSON, found a syntax error at line 1, column 1 (syntax error while parsing "
        "value - unexpected end of input; expected '[', '{', or a literal)");
  // A truncated file of the real format: the error is at its end.
  const std::string doc = base().dump(2);
  const std::string cut = doc.substr(0, doc.find("\"inertia_kg_m2\""));
  const long lines = std::count(cut.begin(), cut.end(), '\n') + 1;
  const long col = static_cast<long>(cut.size() - cut.rfind('\n'));
  CHECK(refusal(cut).rfind("m.json: (document): expected valid JSON, found a syntax error at line " + std::to_string(lines) +
                               ", column " + std::to_string(col) + " (",
                           0) == 0);
}

TEST_CASE("load_model names the file: unreadable, malformed, invalid, good", "[io]") {
  namespace fs = std::filesystem;
  const std::string dir = test::temp_dir("model-io");
  CHECK(test::message_of<InputError>([&] { (void)load_model(dir + "/absent.json"); }) ==
        dir + "/absent.json: (document): expected a readable model file, found none could be opened (No such file or directory)");
  CHECK(test::message_of<InputError>([&] { (void)load_model(dir); }) ==
        dir + ": (document): expected a readable model file, found a directory");

  const std::string bad = dir + "/bad.json";
  test::write_text(bad, with("/inertia_kg_m2/0/1", 0.005));
  try {
    (void)load_model(bad);
    FAIL("an asymmetric inertia was accepted");
  } catch (const InputError& e) {
    CHECK(e.file() == bad);
    CHECK(e.pointer() == "/inertia_kg_m2/0/1");
    CHECK(e.expected() == "a symmetric matrix (entry equal to /1/0 = 0.004)");
    CHECK(e.found() == "0.005");
  }
  const std::string broken = dir + "/broken.json";
  test::write_text(broken, "{\n  \"format\": \"tremor-limb-model/1\",\n  \"name\" \"x\"\n}\n");
  CHECK(test::message_of<InputError>([&] { (void)load_model(broken); }) ==
        broken + ": (document): expected valid JSON, found a syntax error at line 3, column 12 (syntax error while "
                 "parsing object separator - unexpected string literal; expected ':')");

  const std::string good = dir + "/good.json";
  test::write_text(good, base_text);
  CHECK(load_model(good).name == "two");
  fs::remove_all(dir);
}
