// tremor._core: the compiled part of the Python module. The package (tremor/__init__.py) wraps it
// with paths, dicts and result types; this file holds the error translation, the interruptible
// runner and the three studies of an intervention problem (evaluate, sweep, optimise), whose
// results are the command line's JSON documents, parsed.
#include "bindings.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/problem/input_error.hpp"
#include "tremor/report/evaluation_report.hpp"
#include "tremor/report/files.hpp"
#include "tremor/report/ranking_report.hpp"
#include "tremor/report/sweep_report.hpp"
#include "tremor/response/response_batch.hpp"
#include "tremor/studies/evaluation_study.hpp"
#include "tremor/studies/patient_input.hpp"
#include "tremor/studies/ranking_study.hpp"
#include "tremor/studies/sweep_study.hpp"

#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

namespace tremor::python {

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

namespace {

/// Thrown by a Report when the caller asked the computation to stop.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace

void Interruptible::run(const std::function<void(const Report&)>& work, const py::object& progress) {
  struct State {
    std::mutex mutex;
    std::condition_variable changed;
    bool finished = false, fresh = false;
    std::size_t done = 0, total = 0;
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
  };
  auto state = std::make_shared<State>();
  const Report report = [state](std::size_t done, std::size_t total) {
    if (state->stop) throw Cancelled();
    if (total == 0) return;  // a checkpoint only
    {
      std::lock_guard<std::mutex> lock(state->mutex);
      state->done = done;
      state->total = total;
      state->fresh = true;
    }
    state->changed.notify_all();
  };
  std::thread worker([state, &work, report] {
    try {
      work(report);
    } catch (...) {
      state->failure = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(state->mutex);
      state->finished = true;
    }
    state->changed.notify_all();
  });
  std::optional<py::error_already_set> pending;  // Ctrl-C, or the progress callback's exception
  while (true) {
    bool finished = false, fresh = false;
    std::size_t done = 0, total = 0;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(state->mutex);
      state->changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return state->finished || state->fresh; });
      finished = state->finished;
      fresh = state->fresh;
      state->fresh = false;
      done = state->done;
      total = state->total;
    }
    if (fresh && !pending && !progress.is_none()) {
      try {
        progress(done, total);
      } catch (py::error_already_set& e) {
        pending.emplace(std::move(e));
        state->stop = true;
      }
    }
    if (!pending && PyErr_CheckSignals() != 0) {
      pending.emplace();  // takes the KeyboardInterrupt the signal handler raised
      state->stop = true;
    }
    if (finished) break;
  }
  worker.join();
  if (pending) throw *pending;
  if (state->failure) std::rethrow_exception(state->failure);
}

