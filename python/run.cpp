// drpack.Pipeline and drpack.run: the pipeline's stages from Python, with its stage cache and
// resume, progress to a Python callback, the GIL released while a stage runs, and Ctrl-C turned
// into a checkpoint and a KeyboardInterrupt. Results: StageResult, Fits and Summary.
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "drpack/core/error.hpp"
#include "drpack/pipeline/pipeline.hpp"
#include "drpack/protocol/stage.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace drpack::python {

namespace {

// Often enough for a notebook's bar and for Ctrl-C to act within a fraction of a second.
constexpr double progress_every_seconds = 0.2;

// Runs a pipeline with the GIL released. The stage threads reach the Python callback through
// callback_ (a pointer that does not move): copying a py::object there would change its reference
// count without holding the GIL.
class PyPipeline {
 public:
  PyPipeline(const Case& c, const std::string& out, py::object progress, int threads)
      : callback_(std::make_unique<py::object>(std::move(progress))) {
    CaseConfig config = c.config;
    if (threads > 0) config.threads = threads;
    pipeline_ = std::make_unique<Pipeline>(std::move(config), c.text, out);  // takes the output lock
    pipeline_->set_progress([cb = callback_.get()](const StageProgress& p) { relay(*cb, p); },
                            progress_every_seconds);
  }

  template <class F>
  auto call(F&& f) {
    // The stop request is process-wide: one left by an interrupted run would stop this one at once.
    clear_stop();
    Pipeline& p = pipeline();
    py::gil_scoped_release release;
    return f(p);
  }

  Pipeline& pipeline() {
    if (!pipeline_) throw Error("this Pipeline is closed");
    return *pipeline_;
  }
  void close() { pipeline_.reset(); }  // releases the output folder's lock

 private:
  // Called from a stage's thread without the GIL. A Ctrl-C seen here (by the signal check or
  // raised inside the callback) asks the stage to stop: it writes its checkpoint and throws
  // Interrupted, which reaches Python as KeyboardInterrupt. Other Python errors end the stage.
  static void relay(const py::object& callback, const StageProgress& p) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback.is_none()) callback(p);
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_KeyboardInterrupt)) throw;
      request_stop();
    }
  }

  std::unique_ptr<py::object> callback_;
  std::unique_ptr<Pipeline> pipeline_;
};

// One read-only attribute per key a record's description names (io/results.hpp): its value in
// the record's JSON as Python objects, None where the record has none.
template <class T>
void bind_described(py::class_<T>& cls, const record::RecordDoc& doc, std::function<json(const T&)> json_of) {
  for (const record::FieldDoc& f : doc.fields)
    for (const std::string& key : f.keys)
      cls.def_property_readonly(
          key.c_str(),
          [json_of, key](const T& x) -> py::object {
            const json j = json_of(x);
            return j.contains(key) ? to_python(j[key]) : py::none();
          },
          f.help.c_str());
}

struct Summary {
  RunSummary s;
  std::string out;
};

Summary read_run_summary(const std::string& out) {
  const std::string path = out + "/summary.json";
  if (!std::ifstream(path))
    throw InputError(path, "no summary: run the whole pipeline (drpack.run) into this folder first");
  return {read_summary(path), out};
}

void bind_progress(py::module_& m) {
  py::class_<StageProgress>(m, "Progress", "A running stage's progress, as passed to a progress callback")
      .def_property_readonly("stage", [](const StageProgress& p) { return std::string(p.stage); })
      .def_readonly("time", &StageProgress::time, "simulated time of the stage, s")
      .def_readonly("max_time", &StageProgress::max_time)
      .def_property_readonly(
          "fraction", [](const StageProgress& p) { return p.time / p.max_time; },
          "of max_time: an upper bound, as stages stop when converged")
      .def_readonly("kinetic_energy", &StageProgress::kinetic_energy)
      .def_readonly("porosity", &StageProgress::porosity, "last sample")
      .def_readonly("wall_seconds", &StageProgress::wall_seconds)
      .def_readonly("eta_seconds", &StageProgress::eta_seconds, "to max_time at the current rate")
      .def("__repr__", [](const StageProgress& p) {
        return "<drpack.Progress " + std::string(p.stage) + " " + std::to_string(p.time) + "/" +
               std::to_string(p.max_time) + " s>";
      });
}

// A field of the stage's state, read from its file (StageResult::state) the first time a Python
// object asks, then kept with that object, so that its arrays are views on one copy.
template <class Field>
py::array state_view(py::object self, Field ParticleStore::*field) {
  if (!py::hasattr(self, "_state")) {
    auto* state = new Checkpoint(self.cast<const StageResult&>().state());
    self.attr("_state") = py::capsule(state, [](void* p) { delete static_cast<Checkpoint*>(p); });
  }
  const py::capsule owner = self.attr("_state");
  return view(static_cast<Checkpoint*>(owner)->specimen.particles.*field, owner);
}

