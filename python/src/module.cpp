// _dctsync: the native half of the Python package `dctsync`, a thin layer over apps/entry.
// Runs release the GIL on a worker thread while the calling thread watches for Ctrl-C; a progress
// callback that raises (KeyboardInterrupt included) stops a tune or a calibration's solve at its next
// evaluation, and the exception reaches the caller with nothing written.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "apps/entry/entry_points.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/json_text.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace dctsync::python {
namespace {

using Request = std::tuple<std::optional<std::string>, std::optional<std::string>, std::optional<std::string>,
                           std::vector<std::string>>;

// (scenario, config file, config JSON text, sets) as the entry points take it; a dict's text is
// read as a --config file named "config".
config::ConfigRequest ToRequest(const Request& r) {
  config::ConfigRequest request;
  request.scenario_name = std::get<0>(r);
  request.config_file = std::get<1>(r);
  if (const auto& text = std::get<2>(r)) {
    request.config_file = "config";
    request.config_text = *text;
  }
  request.sets = std::get<3>(r);
  return request;
}

// A Python exception raised by a callback on the worker thread or by Ctrl-C; the first one wins.
class PendingError {
 public:
  void Keep(py::error_already_set error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_.emplace(std::move(error));
    stop_ = true;
  }
  bool stop() const { return stop_; }
  void RaiseIfAny() {
    if (error_) throw std::move(*error_);
  }

 private:
  std::mutex mutex_;
  std::optional<py::error_already_set> error_;
  std::atomic<bool> stop_ = false;
};

// Runs `work` on a worker thread without the GIL; meanwhile checks for signals every 50 ms so that
// Ctrl-C stops the run (through `pending`). Raises the pending Python exception, else rethrows
// what `work` threw, else returns its result.
template <class Work>
apps::RunOutput RunWithoutGil(Work work, PendingError& pending) {
  std::optional<apps::RunOutput> result;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work());
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) pending.Keep(py::error_already_set());
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  pending.RaiseIfAny();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

// Calls a Python progress callback with `info` under the GIL; an exception it raises stops the run.
void Report(const py::object& callback, PendingError& pending, const std::function<py::dict()>& info) {
  if (callback.is_none() || pending.stop()) return;
  py::gil_scoped_acquire gil;
  try {
    callback(info());
  } catch (py::error_already_set& e) {
    pending.Keep(std::move(e));
  }
}

// Converts JSON documents into Python objects, the objects json.loads makes of config::JsonText's
// bytes (a non-finite double, written as null, is None); each key string is made once.
class PythonObjects {
 public:
  py::object Of(const config::Json& j) {
    switch (j.type()) {
      case config::Json::value_t::object: {
        py::dict out;
        for (auto it = j.begin(); it != j.end(); ++it)
          if (PyDict_SetItem(out.ptr(), Key(it.key()).ptr(), Of(*it).ptr()) != 0) throw py::error_already_set();
        return out;
      }
      case config::Json::value_t::array: {
        py::list out(j.size());
        for (std::size_t i = 0; i < j.size(); ++i) PyList_SET_ITEM(out.ptr(), static_cast<py::ssize_t>(i), Of(j[i]).release().ptr());
        return out;
      }
      case config::Json::value_t::number_float: {
        const double v = j.get<double>();
        return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
      }
      case config::Json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
      case config::Json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
      case config::Json::value_t::boolean: return py::bool_(j.get<bool>());
      case config::Json::value_t::string: return py::str(j.get_ref<const std::string&>());
      default: return py::none();  // null (no document holds binary values)
    }
  }

 private:
  const py::str& Key(const std::string& key) {
    auto it = keys_.find(key);
    if (it == keys_.end()) it = keys_.emplace(key, py::str(key)).first;
    return it->second;
  }
  std::unordered_map<std::string, py::str> keys_;
};

// (status, {JSON file name: document as Python objects}, {file name: bytes} (with the JSON files'
// bytes only when `render`), [closing lines], {trace column: array} or None).
py::tuple ToPython(const apps::RunOutput& output, bool render) {
  py::dict documents;
  PythonObjects objects;
  for (const auto& d : output.documents) documents[py::str(d.name)] = objects.Of(d.document);
  py::dict files;
  const auto rendered = render ? apps::RenderedFiles(output) : std::vector<reports::OutputFile>{};
  for (const auto& f : render ? rendered : output.files) files[py::str(f.name)] = py::bytes(f.content);
  py::object trace = py::none();
  if (output.trace) {
    py::dict columns;
    const std::size_t rows = output.trace->rows();
    for (const auto& name : output.trace->columns()) {
      py::array_t<double> column(static_cast<py::ssize_t>(rows));
      auto values = column.mutable_unchecked<1>();
      for (std::size_t i = 0; i < rows; ++i) values(static_cast<py::ssize_t>(i)) = output.trace->Value(i, name);
      columns[py::str(name)] = column;
    }
    trace = columns;
  }
  return py::make_tuple(output.status, documents, files, output.messages, trace);
}

std::filesystem::path Folder(const std::optional<std::string>& out) { return out ? *out : std::string(); }

py::tuple Design(const Request& r, const std::optional<std::string>& out) {
  PendingError pending;
  const auto request = ToRequest(r);
  return ToPython(RunWithoutGil([&] { return apps::RunDesignCommand(request, Folder(out)); }, pending), out.has_value());
}

