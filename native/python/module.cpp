#include "bindings.h"
#include "manifold_uv/error.h"

PYBIND11_MODULE(_native, m) {
  m.doc() = "manifold_uv native core (private: use manifold_uv.core)";
  // Bad input reaches Python as a ValueError (a subclass, so callers may catch either).
  pybind11::register_exception<manifold_uv::InputError>(m, "InputError", PyExc_ValueError);
  manifold_uv::python::bind_topology(m);
  manifold_uv::python::bind_io(m);
  manifold_uv::python::bind_atlas(m);
  manifold_uv::python::bind_map(m);
  manifold_uv::python::bind_embed(m);
  manifold_uv::python::bind_limit(m);
  manifold_uv::python::bind_surface(m);
}
