// Specimens as numpy arrays and drpack's analysis on any arrays: a specimen from another code is
// measured exactly as `drpack analyze` measures a file (the same numbers, the same JSON).
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "drpack/analysis/packing.hpp"
#include "drpack/core/error.hpp"
#include "drpack/io/results.hpp"
#include "drpack/io/specimen_file.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace drpack::python {

namespace {

using Specimen = SpecimenFile;  // the library reads every file type; the module only wraps it

struct Analysis {
  PackingAnalysis p;
  AnalysisSettings settings;
  std::optional<double> platen;
  std::size_t particles = 0;
  double density = 2650.0;  // kg/m3: the specimen's, for the dry densities
};

// The user's arrays, copied into drpack's layout (the analysis costs far more than the copy) and
// refused as a specimen file with the same faults would be.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

SpecimenData from_arrays(const Array& positions, const Array& radii) {
  if (positions.ndim() != 2 || positions.shape(1) != 3)
    throw InputError("positions", "must be an N x 3 array");
  if (radii.ndim() != 1 || radii.shape(0) != positions.shape(0))
    throw InputError("radii",
                     fmt::format("must be a 1-D array of {} radii, one per position", positions.shape(0)));
  SpecimenData d;
  const auto p = positions.unchecked<2>();
  const auto r = radii.unchecked<1>();
  for (py::ssize_t k = 0; k < p.shape(0); ++k) {
    d.position.push_back({p(k, 0), p(k, 1), p(k, 2)});
    d.radius.push_back(r(k));
  }
  validate_specimen(d, "arrays");
  return d;
}

Container container(const std::array<double, 3>& box, const std::string& shape) {
  for (double l : box)
    if (!(std::isfinite(l) && l > 0.0))
      throw InputError("box", fmt::format("sides must be > 0 m, got {}", l));
  Container c{box[0], box[1], box[2]};
  c.shape = find_container_shape(shape);
  if (!c.shape)
    throw InputError("shape", fmt::format("must be one of '{}', got '{}'", fmt::join(container_shape_names(), "', '"),
                                          shape));
  if (c.shape->round() && box[0] != box[1])
    throw InputError("box", "a round container's bounding box has lx = ly (its diameter)");
  return c;
}

Analysis analyze(const SpecimenData& d, std::optional<double> platen, const AnalysisSettings& a) {
  if (platen && !(std::isfinite(*platen) && *platen > 0.0 && *platen <= d.box.lz))
    throw InputError("platen", fmt::format("must be a height in (0, {}] m, got {}", d.box.lz, *platen));
  py::gil_scoped_release release;
  return {analyze_packing(d.position, d.radius, a, {d.box, platen}), a, platen, d.radius.size(), d.density};
}

json cli_json(const Analysis& x) {
  return analysis_json(x.p, {x.settings, x.density}, x.particles);
}

// A profile as an L x 3 array of (from, to, porosity), m.
py::array_t<double> profile_array(const std::vector<ProfileLayer>& layers) {
  py::array_t<double> out({layers.size(), std::size_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    o(k, 0) = layers[k].from;
    o(k, 1) = layers[k].to;
    o(k, 2) = layers[k].porosity;
  }
  return out;
}

void bind_specimen_class(py::module_& m) {
  py::class_<Specimen>(m, "Specimen", "A specimen read from a file; arrays are views on it")
      .def_property_readonly(
          "positions", [](py::object self) { return view(self.cast<const Specimen&>().data.position, self); },
          "N x 3, m")
      .def_property_readonly(
          "radii", [](py::object self) { return view(self.cast<const Specimen&>().data.radius, self); },
          "N, m")
      .def_property_readonly(
          "cn",
          [](py::object self) -> py::object {
            const auto& cn = self.cast<const Specimen&>().data.coordination;
            return cn.empty() ? py::object(py::none()) : py::object(view(cn, self));
          },
          "N contact counts where the file has them (csv, vtp, lammps), else None")
      .def_property_readonly(
          "box",
          [](const Specimen& s) {
            return std::array{s.data.box.lx, s.data.box.ly, s.data.box.lz};
          },
          "(lx, ly, lz), m: the box, or a cylinder's bounding box (lx = ly = its diameter)")
      .def_property_readonly(
          "shape", [](const Specimen& s) { return s.data.box.shape_name(); },
          "the container: 'box', 'cylinder' (a mould, axis vertical through (lx/2, ly/2)) or 'periodic' "
          "(a cell periodic in x and y, periods lx and ly)")
      .def_property_readonly(
          "platen", [](const Specimen& s) { return s.platen; }, "m, or None (free surface)")
      .def("__len__", [](const Specimen& s) { return s.data.radius.size(); })
      .def(
          "analyze",
          [](const Specimen& s, const AnalysisSettings& a) { return analyze(s.data, s.platen, a); },
          py::arg("settings") = AnalysisSettings{}, "as `drpack analyze FILE`");
}

void bind_analysis(py::module_& m) {
  py::class_<Analysis>(m, "Analysis", "What drpack measures in a packing (SI units)")
      .def_property_readonly("core_porosity", [](const Analysis& x) { return x.p.core.porosity.value; })
      .def_property_readonly(
          "core_porosity_standard_error", [](const Analysis& x) { return x.p.core.porosity.standard_error; },
          "from the core's sub-blocks")
      .def_property_readonly("core_cn", [](const Analysis& x) { return x.p.core.coordination_number; })
      .def_property_readonly("core_particles", [](const Analysis& x) { return x.p.core.particles; })
      .def_property_readonly("core_blocks",
                             [](const Analysis& x) {
                               return std::array{x.p.core.layout.nx, x.p.core.layout.ny, x.p.core.layout.nz};
                             })
      .def_property_readonly("core_block_porosity", [](const Analysis& x) { return x.p.core.block_porosity; })
      .def_property_readonly(
          "sphere_porosity", [](const Analysis& x) { return x.p.primary.porosity; },
          "in the stated measurement sphere")
      .def_property_readonly(
          "sphere_spread", [](const Analysis& x) { return x.p.primary_spread; },
          "of the sphere's reading over positions 1 d_max inside")
      .def_property_readonly("sphere_diameter", [](const Analysis& x) { return x.p.primary.diameter; })
      .def_property_readonly("sphere_cn", [](const Analysis& x) { return x.p.primary.coordination_number; })
      .def_property_readonly("sphere_particles", [](const Analysis& x) { return x.p.primary.particles; })
      .def_property_readonly(
          "mechanical_cn", [](const Analysis& x) { return x.p.coordination.mechanical; },
          "in the sphere, rattlers left out (Thornton 2000)")
      .def_property_readonly("cn_histogram", [](const Analysis& x) { return x.p.coordination.histogram; })
      .def_property_readonly(
          "mean_cn", [](const Analysis& x) { return x.p.coordination_all.mean; }, "all particles")
      .def_property_readonly("mechanical_cn_all",
                             [](const Analysis& x) { return x.p.coordination_all.mechanical; })
      .def_property_readonly(
          "cn_vs_size",
          [](const Analysis& x) { return to_python(cli_json(x)["cn_vs_size"]); },
          "CN = a exp(b d/d_min), with its size bins")
      .def_property_readonly(
          "rev", [](const Analysis& x) { return to_python(cli_json(x)["rev"]); },
          "porosity and CN in spheres of each REV diameter")
      .def_property_readonly(
          "height_profile", [](const Analysis& x) { return profile_array(x.p.height_profile); },
          "L x 3: layer from, to (m), porosity")
      .def_property_readonly(
          "wall_profile", [](const Analysis& x) { return profile_array(x.p.wall_profile); },
          "L x 3: distance from the nearest side wall from, to (m), porosity")
      .def(
          "to_dict", [](const Analysis& x) { return to_python(cli_json(x)); },
          "the JSON `drpack analyze` prints");
}

}  // namespace

void bind_specimen(py::module_& m) {
  bind_specimen_class(m);
  bind_analysis(m);
  m.def("read_specimen", &read_specimen_file, py::arg("path"),
        "a specimen file: .drpk (a drpack state), .csv, .vtp, .data (LAMMPS) or .txt (YADE)");
  m.def(
      "analyze",
      [](const Array& positions, const Array& radii, const std::array<double, 3>& box,
         std::optional<double> platen, const AnalysisSettings& settings, const std::string& shape) {
        SpecimenData d = from_arrays(positions, radii);
        d.box = container(box, shape);
        return analyze(d, platen, settings);
      },
      py::arg("positions"), py::arg("radii"), py::arg("box"), py::arg("platen") = py::none(),
      py::arg("settings") = AnalysisSettings{}, py::arg("shape") = "box",
      "porosity of the core (with its standard error) and of the measurement sphere, CN, REV and "
      "CN-versus-size of spheres in the box [0, lx] x [0, ly] x [0, lz] (m); `platen`: the height of "
      "a platen on the bed, else the bed's free surface is used; `shape`: 'box', 'cylinder' (the "
      "box its bounding box) or 'periodic' (x and y periodic with periods lx and ly)");
  m.def(
      "contact_counts",
      [](const Array& positions, const Array& radii, double gap) {
        const SpecimenData d = from_arrays(positions, radii);
        py::gil_scoped_release release;
        return contact_counts(d.position, d.radius, gap);
      },
      py::arg("positions"), py::arg("radii"), py::arg("gap"),
      "each sphere's contacts: neighbours whose surfaces are within `gap` (m)");
}

}  // namespace drpack::python
