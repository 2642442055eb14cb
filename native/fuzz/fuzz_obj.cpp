// libFuzzer target for parse_obj(): a mesh or an InputError, never a crash (scripts/fuzz.sh).
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return manifold_uv::fuzz::check(data, size, [](const std::string& bytes) {
    return manifold_uv::parse_obj(bytes, "fuzz.obj");
  });
}
