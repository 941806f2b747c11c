# Every third-party dependency of fahvsim, each a Debian 12 package.
# A missing one stops configuration with the name of the package to install
# (scripts/setup.sh installs all of them).
include_guard(GLOBAL)
find_package(PkgConfig QUIET)

function(fahv_missing what package)
  message(FATAL_ERROR
    "fahvsim: ${what} not found. Install the Debian package '${package}' "
    "(apt-get install ${package}), or run scripts/setup.sh which installs every dependency.")
endfunction()

# Linear algebra (with unsupported/Eigen/AutoDiff for exact Jacobians).
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  fahv_missing("Eigen3" "libeigen3-dev")
endif()

# Configuration files.
find_package(yaml-cpp QUIET)
if(NOT yaml-cpp_FOUND)
  fahv_missing("yaml-cpp" "libyaml-cpp-dev")
endif()
if(TARGET yaml-cpp::yaml-cpp)
  set(FAHV_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(FAHV_YAML_TARGET yaml-cpp)
endif()

# Command lines (header-only).
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT CLI11_INCLUDE_DIR)
  fahv_missing("CLI11" "libcli11-dev")
endif()
add_library(fahv_cli11 INTERFACE)
target_include_directories(fahv_cli11 SYSTEM INTERFACE ${CLI11_INCLUDE_DIR})

# ODE integration: CVODE (BDF) with the dense direct linear solver; ARKODE
# (ERKStep) for the library explicit Runge-Kutta integrator.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h)
foreach(lib sundials_cvode sundials_arkode sundials_nvecserial sundials_sunmatrixdense sundials_sunlinsoldense)
  find_library(FAHV_LIB_${lib} ${lib})
  if(NOT FAHV_LIB_${lib} OR NOT SUNDIALS_INCLUDE_DIR)
    fahv_missing("SUNDIALS (${lib})" "libsundials-dev")
  endif()
  list(APPEND FAHV_SUNDIALS_LIBS ${FAHV_LIB_${lib}})
endforeach()
add_library(fahv_sundials INTERFACE)
target_include_directories(fahv_sundials SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(fahv_sundials INTERFACE ${FAHV_SUNDIALS_LIBS})

# Nonlinear programming: Ipopt (trim).
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT IPOPT_FOUND)
  fahv_missing("Ipopt" "coinor-libipopt-dev")
endif()

# Semidefinite programming: CSDP (the Theorem 1 LMI, the LQR Riccati check).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(CSDP_LIBRARY sdp)
find_package(LAPACK QUIET)
if(NOT CSDP_INCLUDE_DIR OR NOT CSDP_LIBRARY)
  fahv_missing("CSDP" "libsdp-dev")
endif()
if(NOT LAPACK_FOUND)
  fahv_missing("LAPACK" "liblapack-dev")
endif()
add_library(fahv_csdp INTERFACE)
target_include_directories(fahv_csdp SYSTEM INTERFACE ${CSDP_INCLUDE_DIR})
target_link_libraries(fahv_csdp INTERFACE ${CSDP_LIBRARY} ${LAPACK_LIBRARIES} m)

# Riccati equations: SLICOT (Fortran; sb02od for the LQR).
find_library(SLICOT_LIBRARY slicot)
if(NOT SLICOT_LIBRARY)
  fahv_missing("SLICOT" "libslicot-dev")
endif()
add_library(fahv_slicot INTERFACE)
target_link_libraries(fahv_slicot INTERFACE ${SLICOT_LIBRARY} ${LAPACK_LIBRARIES} gfortran)

# DDS middleware and its IDL compiler.
find_package(fastcdr QUIET)
if(NOT fastcdr_FOUND)
  fahv_missing("Fast CDR" "libfastcdr-dev")
endif()
find_package(fastrtps QUIET)
if(NOT fastrtps_FOUND)
  fahv_missing("Fast DDS (fastrtps)" "libfastrtps-dev")
endif()
# DDS-Security files are checked with OpenSSL before a secure participant is
# made (transport/security.cpp); Fast DDS's security plugins use it too.
find_package(OpenSSL QUIET COMPONENTS Crypto)
if(NOT OpenSSL_FOUND)
  fahv_missing("OpenSSL" "libssl-dev")
endif()
find_program(FASTDDSGEN_EXECUTABLE fastddsgen)
if(NOT FASTDDSGEN_EXECUTABLE)
  fahv_missing("fastddsgen" "fastddsgen")
endif()

# MCAP chunk compression.
if(PkgConfig_FOUND)
  pkg_check_modules(ZSTD QUIET IMPORTED_TARGET libzstd)
  pkg_check_modules(LZ4 QUIET IMPORTED_TARGET liblz4)
endif()
if(NOT ZSTD_FOUND)
  fahv_missing("zstd" "libzstd-dev")
endif()
if(NOT LZ4_FOUND)
  fahv_missing("lz4" "liblz4-dev")
endif()

find_package(Threads REQUIRED)

# Tests and benchmarks.
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    fahv_missing("GoogleTest" "libgtest-dev")
  endif()
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    fahv_missing("Google Benchmark" "libbenchmark-dev")
  endif()
endif()
