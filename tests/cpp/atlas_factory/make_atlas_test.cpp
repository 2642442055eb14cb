// make_atlas: the factory behind the Python Atlas(kind, genus). A test binary of its own,
// apart from test_atlas, because it links the n-holed torus atlas (native/src/atlas/n_torus*).
#include <gtest/gtest.h>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

TEST(MakeAtlas, EveryKindWithItsChartCountAndGenus) {
  struct Expected {
    ManifoldKind kind;
    int genus_argument, chart_count, genus;
  };
  for (const Expected& e :
       {Expected{ManifoldKind::plane, 0, 1, 0}, Expected{ManifoldKind::cylinder, 0, 3, 0},
        Expected{ManifoldKind::sphere, 7, 6, 0},  // genus ignored
        Expected{ManifoldKind::torus, 0, 9, 1}, Expected{ManifoldKind::n_torus, 2, 6, 2},
        Expected{ManifoldKind::n_torus, 3, 8, 3}}) {
    const std::unique_ptr<Atlas> atlas = make_atlas(e.kind, e.genus_argument);
    ASSERT_NE(atlas, nullptr);
    EXPECT_EQ(atlas->kind(), e.kind);
    EXPECT_EQ(atlas->chart_count(), e.chart_count) << to_string(e.kind);
    EXPECT_EQ(atlas->genus(), e.genus) << to_string(e.kind);
  }
}

TEST(MakeAtlas, NTorusNeedsGenusTwoOrMore) {
  for (int genus : {-1, 0, 1}) {
    try {
      make_atlas(ManifoldKind::n_torus, genus);
      ADD_FAILURE() << "genus " << genus << " accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("needs genus n >= 2, got " + std::to_string(genus)),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace manifold_uv
