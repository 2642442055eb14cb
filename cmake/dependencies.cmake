# Every dependency is a Debian 12 package; see README.md for the list.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Debian's OpenSubdivConfig.cmake names static targets the package does not ship.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/bfr/surfaceFactory.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(opensubdiv_cpu INTERFACE)
target_include_directories(opensubdiv_cpu SYSTEM INTERFACE ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(opensubdiv_cpu INTERFACE ${OPENSUBDIV_CPU_LIBRARY})

find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(suitesparse INTERFACE)
target_include_directories(suitesparse SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(suitesparse INTERFACE ${UMFPACK_LIBRARY} ${CHOLMOD_LIBRARY}
                      ${SUITESPARSE_CONFIG_LIBRARY})

if(MANIFOLD_UV_PYTHON)
  find_package(Python 3.11 EXACT REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

if(MANIFOLD_UV_TESTS)
  find_package(GTest REQUIRED)
endif()
