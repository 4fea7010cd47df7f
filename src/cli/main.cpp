// tremor: tremor propagation in the upper limb and the design of suppression interventions.
#include "cli_common.hpp"

#include "tremor/problem/input_error.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/model/limb_model.hpp"
#include "tremor/report/files.hpp"
#include "tremor/response/frequency_response.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace tremor::cli {

namespace {

/// A validator that parses its option's text as a double and refuses it unless `accept` holds.
CLI::Validator number_check(const std::string& what, bool (*accept)(double)) {
  return CLI::Validator(
      [what, accept](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !accept(v)) return "expected " + what + ", found " + text;
        return {};
      },
      "", "");
}

}  // namespace

CLI::Validator finite_number(const std::string& what) {
  return number_check(what, [](double v) { return std::isfinite(v); });
}
CLI::Validator positive_number(const std::string& what) {
  return number_check(what, [](double v) { return std::isfinite(v) && v > 0; });
}
CLI::Validator non_negative_number(const std::string& what) {
  return number_check(what, [](double v) { return std::isfinite(v) && v >= 0; });
}
CLI::Validator integer_in(long lowest, long highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) -> std::string {
        long v = 0;
        if (!CLI::detail::lexical_cast(text, v) || v < lowest || v > highest)
          return "expected an integer from " + std::to_string(lowest) + " to " + std::to_string(highest) + ", found " + text;
        return {};
      },
      "INT in [" + std::to_string(lowest) + " - " + std::to_string(highest) + "]", "");
}

std::vector<double> parse_band(const std::string& text) {
  double lo = 0, hi = 0, step = 0;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> lo >> c1 >> hi >> c2 >> step) || c1 != ':' || c2 != ':' || !in.eof())
    throw UsageError("--band: expected LO:HI:STEP in Hz (for example 4:12:0.5), found '" + text + "'");
  try {
    return frequency_grid(lo, hi, step);
  } catch (const GridError& e) {
    throw UsageError("--band: expected " + e.expected() + ", found " + e.found() + " in '" + text + "'");
  }
}

void emit(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    std::cout.flush();
    // A full disk or a closed pipe: the output is incomplete, so the run has failed.
    if (!std::cout) throw OutputError(std::string("cannot write standard output: ") + std::strerror(errno));
  } else {
    write_file_atomically(path, text);
  }
}

void progress(const std::string& line) {
  if (::isatty(STDERR_FILENO)) std::cerr << "\r" << line << "\033[K" << std::flush;
  else std::cerr << line << "\n";
}

void add_folder_options(CLI::App* sub, FolderOptions& o, const std::string& problem_help) {
  sub->add_option("problem", o.problem, problem_help)->required();
  sub->add_option("--out", o.out, "Results folder to create (default results/<problem name>); written whole or not at all");
  sub->add_flag("--force", o.force, "Replace the results folder if it exists (only once the new one is complete)");
  sub->add_flag("--no-plots", o.no_plots, "Skip the figures (their gnuplot scripts, the CSVs and everything else are still written)");
  sub->add_option("--gnuplot", o.gnuplot, "gnuplot executable used to draw the figures (SVG and PNG)")->capture_default_str();
  sub->add_flag("--quiet", o.quiet, "No progress lines on stderr");
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace tremor::cli

int main(int argc, char** argv) {
  using namespace tremor::cli;
  CLI::App app{"tremor: tremor propagation in the upper limb (Corie & Charles 2019 model) and the design of\n"
               "suppression interventions. Exit codes: 0 success, 1 failed run or internal error, 2 bad input.",
               "tremor"};
  app.require_subcommand(1);
  // A bad command line reads like every other refusal, on one line: "tremor: error: --dt: expected
  // ..., found ...".
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    std::string what = e.what();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {  // "The following arguments were not expected: ..."
      const auto colon = what.find(": ");
      what = "expected only the options and arguments of the command (see --help), found " +
             (colon == std::string::npos ? what : what.substr(colon + 2));
    }
    return "tremor: error: " + what + "\n";
  });
  app.set_version_flag("--version", std::string("tremor 0.1.0"));
  std::vector<Command> commands{add_response(app), add_modes(app), add_impulse(app), add_simulate(app), add_derive_jacobian(app),
                                add_analyse(app), add_evaluate(app), add_sweep(app), add_optimise(app),
                                add_fit_input(app)};
  // The command list of `tremor --help` shows two lines per command; the rest of a long
  // description moves to the end of that command's own --help.
  for (auto& c : commands) {
    const std::string d = c.app->get_description();
    std::size_t cut = d.find('\n');
    if (cut != std::string::npos) cut = d.find('\n', cut + 1);
    if (cut != std::string::npos && cut + 1 < d.size()) {
      c.app->description(d.substr(0, cut));
      c.app->footer(d.substr(cut + 1));
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const tremor::InputError& e) {
    std::cerr << "tremor: error: " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "tremor: error: " << e.what() << "\n";
    return 2;
  } catch (const tremor::ModelError& e) {
    std::cerr << "tremor: error: the model is refused: " << e.what() << "\n";
    return 2;
  } catch (const tremor::OutputError& e) {
    std::cerr << "tremor: error: " << e.what() << "\n";
    return 1;
  } catch (const std::logic_error& e) {
    // A broken contract inside the tool (a size mismatch, a call out of order): not the user's
    // input, which the io layer and the commands check before the core sees it.
    std::cerr << "tremor: internal error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tremor: failed: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