void bind_stage_result(py::module_& m) {
  py::class_<StageResult>(m, "StageResult", "One finished stage: its folder, measures and state",
                          py::dynamic_attr())
      .def_readonly("dir", &StageResult::dir)
      .def_readonly("hash", &StageResult::hash, "of its inputs: the stage cache's key")
      .def_property_readonly(
          "porosity", [](const StageResult& r) { return r.porosity.value; },
          "on the measure Dr is taken from (measurement.dr_from)")
      .def_property_readonly("porosity_standard_error",
                             [](const StageResult& r) { return r.porosity.standard_error; })
      .def_readonly("cn", &StageResult::cn)
      .def_property_readonly("converged", [](const StageResult& r) { return r.record.converged; })
      .def_property_readonly("simulated_time_s", [](const StageResult& r) { return r.record.simulated_time; })
      .def_property_readonly("wall_seconds", [](const StageResult& r) { return r.record.wall_seconds; })
      .def_property_readonly(
          "result",
          [](const StageResult& r) {
            std::ifstream in(r.dir + "/result.json");
            return to_python(json::parse(in));
          },
          "its result.json, as a dict")
      .def_property_readonly(
          "positions", [](py::object self) { return state_view(self, &ParticleStore::position); },
          "N x 3, m (a view on the state, read from its file once)")
      .def_property_readonly(
          "radii", [](py::object self) { return state_view(self, &ParticleStore::radius); },
          "N, m (a view on the state, read from its file once)")
      .def("__repr__", [](const StageResult& r) {
        return "<drpack.StageResult " + r.dir + ": n = " + std::to_string(r.porosity.value) + ">";
      });
}

void bind_fits(py::module_& m) {
  py::class_<ExponentialFit>(m, "ExponentialFit", "y = a + b exp(c mu), with standard errors")
      .def_readonly("a", &ExponentialFit::a)
      .def_readonly("b", &ExponentialFit::b)
      .def_readonly("c", &ExponentialFit::c)
      .def_readonly("r2", &ExponentialFit::r2)
      .def_readonly("rms", &ExponentialFit::rms)
      .def_readonly("converged", &ExponentialFit::converged)
      .def_readonly("a_standard_error", &ExponentialFit::sa)
      .def_readonly("b_standard_error", &ExponentialFit::sb)
      .def_readonly("c_standard_error", &ExponentialFit::sc)
      .def_readonly("chi2", &ExponentialFit::chi2)
      .def_readonly("dof", &ExponentialFit::dof)
      .def("__call__", &ExponentialFit::operator(), py::arg("mu"));
  py::class_<CalibrationFits>(m, "Fits", "The sweep's fits of porosity and CN against mu_c")
      .def_readonly("porosity", &CalibrationFits::porosity)
      .def_readonly("cn", &CalibrationFits::cn);
  using F = FitSummary;
  py::class_<F> fit(m, "SummaryFit", "A fit as summary.json states it (the paper's form)");
  bind_described<F>(fit, fit_description(), [](const F& f) { return fit_json(f); });
  fit      .def("__call__", &F::operator(), py::arg("mu"))
      .def(
          "__call__",
          [](const F& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& mu) {
            py::array_t<double> out(mu.request().shape);
            const double* in = mu.data();
            double* o = out.mutable_data();
            for (py::ssize_t k = 0; k < mu.size(); ++k) o[k] = f(in[k]);
            return out;
          },
          py::arg("mu"))
      .def("__repr__", [](const F& f) {
        return "<drpack.SummaryFit " + f.form + ", a " + std::to_string(f.a) + ", b " + std::to_string(f.b) +
               ", c " + std::to_string(f.c) + ">";
      });
}

