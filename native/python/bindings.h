#pragma once
// One bind_<stage>() per stage; module.cpp only calls them. Bindings convert, never decide.
#include <pybind11/pybind11.h>

namespace manifold_uv::python {

void bind_topology(pybind11::module_& m);
void bind_io(pybind11::module_& m);
void bind_atlas(pybind11::module_& m);
void bind_map(pybind11::module_& m);
void bind_embed(pybind11::module_& m);
void bind_limit(pybind11::module_& m);
void bind_surface(pybind11::module_& m);

}  // namespace manifold_uv::python