py::tuple Simulate(const Request& r, bool open_loop, bool trace, int tooth_offsets, bool render) {
  const auto request = ToRequest(r);
  std::optional<apps::RunOutput> output;
  {
    py::gil_scoped_release release;  // a simulation is short: it runs on this thread
    output.emplace(apps::RunSimulateCommand(
        request, {.open_loop = open_loop, .record_trace = trace, .tooth_offsets = tooth_offsets}));
  }
  return ToPython(*output, render);
}

py::tuple Reproduce(const Request& r, const std::optional<std::string>& out) {
  PendingError pending;
  const auto request = ToRequest(r);
  return ToPython(RunWithoutGil([&] { return apps::RunReproduceCommand(request, Folder(out)); }, pending), out.has_value());
}

py::tuple Tune(const Request& r, const std::optional<std::string>& out, const py::object& progress) {
  PendingError pending;
  const auto request = ToRequest(r);
  const apps::TuneProgressFactory factory = [&](const config::Config& base) -> optimize::TuneProgressCallback {
    const int budget = base.tune.max_evaluations / base.tune.ensemble;  // each tune's share, as the CLI shows it
    return [&pending, &progress, budget](const optimize::TuneProgress& t) {
      Report(progress, pending, [&] {
        return py::dict("point"_a = t.point, "points"_a = t.points, "member"_a = t.member, "members"_a = t.members,
                        "round"_a = t.round, "rounds"_a = t.rounds,
                        "evaluations"_a = t.evaluations_before + t.solver.evaluations, "max_evaluations"_a = budget,
                        "best_objective"_a = t.solver.best_objective,
                        "elapsed_s"_a = t.elapsed_before_s + t.solver.elapsed_s, "worst_case"_a = t.worst_case);
      });
      return !pending.stop();
    };
  };
  // The factory is needed for signals too: without a callback, Ctrl-C must still stop the solve.
  return ToPython(RunWithoutGil([&] { return apps::RunTuneCommand(request, Folder(out), factory); }, pending), out.has_value());
}

py::tuple Calibrate(const Request& r, const std::optional<std::string>& out, const py::object& progress) {
  PendingError pending;
  const auto request = ToRequest(r);
  const apps::CalibrateProgressFactory factory = [&](const config::Config& base) -> optimize::ProgressCallback {
    const int budget = base.calibrate.solver.max_evaluations;
    return [&pending, &progress, budget](const optimize::Progress& p) {
      Report(progress, pending, [&] {
        return py::dict("evaluations"_a = p.evaluations, "max_evaluations"_a = budget,
                        "best_objective"_a = p.best_objective, "elapsed_s"_a = p.elapsed_s);
      });
      return !pending.stop();
    };
  };
  return ToPython(RunWithoutGil([&] { return apps::RunCalibrateCommand(request, Folder(out), factory); }, pending), out.has_value());
}

py::tuple Sweep(const Request& r, const std::string& out, int jobs, const py::object& progress) {
  PendingError pending;
  const auto request = ToRequest(r);
  optimize::sweep::SweepRunOptions options;
  options.jobs = jobs;
  if (!progress.is_none())
    options.progress = [&](const optimize::sweep::SweepProgress& p) {
      Report(progress, pending, [&] {
        return py::dict("done_cases"_a = p.done_cases, "total_cases"_a = p.total_cases, "failed_rows"_a = p.failed_rows,
                        "elapsed_s"_a = p.elapsed_s);
      });
    };
  return ToPython(RunWithoutGil([&] { return apps::RunSweepCommand(request, out, options); }, pending), false);
}

std::string Dump(const Request& r) { return config::JsonText(config::WriteJson(apps::ResolveRequest(ToRequest(r)).config)); }

std::vector<std::pair<std::string, std::string>> Scenarios() {
  std::vector<std::pair<std::string, std::string>> list;
  for (const auto& s : sim::BuiltinScenarios()) list.emplace_back(s.name, s.summary);
  return list;
}

}  // namespace
}  // namespace dctsync::python

PYBIND11_MODULE(_dctsync, m) {
  using namespace dctsync::python;
  m.doc() = "Native entry points of dctsync; use the `dctsync` package, which wraps them.";
  m.attr("version") = DCTSYNC_VERSION;
  // config::InputError becomes dctsync.InputError(message, field, value, unit, rule).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dctsync::config::InputError& e) {
      const auto& d = e.detail();
      const py::object type = py::module_::import("dctsync._errors").attr("InputError");
      const auto text = [](const std::string& s) -> py::object {
        if (s.empty()) return py::none();
        return py::str(s);
      };
      PyErr_SetObject(type.ptr(), py::make_tuple(e.what(), text(d.field), text(d.value), text(d.unit), text(d.rule)).ptr());
    }
  });
  m.def("design", &Design, py::arg("request"), py::arg("out"));
  m.def("simulate", &Simulate, py::arg("request"), py::arg("open_loop"), py::arg("trace"), py::arg("tooth_offsets"), py::arg("render"));
  m.def("reproduce", &Reproduce, py::arg("request"), py::arg("out"));
  m.def("tune", &Tune, py::arg("request"), py::arg("out"), py::arg("progress"));
  m.def("calibrate", &Calibrate, py::arg("request"), py::arg("out"), py::arg("progress"));
  m.def("sweep", &Sweep, py::arg("request"), py::arg("out"), py::arg("jobs"), py::arg("progress"));
  m.def("dump", &Dump, py::arg("request"));
  m.def("scenarios", &Scenarios);
  m.def("write_outputs", [](const std::string& folder, const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<dctsync::reports::OutputFile> outputs;
    for (const auto& [name, content] : files) outputs.push_back({name, content});
    dctsync::reports::WriteOutputs(folder, outputs);
  });
}
