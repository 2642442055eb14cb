#include "bindings.h"

PYBIND11_MODULE(_native, m) {
  m.doc() = "manifold_uv native core (private: use manifold_uv.core)";
  manifold_uv::python::bind_topology(m);
  manifold_uv::python::bind_io(m);
  manifold_uv::python::bind_atlas(m);
}
