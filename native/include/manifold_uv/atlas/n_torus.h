#pragma once
/// \file The n-holed torus atlas (§4.5): 2n + 2 charts on the regular hyperbolic 4n-gon.
#include <memory>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// The atlas of the n-holed torus, genus >= 2 (make_atlas(ManifoldKind::n_torus, genus) calls it).
std::unique_ptr<Atlas> make_n_torus_atlas(int genus);

}  // namespace manifold_uv
