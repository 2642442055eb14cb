# libFuzzer targets, one per reader (scripts/fuzz.sh builds and runs them). They compile the io
# and mesh sources themselves, and tinyobjloader's implementation too, so that the sanitizers
# and the coverage instrumentation see inside every parser; assertions stay on.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MANIFOLD_UV_FUZZ needs clang++ for libFuzzer "
                      "(configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

set(MANIFOLD_UV_SRC ${PROJECT_SOURCE_DIR}/native/src)
file(GLOB MANIFOLD_UV_FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${MANIFOLD_UV_SRC}/io/*.cpp)
set(MANIFOLD_UV_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined)

add_library(manifold_uv_fuzz_io STATIC
  ${MANIFOLD_UV_FUZZ_IO_SOURCES}
  ${MANIFOLD_UV_SRC}/mesh/polygon_mesh.cpp
  ${MANIFOLD_UV_SRC}/error.cpp
  tinyobj_implementation.cpp)
target_include_directories(manifold_uv_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/native/include)
target_link_libraries(manifold_uv_fuzz_io PUBLIC Eigen3::Eigen)
target_compile_options(manifold_uv_fuzz_io PUBLIC ${MANIFOLD_UV_SANITIZERS}
                       -fsanitize=fuzzer-no-link -g -O1 -fno-omit-frame-pointer -UNDEBUG)
target_link_options(manifold_uv_fuzz_io PUBLIC ${MANIFOLD_UV_SANITIZERS})

foreach(format obj off ply)
  add_executable(fuzz_${format} fuzz_${format}.cpp)
  target_link_libraries(fuzz_${format} PRIVATE manifold_uv_fuzz_io)
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
