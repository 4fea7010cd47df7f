// The Python module `tremor` (its compiled part, tremor._core): the cli layer's second front end,
// beside the command. Like the command, it reads with io, computes with studies and takes its
// documents from report; it adds no physics of its own. Shared between the module's two files.
#pragma once

#include "tremor/model/limb_model.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace tremor::python {

namespace py = pybind11;

/// A keyword argument the caller got wrong: raised as tremor.ArgumentError (a ValueError) with
/// the argument's name, what was expected and what was found, as the command line names an option.
class ArgumentError : public std::runtime_error {
 public:
  ArgumentError(std::string argument, std::string expected, std::string found)
      : std::runtime_error(argument + ": expected " + expected + ", found " + found),
        argument_(std::move(argument)),
        expected_(std::move(expected)),
        found_(std::move(found)) {}
  const std::string& argument() const { return argument_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string argument_, expected_, found_;
};

/// A number as the command line prints it in a refusal (%.6g).
std::string number_text(double value);

/// Runs `work` on a thread of its own with the GIL released, while the calling thread waits. Every
/// 50 ms the caller takes the GIL back: it passes the latest progress (done, total) to `progress`
/// (when not None) and checks for signals. Ctrl-C (or an exception from `progress`) asks `work` to
/// stop: the next report() throws, a placement search stops after the placements in flight, and
/// once `work` has returned the KeyboardInterrupt (or the callback's exception) is raised. A
/// computation that reports nothing runs to its end first. Nothing `work` wrote through a
/// ResultsFolder it had not committed remains.
class Interruptible {
 public:
  /// Called by `work`, from any thread: records progress (total 0: a checkpoint that records
  /// nothing); throws when the caller asked to stop.
  using Report = std::function<void(std::size_t done, std::size_t total)>;
  static void run(const std::function<void(const Report&)>& work, const py::object& progress);
};

void bind_model(py::module_& m);

}  // namespace tremor::python
