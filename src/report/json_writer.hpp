// Private helper of the report layer: a small ordered JSON document for the result files.
//
// The report layer formats results as JSON without the io layer's parser (the layer rule keeps
// nlohmann-json in io, and io sits below the studies whose results are written here). Objects
// keep their keys in insertion order; numbers print as the shortest decimal that reads back to
// the same double, in the notation of the io layer's writer (fixed for decimal exponents -4 to 15,
// "1e-05" style outside, "2.0" for whole doubles); NaN and infinity print as null.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tremor::report_detail {

class Json {
 public:
  Json() = default;  ///< null
  Json(std::nullptr_t) {}
  Json(bool v) : kind_(Kind::boolean), boolean_(v) {}
  Json(double v) : kind_(Kind::real), real_(v) {}
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Json(T v) : kind_(Kind::integer), integer_(static_cast<long long>(v)) {}
  Json(const char* v) : kind_(Kind::string), string_(v) {}
  Json(std::string v) : kind_(Kind::string), string_(std::move(v)) {}
  /// An object from {{"key", value}, ...}.
  Json(std::initializer_list<std::pair<std::string, Json>> members);
  /// An array of the vector's elements (nested vectors become nested arrays).
  template <class T>
  Json(const std::vector<T>& values) : kind_(Kind::array) {
    for (const auto& v : values) elements_.emplace_back(v);
  }

  static Json array() { Json j; j.kind_ = Kind::array; return j; }
  static Json object() { Json j; j.kind_ = Kind::object; return j; }

  /// The member `key` of an object (a null value becomes an empty object first); added if absent.
  Json& operator[](const std::string& key);
  /// Appends to an array (a null value becomes an empty array first).
  void push_back(Json value);
  std::size_t size() const { return kind_ == Kind::array ? elements_.size() : members_.size(); }

  /// The document as text: `indent` spaces per level and one element per line, or on one line
  /// without spaces when indent < 0.
  std::string dump(int indent = -1) const;

 private:
  enum class Kind { null, boolean, integer, real, string, array, object };
  void write(std::string& out, int indent, int depth) const;

  Kind kind_ = Kind::null;
  bool boolean_ = false;
  long long integer_ = 0;
  double real_ = 0;
  std::string string_;
  std::vector<Json> elements_;
  std::vector<std::pair<std::string, Json>> members_;
};

/// A number, null when it is not finite (the result formats document that NaN reads as null).
inline Json number_json(double v) { return Json(v); }
Json to_json(const Eigen::VectorXd& v);
Json to_json(const Eigen::MatrixXd& m);  ///< an array of rows

}  // namespace tremor::report_detail
