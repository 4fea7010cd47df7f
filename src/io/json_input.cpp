#include "json_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace tremor {

namespace io_detail {

std::string describe(const nlohmann::json& v) {
  std::string type;
  switch (v.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: type = "a string"; break;
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return v.dump();
    case nlohmann::json::value_t::array: return "an array of " + std::to_string(v.size());
    case nlohmann::json::value_t::object: return "an object";
    default: return "a " + std::string(v.type_name());
  }
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...\"";
  return type + " " + text;
}

namespace {

/// Deepest nesting accepted: the formats need 6 levels; a deeper document is refused before the
/// readers walk it.
constexpr int max_nesting = 64;

// Where the parser is, as a JSON pointer, from nlohmann's parse events: a duplicate key, a
// number beyond double or a document nested too deep is reported at its own pointer.
class PathTracker {
 public:
  explicit PathTracker(std::string source) : source_(std::move(source)) {}

  bool on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::key) {
      Frame& f = frames_.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second)
        throw InputError(source_, pointer(), "each key once in an object", "the key '" + f.key + "' again");
      return true;
    }
    if (event == E::object_end || event == E::array_end) {
      frames_.pop_back();
      return true;
    }
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;  // an array element starts
    if (event == E::object_start || event == E::array_start) {
      if (static_cast<int>(frames_.size()) >= max_nesting)
        throw InputError(source_, pointer(), "at most " + std::to_string(max_nesting) + " levels of nesting", "deeper nesting");
      frames_.push_back({event == E::object_start, {}, {}, -1});
    }
    return true;
  }

  /// The pointer of the value being read (after a key: that key's value; in an array: the next
  /// element when no element has started).
  std::string pointer(bool next_element = false) const {
    std::string out;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.object) {
        if (!f.key.empty() || !f.keys.empty()) out += "/" + pointer_token(f.key);
      } else {
        const long index = f.index + (next_element && i + 1 == frames_.size() ? 1 : 0);
        if (index >= 0) out += "/" + std::to_string(index);
      }
    }
    return out;
  }

 private:
  struct Frame {
    bool object = false;
    std::set<std::string> keys;
    std::string key;  ///< the last key read
    long index = -1;  ///< the last element started
  };
  std::string source_;
  std::vector<Frame> frames_;
};

/// Offset of the first byte of `text` that is not part of well-formed UTF-8 (or is NUL, which
/// JSON text never holds), or npos.
std::size_t first_bad_byte(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = b[i];
    if (c == 0) return i;
    if (c < 0x80) { ++i; continue; }
    std::size_t extra = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the first continuation byte
    if (c >= 0xC2 && c <= 0xDF) extra = 1;
    else if (c == 0xE0) { extra = 2; lo = 0xA0; }
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) extra = 2;
    else if (c == 0xED) { extra = 2; hi = 0x9F; }  // no UTF-16 surrogates
    else if (c == 0xF0) { extra = 3; lo = 0x90; }
    else if (c >= 0xF1 && c <= 0xF3) extra = 3;
    else if (c == 0xF4) { extra = 3; hi = 0x8F; }
    else return i;
    for (std::size_t k = 1; k <= extra; ++k) {
      if (i + k >= n) return i;
      const unsigned char d = b[i + k];
      if (k == 1 ? (d < lo || d > hi) : (d < 0x80 || d > 0xBF)) return i;
    }
    i += extra + 1;
  }
  return std::string::npos;
}

/// "line L, column C" of a byte offset (columns count bytes).
std::string line_and_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  // Checked first, so that no message echoes a broken byte: nlohmann's "last read" would.
  if (const std::size_t bad = first_bad_byte(text); bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    throw InputError(source, "", "UTF-8 text", std::string("the byte ") + hex + " at " + line_and_column(text, bad) +
                                                  (text[bad] == 0 ? " (JSON text holds no NUL bytes)" : ", which is not UTF-8"));
  }
  PathTracker path(source);
  try {
    return nlohmann::json::parse(text, [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
      return path.on_event(event, parsed);
    });
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's byte offset is 1-based; turn it into line and column for the reader.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    // Keep nlohmann's explanation after "parse error at line L, column C: " (the first ": ";
    // the explanation itself may contain more, as in "last read: 'tru'").
    std::string what = e.what();
    const auto colon = what.find(": ");
    throw InputError(source, "", "valid JSON",
                     "a syntax error at line " + std::to_string(line) + ", column " + std::to_string(col) +
                         (colon == std::string::npos ? "" : " (" + what.substr(colon + 2) + ")"));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number literal beyond the range of double (1e400) is reported as out_of_range, before its
    // value event: the tracker's pointer is where it stands.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    throw InputError(source, path.pointer(true), "a number within the range of double (about 1.8e308)",
                     "a number that overflows a double (" + (bracket == std::string::npos ? what : what.substr(bracket + 2)) + ")");
  }
}

std::string read_text_file(const std::string& path) {
  // A directory opens as an empty stream on Linux; say what it is rather than "empty JSON".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "a readable file", "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable file", std::string("none could be opened (") + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string resolve_path(const std::string& directory, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(directory) / p).lexically_normal().string();
}

nlohmann::json read_json_file(const std::string& path) { return parse_json_text(read_text_file(path), path); }

std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

void Node::fail(const std::string& expected, const std::string& found) const {
  throw InputError(file_, pointer_, expected, found);
}

void Node::expect_object() const {
  if (!value_->is_object()) fail("an object");
}

void Node::expect_array() const {
  if (!value_->is_array()) fail("an array");
}

bool Node::has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

