// Every input the fuzzers (scripts/fuzz.sh) or tinyobjloader's known faults turned up, kept in
// tests/data/fuzz/<format>/regressions/: each reads into a mesh or throws InputError, and a mesh
// that validates also survives write_obj and a read back.
#include <gtest/gtest.h>

#include <filesystem>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

std::vector<std::filesystem::path> inputs(const std::string& format, const std::string& kind) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir =
      std::filesystem::path(MANIFOLD_UV_TEST_DATA) / "fuzz" / format / kind;
  if (std::filesystem::is_directory(dir))
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void feed(const std::string& format, PolygonMesh (*parse)(const std::string&, const std::string&)) {
  int meshes = 0, errors = 0;
  for (const std::string kind : {"seeds", "regressions"})
    for (const auto& path : inputs(format, kind)) {
      SCOPED_TRACE(path.string());
      const std::string bytes = test::read_bytes(path.string());
      try {
        const PolygonMesh mesh = parse(bytes, path.filename().string());
        validate(mesh);
        test::expect_same_mesh(parse_obj(format_obj(mesh), "round trip"), mesh);
        ++meshes;
      } catch (const InputError& e) {
        EXPECT_GT(std::string(e.what()).size(), 10u);
        ++errors;
      }
    }
  EXPECT_GT(meshes + errors, 0) << "no inputs in tests/data/fuzz/" << format;
  EXPECT_GT(meshes, 0) << "no seed of " << format << " reads";
  std::printf("[          ] %s: %d valid meshes, %d InputErrors\n", format.c_str(), meshes, errors);
}

TEST(FuzzRegressions, Obj) { feed("obj", parse_obj); }
TEST(FuzzRegressions, Off) { feed("off", parse_off); }
TEST(FuzzRegressions, Ply) { feed("ply", parse_ply); }

}  // namespace
}  // namespace manifold_uv
