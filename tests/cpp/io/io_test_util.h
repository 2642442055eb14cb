#pragma once
// Helpers shared by the io tests: temporary files, mesh comparison, PLY encodings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "manifold_uv/error.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv::test {

/// A file in a fresh temporary folder, removed with the object.
class TempFile {
 public:
  explicit TempFile(const std::string& file_name, const std::string& content = "") {
    static int counter = 0;
    folder_ = std::filesystem::temp_directory_path() /
              ("manifold_uv_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(folder_);
    path_ = (folder_ / file_name).string();
    if (!content.empty()) {
      std::ofstream out(path_, std::ios::binary);
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
    }
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::filesystem::path folder_;
  std::string path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Same positions bit for bit and the same faces.
inline void expect_same_mesh(const PolygonMesh& a, const PolygonMesh& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  for (int v = 0; v < a.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) {
      const double x = a.positions[v][k], y = b.positions[v][k];
      EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0)
          << "vertex " << v << " coordinate " << k << ": " << x << " vs " << y;
    }
  EXPECT_EQ(a.corner_vertex, b.corner_vertex);
  EXPECT_EQ(a.face_start, b.face_start);
}

/// Expects `call` to throw InputError whose message contains every one of `parts`.
template <typename Call>
void expect_input_error(Call call, const std::vector<std::string>& parts) {
  try {
    call();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << parts.front() << "'";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message '" << message << "' lacks '" << part << "'";
  }
}

/// Packs PLY values in either byte order.
class PlyBytes {
 public:
  explicit PlyBytes(bool big_endian) : big_(big_endian) {}
  template <typename T>
  PlyBytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    // The test machine is little-endian (x86-64); big endian reverses.
    if (big_) std::reverse(raw, raw + sizeof(T));
    bytes_.append(reinterpret_cast<const char*>(raw), sizeof(T));
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  bool big_;
  std::string bytes_;
};

}  // namespace manifold_uv::test