// The summary's fields as attributes, one per key its description names (None where the run
// has none, nested records as dicts); the fits as SummaryFit; `raw` is all of it. Then the
// README's shortcuts, each a path into the same JSON.
void bind_summary(py::module_& m) {
  using S = Summary;
  py::class_<S> summary(m, "Summary", "summary.json of a whole run, as attributes");
  bind_described<S>(summary, result_records()[0], [](const S& x) { return summary_json(x.s); });
  const auto fit = [](const std::optional<FitSummary> RunSummary::*which) {
    return [which](const S& x) -> py::object { return (x.s.*which) ? py::cast(*(x.s.*which)) : py::none(); };
  };
  summary.def_static("read", &read_run_summary, py::arg("out"), "the summary of an earlier run into `out`")
      .def_readonly("out", &S::out)
      .def_property_readonly("raw", [](const S& x) { return to_python(summary_json(x.s)); })
      .def_property_readonly("fit", fit(&RunSummary::fit), "n = a - b exp(-c mu_c)")
      .def_property_readonly("cn_fit", fit(&RunSummary::cn_fit), "CN = a + b exp(-c mu_c)")
      .def("__repr__", [](const S& x) { return "<drpack.Summary " + x.s.case_name + " in " + x.out + ">"; });
  // Each a key of one of the summary's records.
  struct Shortcut {
    const char* name;
    const char* record;
    const char* key;
  };
  static const Shortcut shortcuts[]{{"n_max", "loose", "porosity"},
                                    {"n_max_standard_error", "loose", "porosity_standard_error"},
                                    {"n_min", "dense", "porosity"},
                                    {"n_min_standard_error", "dense", "porosity_standard_error"},
                                    {"dr_requested", "target", "dr_requested"},
                                    {"dr_achieved", "target", "dr_achieved"},
                                    {"dr_standard_error", "target", "dr_standard_error"},
                                    {"target_porosity", "target", "porosity"},
                                    {"target_mu_c", "target", "mu_c"},
                                    {"within_tolerance", "target", "within_tolerance"}};
  for (const Shortcut& c : shortcuts)
    summary.def_property_readonly(
        c.name,
        [c](const S& x) -> py::object {
          const json j = summary_json(x.s);
          if (!j.contains(c.record) || !j[c.record].contains(c.key)) return py::none();
          return to_python(j[c.record][c.key]);
        },
        (std::string("summary.json's ") + c.record + "." + c.key).c_str());
}

void bind_pipeline(py::module_& m) {
  py::class_<PyPipeline>(m, "Pipeline",
                         "The pipeline's stages one by one, into an output folder (locked while open). "
                         "A stage whose inputs are unchanged is reused; an interrupted one resumes.")
      .def(py::init<const Case&, const std::string&, py::object, int>(), py::arg("case"), py::arg("out"),
           py::arg("progress") = py::none(), py::arg("threads") = 0)
      .def(
          "loose",
          [](PyPipeline& p, std::optional<std::uint64_t> seed) {
            return p.call([&](Pipeline& q) { return seed ? q.loose(*seed) : q.loose(); });
          },
          py::arg("seed") = py::none(), "generate + deposit")
      .def(
          "compact",
          [](PyPipeline& p, double mu) { return p.call([&](Pipeline& q) { return q.compact(mu); }); },
          py::arg("mu"), "QVC of the loose state at inter-particle friction mu")
      .def(
          "sweep", [](PyPipeline& p) { return p.call([](Pipeline& q) { return q.sweep(); }); },
          "every calibration friction")
      .def(
          "calibrate",
          [](PyPipeline& p) { return p.call([](Pipeline& q) { return q.calibrate(q.sweep()); }); },
          "the sweep and its fits")
      .def(
          "target",
          [](PyPipeline& p, double dr) {
            if (!(dr >= 0.0 && dr <= 1.0))
              throw InputError("dr", "must be in [0, 1], got " + std::to_string(dr));
            return p.call([&](Pipeline& q) { return q.target(dr); });
          },
          py::arg("dr"), "a specimen at relative density dr (closed loop)")
      .def("vibrate", [](PyPipeline& p) { return p.call([](Pipeline& q) { return q.vibrate(); }); })
      .def(
          "run_all",
          [](PyPipeline& p) {
            p.call([](Pipeline& q) { q.run_all(); });
            return read_run_summary(p.pipeline().out_dir());
          },
          "everything the case asks for, then summary.json and the report")
      .def_property_readonly("out", [](PyPipeline& p) { return p.pipeline().out_dir(); })
      .def("close", &PyPipeline::close, "releases the output folder")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](PyPipeline& p, py::args) { p.close(); });
}

}  // namespace

void bind_run(py::module_& m) {
  bind_progress(m);
  bind_stage_result(m);
  bind_fits(m);
  bind_summary(m);
  bind_pipeline(m);
  m.def(
      "run",
      [](const Case& c, const std::string& out, py::object progress, int threads) {
        PyPipeline p(c, out, std::move(progress), threads);
        p.call([](Pipeline& q) { q.run_all(); });
        return read_run_summary(out);
      },
      py::arg("case"), py::arg("out"), py::arg("progress") = py::none(), py::arg("threads") = 0,
      "the whole pipeline the case asks for (as `drpack run`); returns its Summary");
}

}  // namespace drpack::python
