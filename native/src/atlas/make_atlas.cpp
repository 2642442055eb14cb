// make_atlas lives apart from atlas.cpp so that code using only the concrete atlases links
// without the n-holed torus.
#include "manifold_uv/atlas/cylinder.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/atlas/plane.h"
#include "manifold_uv/atlas/sphere.h"
#include "manifold_uv/atlas/torus.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

std::unique_ptr<Atlas> make_atlas(ManifoldKind kind, int genus) {
  switch (kind) {
    case ManifoldKind::plane:
      return std::make_unique<PlaneAtlas>();
    case ManifoldKind::cylinder:
      return std::make_unique<CylinderAtlas>();
    case ManifoldKind::sphere:
      return std::make_unique<SphereAtlas>();
    case ManifoldKind::torus:
      return std::make_unique<TorusAtlas>();
    case ManifoldKind::n_torus:
      if (genus < 2) {
        throw InputError("the n_torus atlas needs genus n >= 2, got " + std::to_string(genus));
      }
      return make_n_torus_atlas(genus);
  }
  throw InputError("unknown manifold kind " + std::to_string(static_cast<int>(kind)));
}

}  // namespace manifold_uv