namespace {

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

/// A problem given as a dict (in the problem file's format) or as a path. A dict's relative paths
/// (its model, measurements) resolve in `directory`, and errors name it "<dict>".
InterventionProblem read_problem(const py::object& problem, const std::string& directory) {
  if (py::isinstance<py::dict>(problem)) {
    const std::string text = py::module_::import("json").attr("dumps")(problem).cast<std::string>();
    py::gil_scoped_release release;
    return parse_intervention_problem(text, "<dict>", directory);
  }
  const std::string path = problem.cast<std::string>();
  py::gil_scoped_release release;
  return load_intervention_problem(path);
}

struct FolderArgs {
  std::optional<std::string> out;
  bool force = false, plots = false;
  std::string gnuplot = "gnuplot";
};

std::unique_ptr<ResultsFolder> open_folder(const FolderArgs& f, const InterventionProblem& problem) {
  if (!f.out) return nullptr;
  const std::vector<std::string> inputs = files_read(problem);
  return std::make_unique<ResultsFolder>(*f.out, f.force, std::vector<std::filesystem::path>(inputs.begin(), inputs.end()));
}

/// What the three studies of a problem share: the problem read, `refuse` (its checks, before any
/// work), the patient's input, the results folder opened, `run` (the study: its document, and its
/// files written into the folder when there is one), then the folder committed unless a stop was
/// asked for meanwhile. Returns the document, parsed.
template <class Refuse, class Run>
py::object run_problem_study(const py::object& problem_arg, const std::string& directory, const FolderArgs& f, const py::object& progress,
                             Refuse refuse, Run run) {
  InterventionProblem problem = read_problem(problem_arg, directory);
  refuse(problem);
  std::string json;
  Interruptible::run(
      [&](const Interruptible::Report& report) {
        apply_patient_input(problem);
        const std::unique_ptr<ResultsFolder> folder = open_folder(f, problem);
        json = run(problem, report, folder.get());
        if (folder) {
          report(0, 0);  // a stop asked for while the files were written leaves none of them
          folder->commit();
        }
      },
      progress);
  return json_loads(json);
}

py::object evaluate(const py::object& problem_arg, const std::string& directory, const FolderArgs& f, const py::object& progress) {
  const auto refuse = [](const InterventionProblem& problem) {
    if (problem.design.interventions.empty())
      throw InputError(problem.path, "/interventions", "an \"interventions\" list with at least one intervention to evaluate", "none");
  };
  const auto run = [&f](const InterventionProblem& problem, const Interruptible::Report& report, const ResultsFolder* folder) {
    report(0, 1);
    EvaluationResult result;
    try {
      result = evaluate_problem(problem);
    } catch (const DesignError& e) {
      throw InputError(problem.path, "/interventions", "interventions that keep the model physical", e.what());
    }
    report(1, 1);
    if (folder) {
      write_evaluation_report(result, *folder, InterventionReportOptions{f.plots, f.gnuplot});
      if (result.designed_model) folder->write("designed_model.json", model_to_json(*result.designed_model));
    }
    return evaluation_json(result);
  };
  return run_problem_study(problem_arg, directory, f, progress, refuse, run);
}

py::object sweep(const py::object& problem_arg, const std::string& directory, const FolderArgs& f, const py::object& progress) {
  const auto refuse = [](const InterventionProblem& problem) {
    if (const SweepSize size = sweep_size(problem); size.too_large()) throw InputError(problem.path, "/sweep", size.expected(), size.found());
  };
  const auto run = [&f](const InterventionProblem& problem, const Interruptible::Report& report, const ResultsFolder* folder) {
    report(0, 1);
    SweepStudy result;
    try {
      result = run_sweep_study(problem);
    } catch (const DesignError& e) {
      throw InputError(problem.path, "/sweep/scales", "scales whose additions keep the model physical", e.what());
    }
    report(1, 1);
    if (folder) write_sweep_report(result, problem, *folder, InterventionReportOptions{f.plots, f.gnuplot});
    return sweep_json(result, problem);
  };
  return run_problem_study(problem_arg, directory, f, progress, refuse, run);
}

py::object optimise(const py::object& problem_arg, const std::string& directory, std::optional<int> threads, std::optional<std::string> library,
                    std::optional<std::string> algorithm, const FolderArgs& f, const py::object& progress) {
  const auto refuse = [&](InterventionProblem& problem) {
    if (!problem.search) throw InputError(problem.path, "/candidates", "a list of candidate interventions for optimise", "none");
    if (library) {
      if (*library != "nlopt" && *library != "ipopt") throw ArgumentError("library", "\"nlopt\" or \"ipopt\"", "'" + *library + "'");
      problem.search->optimiser.library = *library;
    }
    if (algorithm) {
      if (problem.search->optimiser.library == "ipopt")
        throw ArgumentError("algorithm", "no NLopt algorithm with the Ipopt library", "'" + *algorithm + "'");
      if (!known_nlopt_algorithm(*algorithm))
        throw ArgumentError("algorithm", "an NLopt algorithm name (offered: " + nlopt_algorithm_list() + ")", "'" + *algorithm + "'");
      problem.search->optimiser.algorithm = *algorithm;
    }
    if (threads) {
      if (*threads < 1 || *threads > 64) throw ArgumentError("threads", "a whole number from 1 to 64", std::to_string(*threads));
      problem.search->threads = *threads;
    }
  };
  const auto run = [&f](const InterventionProblem& problem, const Interruptible::Report& report, const ResultsFolder* folder) {
    const RankingStudy study = run_ranking_study(problem, report);
    if (folder) {
      RankingReportOptions ro;
      ro.plots = f.plots;
      ro.gnuplot = f.gnuplot;
      write_ranking_report(problem, study, *folder, ro);
      if (study.best_model) folder->write("best_model.json", model_to_json(*study.best_model));
    }
    return ranking_json(problem, study);
  };
  return run_problem_study(problem_arg, directory, f, progress, refuse, run);
}

/// The benchmark's peer: seconds per call of the C++ routes behind Model.response("full"), timed
/// in C++ with no Python between the calls. "batch" is the kernel writing into one preallocated
/// buffer (what Model.response runs); "sweep" is tremor::sweep, a C++ caller's usual call.
double time_response_cpp(const LimbModel& model, const std::vector<double>& frequencies_hz, int repeats, const std::string& route) {
  if (repeats < 1) throw ArgumentError("repeats", "at least 1", std::to_string(repeats));
  if (route != "batch" && route != "sweep") throw ArgumentError("route", "\"batch\" or \"sweep\"", "'" + route + "'");
  py::gil_scoped_release release;
  std::vector<std::complex<double>> buffer(frequencies_hz.size() * static_cast<std::size_t>(model.dof_count() * model.muscle_count()));
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    if (route == "batch") {
      std::vector<double> omegas(frequencies_hz.size());
      for (std::size_t i = 0; i < omegas.size(); ++i) omegas[i] = angular_frequency(frequencies_hz[i]);
      ResponseBatch(model).full(omegas.data(), omegas.size(), buffer.data());
    } else {
      const FrequencySweep s = tremor::sweep(model, frequencies_hz, Submodel::full);
      if (s.values.empty()) buffer[0] = 0;
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

void translate_errors() {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    const auto raise = [](const char* name, py::object instance) {
      py::object type = py::module_::import("tremor.errors").attr(name);
      PyErr_SetObject(type.ptr(), instance.ptr());
    };
    const auto errors = [] { return py::module_::import("tremor.errors"); };
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise("InputError", errors().attr("InputError")(e.what(), e.file(), e.pointer(), e.expected(), e.found()));
    } catch (const ModelError& e) {
      // A model made unphysical is the caller's design (the command's exit code 2).
      raise("DesignError", errors().attr("DesignError")(e.what()));
    } catch (const DesignError& e) {
      raise("DesignError", errors().attr("DesignError")(e.what()));
    } catch (const ArgumentError& e) {
      raise("ArgumentError", errors().attr("ArgumentError")(e.what(), e.argument(), e.expected(), e.found()));
    } catch (const OutputError& e) {
      raise("OutputError", errors().attr("OutputError")(e.what()));
    } catch (const std::logic_error& e) {
      // A contract violation inside the tool, as the command line's "internal error".
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    }
  });
}

}  // namespace

}  // namespace tremor::python

