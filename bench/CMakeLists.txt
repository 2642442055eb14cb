# Benchmarks print figures; they are never part of the test run (see README "Benchmarks").
file(GLOB MANIFOLD_UV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${MANIFOLD_UV_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE manifold_uv suitesparse)
endforeach()

# CGAL's Floater (mean-value) parameterizer, the reference of bench/compare_map.py; built only
# when CGAL is installed (Debian's libcgal-dev, header-only since 5.0).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_executable(cgal_floater cgal_floater.cpp)
  target_link_libraries(cgal_floater PRIVATE CGAL::CGAL Eigen3::Eigen)
  target_compile_definitions(cgal_floater PRIVATE CGAL_EIGEN3_ENABLED)
endif()
