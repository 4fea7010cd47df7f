// Errors in input files: every one names the file, the JSON pointer, what was expected and what
// was found. The command line turns them into exit code 2. Thrown by the io layer while parsing,
// and by a study that finds a problem unfit for its command (evaluate without interventions).
#pragma once

#include <stdexcept>
#include <string>

namespace tremor {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string pointer, std::string expected, std::string found);
  const std::string& file() const noexcept { return file_; }
  const std::string& pointer() const noexcept { return pointer_; }
  const std::string& expected() const noexcept { return expected_; }
  const std::string& found() const noexcept { return found_; }

 private:
  std::string file_, pointer_, expected_, found_;
};

}  // namespace tremor
