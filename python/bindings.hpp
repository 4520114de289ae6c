#pragma once
// The pieces of the Python module `drpack`, one file each: the case, the runs and their results,
// specimens and their analysis. Each bind_* adds its classes and functions to the module.
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "drpack/io/case_config.hpp"

namespace drpack::python {

// A parsed case with the text it was parsed from: the text is hashed into the summary
// (case_file_hash), so the run of a Case is the run of that file.
struct Case {
  CaseConfig config;
  std::string text;
  std::string source;  // the file, or "<dict>" / "<text>"
};

// A JSON value as plain Python objects (dict, list, float, ...), through Python's json module so
// that every number comes back as the same double.
pybind11::object to_python(const nlohmann::json& j);

void bind_case(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_specimen(pybind11::module_& m);

}  // namespace drpack::python