PYBIND11_MODULE(_core, m) {
  using namespace tremor::python;
  m.doc() = "The compiled core of the tremor package (use `import tremor`).";
  m.attr("__version__") = TREMOR_VERSION;
  translate_errors();
  bind_model(m);
  // evaluate and sweep take the same arguments; the package (tremor/__init__.py) documents them.
  for (const auto& [name, study] : {std::pair{"evaluate", &evaluate}, std::pair{"sweep", &sweep}})
    m.def(
        name,
        [study = study](const py::object& problem, const std::string& directory, std::optional<std::string> out, bool force, bool plots,
                        std::string gnuplot, const py::object& progress) {
          return study(problem, directory, FolderArgs{std::move(out), force, plots, std::move(gnuplot)}, progress);
        },
        py::arg("problem"), py::arg("directory"), py::arg("out"), py::arg("force"), py::arg("plots"), py::arg("gnuplot"), py::arg("progress"));
  m.def(
      "optimise",
      [](const py::object& problem, const std::string& directory, std::optional<int> threads, std::optional<std::string> library,
         std::optional<std::string> algorithm, std::optional<std::string> out, bool force, bool plots, std::string gnuplot,
         const py::object& progress) {
        return optimise(problem, directory, threads, std::move(library), std::move(algorithm),
                        FolderArgs{std::move(out), force, plots, std::move(gnuplot)}, progress);
      },
      py::arg("problem"), py::arg("directory"), py::arg("threads"), py::arg("library"), py::arg("algorithm"), py::arg("out"), py::arg("force"),
      py::arg("plots"), py::arg("gnuplot"), py::arg("progress"));
  m.def("_time_response_cpp", &time_response_cpp, py::arg("model"), py::arg("frequencies_hz"), py::arg("repeats"), py::arg("route"),
        "Seconds per call of the C++ route (\"batch\" or \"sweep\") behind Model.response, timed in C++ (the benchmark's peer).");
}
