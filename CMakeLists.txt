cmake_minimum_required(VERSION 3.18)
project(manifold_uv VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Debian's interpreter, not the pyenv python3 first on PATH (it has no numpy), and the
# one Debian's Blender embeds.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3.11)
  set(Python_EXECUTABLE /usr/bin/python3.11)
endif()

option(MANIFOLD_UV_TESTS "Build the C++ tests" ON)
option(MANIFOLD_UV_PYTHON "Build the Python module" ON)
option(MANIFOLD_UV_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(cmake/dependencies.cmake)

add_subdirectory(native)
if(MANIFOLD_UV_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

# The installable add-on zip: build/manifold_uv-<version>.zip, for Blender's "Install…".
set(MANIFOLD_UV_ZIP ${CMAKE_BINARY_DIR}/manifold_uv-${PROJECT_VERSION}.zip)
add_custom_target(addon_zip
  COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/cmake/make_addon_zip.py
          ${CMAKE_SOURCE_DIR}/addon/manifold_uv ${MANIFOLD_UV_ZIP}
  DEPENDS _native
  COMMENT "Packing the Blender add-on into ${MANIFOLD_UV_ZIP}")