Node Node::at(const std::string& key) const {
  expect_object();
  auto it = value_->find(key);
  if (it == value_->end()) throw InputError(file_, pointer_ + "/" + pointer_token(key), "a value for required key '" + key + "'", "no such key");
  return Node(*it, file_, pointer_ + "/" + pointer_token(key));
}

std::optional<Node> Node::find(const std::string& key) const {
  expect_object();
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  // null is not "absent": "max_weakness_N": null must not silently drop a budget.
  const Node n(*it, file_, pointer_ + "/" + pointer_token(key));
  if (it->is_null()) n.fail("a value (leave the key out for the default)", "null");
  return n;
}

Node Node::at(std::size_t index) const {
  expect_array();
  if (index >= value_->size())
    fail("an array with at least " + std::to_string(index + 1) + " entries", "an array of " + std::to_string(value_->size()));
  return Node((*value_)[index], file_, pointer_ + "/" + std::to_string(index));
}

std::size_t Node::size() const {
  expect_array();
  return value_->size();
}

void Node::allow_only(const std::vector<std::string>& allowed) const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_, pointer_ + "/" + pointer_token(it.key()), "one of the keys " + list,
                       "unknown key '" + it.key() + "'");
    }
  }
}

double Node::number() const {
  if (!value_->is_number()) fail("a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

double Node::positive_number() const {
  const double v = number();
  if (!(v > 0)) fail("a positive number");
  return v;
}

double Node::non_negative_number() const {
  const double v = number();
  if (!(v >= 0)) fail("a non-negative number");
  return v;
}

long Node::integer() const {
  if (!value_->is_number_integer()) fail("an integer");
  if (value_->is_number_unsigned() && value_->get<unsigned long>() > static_cast<unsigned long>(std::numeric_limits<long>::max()))
    fail("an integer of at most " + std::to_string(std::numeric_limits<long>::max()));
  return value_->get<long>();
}

long Node::integer(long lowest, long highest) const {
  const long v = integer();
  if (v < lowest || v > highest) fail("an integer from " + std::to_string(lowest) + " to " + std::to_string(highest));
  return v;
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("true or false");
  return value_->get<bool>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail("a string");
  return value_->get<std::string>();
}

std::vector<std::string> Node::string_list() const {
  expect_array();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.push_back(at(i).string());
  return out;
}

std::vector<double> Node::number_list() const {
  expect_array();
  std::vector<double> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.push_back(at(i).number());
  return out;
}

Eigen::VectorXd Node::vector(Eigen::Index size) const {
  expect_array();
  if (size >= 0 && static_cast<Eigen::Index>(value_->size()) != size)
    fail("an array of " + std::to_string(size) + " numbers");
  Eigen::VectorXd out(static_cast<Eigen::Index>(value_->size()));
  for (std::size_t i = 0; i < value_->size(); ++i) out(static_cast<Eigen::Index>(i)) = at(i).number();
  return out;
}

Eigen::MatrixXd Node::matrix(Eigen::Index rows, Eigen::Index cols) const {
  expect_array();
  const auto r = static_cast<Eigen::Index>(value_->size());
  if (rows >= 0 && r != rows) fail("an array of " + std::to_string(rows) + " rows");
  if (r == 0) fail("a non-empty array of rows");
  const Eigen::Index c = cols >= 0 ? cols : static_cast<Eigen::Index>(at(0).size());
  Eigen::MatrixXd out(r, c);
  for (Eigen::Index i = 0; i < r; ++i) {
    const Node row = at(static_cast<std::size_t>(i));
    row.expect_array();
    if (static_cast<Eigen::Index>(row.size()) != c) row.fail("a row of " + std::to_string(c) + " numbers");
    for (Eigen::Index j = 0; j < c; ++j) out(i, j) = row.at(static_cast<std::size_t>(j)).number();
  }
  return out;
}

LoopSpec read_loop(const Node& root, const LimbModel& model, const std::string& model_path) {
  LoopSpec spec;
  if (auto l = root.find("loop")) {
    const std::string loop = l->string();
    if (loop != "open" && loop != "closed") l->fail("\"open\" or \"closed\"");
    spec.closed = loop == "closed";
    if (spec.closed && !model.feedback)
      l->fail("a model with a feedback block to close the loop of", "none in " + model_path + " (model '" + model.name + "')");
  }
  const auto r = root.find("reflex");
  if (!r) {
    if (spec.closed) root.fail("a \"reflex\" block with the spindle scale beside \"loop\": \"closed\"", "none");
    return spec;
  }
  if (!spec.closed) r->fail("no \"reflex\" block with an open loop (set \"loop\": \"closed\")");
  r->expect_object();
  r->allow_only({"spindle_scale", "margin_fraction", "tendon_organs", "command_at", "notes"});
  const bool absolute = r->has("spindle_scale"), fraction = r->has("margin_fraction");
  if (absolute == fraction) r->fail("exactly one of \"spindle_scale\" (kP) and \"margin_fraction\" (kP as a fraction of the margin)");
  if (absolute) spec.spindle_scale = r->at("spindle_scale").non_negative_number();
  if (fraction) {
    const Node f = r->at("margin_fraction");
    const double v = f.non_negative_number();
    if (!(v < 1)) f.fail("a fraction below 1 (at the margin the loop oscillates)");
    spec.margin_fraction = v;
  }
  if (auto t = r->find("tendon_organs")) spec.tendon_organ_scale = t->boolean() ? 1.0 : 0.0;
  if (auto c = r->find("command_at")) {
    const std::string at = c->string();
    if (at != "muscle" && at != "spinal_cord") c->fail("\"muscle\" or \"spinal_cord\"");
    spec.command = at == "muscle" ? CommandEntry::muscle : CommandEntry::spinal_cord;
  }
  return spec;
}

}  // namespace io_detail
}  // namespace tremor
