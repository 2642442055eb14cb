# Benchmarks print figures; they are never part of the test run (see README "Benchmarks").
file(GLOB MANIFOLD_UV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${MANIFOLD_UV_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE manifold_uv)
endforeach()
