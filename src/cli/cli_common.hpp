// Shared pieces of the command-line front end.
#pragma once

#include "tremor/problem/intervention_problem.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tremor::cli {

/// A bad command-line value: exit code 2, like a bad input file.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `interpret`, which turns a command-line value into what the core takes (a name into an
/// enum, a pulse train checked): a std::invalid_argument it throws is the user's value being
/// wrong, so it becomes a UsageError (exit 2). Everywhere else invalid_argument is an internal
/// contract violation (exit 1, "internal error").
template <class F>
auto interpret_value(F&& interpret) -> decltype(interpret()) {
  try {
    return interpret();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

/// Each command file adds its subcommand and returns the action to run when it is chosen.
using Action = std::function<int()>;
struct Command {
  CLI::App* app;
  Action run;
};

Command add_response(CLI::App& app);
Command add_modes(CLI::App& app);
Command add_impulse(CLI::App& app);
Command add_simulate(CLI::App& app);
Command add_derive_jacobian(CLI::App& app);
Command add_analyse(CLI::App& app);
Command add_evaluate(CLI::App& app);
Command add_sweep(CLI::App& app);
Command add_optimise(CLI::App& app);
Command add_fit_input(CLI::App& app);

/// The checks of the commands' numeric options, in the tool's wording ("--dt: expected a positive
/// number, found nan"): CLI11's own checks let NaN through and print their range in full.
/// `what` describes the value ("a positive time step (s)").
CLI::Validator finite_number(const std::string& what);                          ///< any finite number
CLI::Validator positive_number(const std::string& what);                        ///< finite and > 0
CLI::Validator non_negative_number(const std::string& what);                    ///< finite and >= 0
CLI::Validator integer_in(long lowest, long highest);                           ///< an integer in [lowest, highest]

/// Parses "LO:HI:STEP" (Hz) into a grid; throws UsageError.
std::vector<double> parse_band(const std::string& text);
/// Writes text to `path` atomically, or to stdout when path is empty or "-".
void emit(const std::string& path, const std::string& text);
/// A progress line on stderr (only when stderr is a terminal or `force`).
void progress(const std::string& line);

/// The options of every command that turns a problem file into a results folder.
struct FolderOptions {
  std::string problem, out, gnuplot = "gnuplot";
  bool force = false, no_plots = false, quiet = false;
};
/// Adds them to `sub`: the problem file (described by `problem_help`), --out, --force,
/// --no-plots, --gnuplot and --quiet.
void add_folder_options(CLI::App* sub, FolderOptions& options, const std::string& problem_help);
/// Seconds elapsed since `start` (steady clock), for the commands' closing line.
double seconds_since(std::chrono::steady_clock::time_point start);

/// An intervention problem read, with its input scaled to its patient's measured tremor when it
/// states one (objective/input/match); what evaluate, sweep and optimise run.
InterventionProblem load_problem_in_patient_units(const std::string& path);

}  // namespace tremor::cli
