#include "tremor/problem/input_error.hpp"

#include <utility>

namespace tremor {

InputError::InputError(std::string file, std::string pointer, std::string expected, std::string found)
    : std::runtime_error(file + ": " + (pointer.empty() ? std::string("(document)") : pointer) + ": expected " +
                         expected + ", found " + found),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

}  // namespace tremor
