# One folder per stage of the pipeline (mesh -> topology -> atlas -> map -> embedding); each
# stage's sources live in src/<stage>/ beside its public headers in include/manifold_uv/<stage>/.
file(GLOB_RECURSE MANIFOLD_UV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(manifold_uv STATIC ${MANIFOLD_UV_SOURCES})
target_include_directories(manifold_uv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(manifold_uv PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE tinyobjloader::tinyobjloader Threads::Threads suitesparse
                              opensubdiv_cpu)
target_compile_options(manifold_uv PRIVATE -Wall -Wextra)

file(GLOB MANIFOLD_UV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(manifold-uv ${MANIFOLD_UV_CLI_SOURCES})
target_link_libraries(manifold-uv PRIVATE manifold_uv nlohmann_json::nlohmann_json CLI11::CLI11)

if(MANIFOLD_UV_PYTHON)
  file(GLOB MANIFOLD_UV_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/*.cpp)
  pybind11_add_module(_native ${MANIFOLD_UV_PY_SOURCES})
  target_link_libraries(_native PRIVATE manifold_uv)
  # The module lives inside the add-on package so that Blender and plain Python find it.
  set_target_properties(_native PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_SOURCE_DIR}/addon/manifold_uv
    LIBRARY_OUTPUT_DIRECTORY_RELEASE ${PROJECT_SOURCE_DIR}/addon/manifold_uv
    LIBRARY_OUTPUT_DIRECTORY_DEBUG ${PROJECT_SOURCE_DIR}/addon/manifold_uv)
endif()

if(MANIFOLD_UV_FUZZ)
  add_subdirectory(fuzz)
endif()
