// Private helper of the io layer: typed access to a JSON document that reports every failure as an
// InputError with file, JSON pointer, expected and found.
#pragma once

#include "tremor/problem/input_error.hpp"
#include "tremor/problem/loop_spec.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tremor::io_detail {

/// Short description of a JSON value for "found ...": its type and, if small, its text.
std::string describe(const nlohmann::json& value);

/// Parses a whole file; throws InputError for an unreadable file or malformed JSON.
/// A file's whole text; InputError (expected a readable file) for a directory or a file that cannot be opened.
std::string read_text_file(const std::string& path);
nlohmann::json read_json_file(const std::string& path);
nlohmann::json parse_json_text(const std::string& text, const std::string& source);
/// `relative` as it stands when absolute, else inside `directory` (a problem file's folder).
std::string resolve_path(const std::string& directory, const std::string& relative);

class Node {
 public:
  Node(const nlohmann::json& value, std::string file, std::string pointer)
      : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const;
  [[noreturn]] void fail(const std::string& expected) const { fail(expected, describe(*value_)); }

  bool has(const std::string& key) const;
  Node at(const std::string& key) const;  ///< required member
  /// An optional member: nullopt when the key is absent; fails when it holds null.
  std::optional<Node> find(const std::string& key) const;
  Node at(std::size_t index) const;
  std::size_t size() const;  ///< array length (fails unless an array)
  void expect_object() const;
  void expect_array() const;
  /// Fails for any member not in `allowed` (catches misspelt keys).
  void allow_only(const std::vector<std::string>& allowed) const;

  double number() const;
  double positive_number() const;
  double non_negative_number() const;
  long integer() const;
  long integer(long lowest, long highest) const;  ///< fails outside [lowest, highest]
  bool boolean() const;
  std::string string() const;
  std::vector<std::string> string_list() const;
  std::vector<double> number_list() const;
  Eigen::VectorXd vector(Eigen::Index size = -1) const;  ///< -1: any length
  Eigen::MatrixXd matrix(Eigen::Index rows = -1, Eigen::Index cols = -1) const;

 private:
  const nlohmann::json* value_;
  std::string file_, pointer_;
};

/// "loop" ("open" or "closed") and "reflex" of a problem's root, for its model (read from
/// `model_path`): closing the loop needs the model's feedback block.
LoopSpec read_loop(const Node& root, const LimbModel& model, const std::string& model_path);

/// Escapes a key for use in a JSON pointer (RFC 6901: ~ as ~0, / as ~1).
std::string pointer_token(const std::string& key);

}  // namespace tremor::io_detail
