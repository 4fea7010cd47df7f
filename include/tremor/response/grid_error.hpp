// A frequency or time grid that cannot be built from the values given.
#pragma once

#include <charconv>
#include <stdexcept>
#include <string>

namespace tremor {

/// Thrown by frequency_grid and check_time_grid: what the grid needed and what it was given, so
/// that a caller holding the user's value reports it at its JSON pointer or option. Being a
/// std::invalid_argument, it is a contract violation wherever a caller passed its own values.
class GridError : public std::invalid_argument {
 public:
  GridError(std::string expected, std::string found)
      : std::invalid_argument("expected " + expected + ", found " + found), expected_(std::move(expected)), found_(std::move(found)) {}
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string expected_, found_;
};

/// Shortest text that reads back as `value` (8, 0.25, 1e+300, nan), for the grids' messages.
inline std::string grid_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace tremor
