// analyze(): numpy arrays in, the report's JSON text and per-face arrays out.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "manifold_uv/report/topology_report.h"
#include "manifold_uv/topology/topology.h"

namespace py = pybind11;

namespace manifold_uv::python {

void bind_topology(py::module_& m) {
  m.def(
      "analyze",
      [](const Positions& V, const Indices& loop_vertices, const Indices& face_sizes,
         const std::string& cap_holes) {
        const CapHoles rule = cap_holes_from_string(cap_holes);
        PolygonMesh mesh = to_polygon_mesh(V, loop_vertices, face_sizes);
        Topology t;
        {
          py::gil_scoped_release release;
          t = analyze(mesh, rule);
        }
        return py::make_tuple(to_json(t).dump(), to_numpy(t.face_component),
                              to_numpy(std::vector<int>(t.flipped.begin(), t.flipped.end())));
      },
      py::arg("V"), py::arg("loop_vertices"), py::arg("face_sizes"), py::arg("cap_holes") = "auto",
      "Topology report of a polygon mesh: (json text, face_component (F,), flipped (F,)).");
}

}  // namespace manifold_uv::python
