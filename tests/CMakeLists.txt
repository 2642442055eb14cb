# One GoogleTest executable per pipeline stage: tests/cpp/<stage>/*.cpp.
include(GoogleTest)
file(GLOB MANIFOLD_UV_TEST_STAGES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*)
foreach(stage_dir ${MANIFOLD_UV_TEST_STAGES})
  if(IS_DIRECTORY ${stage_dir})
    get_filename_component(stage ${stage_dir} NAME)
    file(GLOB stage_sources CONFIGURE_DEPENDS ${stage_dir}/*.cpp)
    if(stage_sources)
      add_executable(test_${stage} ${stage_sources})
      target_link_libraries(test_${stage} PRIVATE manifold_uv GTest::gtest GTest::gtest_main)
      target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
      target_compile_definitions(test_${stage} PRIVATE
        MANIFOLD_UV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
        MANIFOLD_UV_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
