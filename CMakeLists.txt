cmake_minimum_required(VERSION 3.25)
project(orowan VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------
# Build options
# ---------------------------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The kernel's pair loops are written to vectorise; OROWAN_ARCH is the baseline every file is
# compiled for (AVX2+FMA, x86-64-v3, by default; x86-64 for old machines: slower, same physics).
# With OROWAN_AVX512_PATH the kernel's hot loops are compiled a second time for x86-64-v4
# (AVX-512), and the path is chosen at start-up from what the CPU supports
# (kernel/kernel_path.hpp; OROWAN_KERNEL_PATH=auto|v3|v4 forces one). A baseline that already
# includes AVX-512 (x86-64-v4, native) has nothing to add: set OROWAN_AVX512_PATH=OFF.
set(OROWAN_ARCH "x86-64-v3" CACHE STRING "Baseline micro-architecture passed to -march")
if(OROWAN_ARCH MATCHES "v4|native|avx512" OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(OROWAN_AVX512_PATH_DEFAULT OFF)
else()
  set(OROWAN_AVX512_PATH_DEFAULT ON)
endif()
option(OROWAN_AVX512_PATH "Also compile the kernel's hot loops for x86-64-v4, chosen at run time"
       ${OROWAN_AVX512_PATH_DEFAULT})
option(OROWAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OROWAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OROWAN_BUILD_BENCH "Build the benchmarks in bench/" ON)

# Everything but -march, shared by the baseline and the AVX-512 compilation of the hot loops (a
# second -march after the baseline's would not be reliable: CMake puts a target's own options
# before those of the libraries it links).
add_library(orowan_common_options INTERFACE)
target_compile_options(orowan_common_options INTERFACE
  -Wall -Wextra -Wpedantic
  # sqrt without errno so that it vectorises; no other fast-math licence is taken, so results
  # stay IEEE and bit-reproducible.
  -fno-math-errno
  # FMA contraction is off so that the kernel's rounding does not depend on which loops the
  # compiler happens to vectorise (determinism across builds of the same source).
  -ffp-contract=off
  -fopenmp-simd
  $<$<CONFIG:Release>:-O3>)
add_library(orowan_options INTERFACE)
target_link_libraries(orowan_options INTERFACE orowan_common_options)
target_compile_options(orowan_options INTERFACE -march=${OROWAN_ARCH})
if(OROWAN_SANITIZE)
  target_compile_options(orowan_common_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(orowan_common_options INTERFACE -fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------------
# Dependencies: all from Debian 12 packages (see README, "Install").
# ---------------------------------------------------------------------------------------------
find_package(MPI REQUIRED COMPONENTS C)
set(HDF5_PREFER_PARALLEL TRUE)
# HL: the dimension scales (H5DS) that name the store's dimensions for netCDF and xarray readers.
find_package(HDF5 REQUIRED COMPONENTS C HL)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR
    "orowan needs the MPI-enabled (parallel) HDF5, but CMake found a serial one "
    "(${HDF5_C_LIBRARIES}). Install it with: apt-get install libhdf5-openmpi-dev")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)   # exports the target `yaml-cpp` (0.7.0)
find_package(CLI11 REQUIRED)

# The layers, bottom first; each depends only on those above it in this list
# (docs/architecture.md):
#   stats, hdf5, store (schema), support   shared bottom layer, nothing of orowan below
#   kernel                                 the serial DEM kernel
#   engine                                 campaigns, the MPI farm, the store writer
#   reduce                                 beside the engine: reads a store, fits, figures
#   app                                    the `orowan` executable over engine and reduce
add_subdirectory(stats)
add_subdirectory(hdf5)
add_subdirectory(store)
add_subdirectory(support)
add_subdirectory(kernel)
add_subdirectory(engine)
add_subdirectory(reduce)
add_subdirectory(app)
add_subdirectory(reference)   # the same scene written for LAMMPS (tests, bench)

# Installed beside the binary (app/CMakeLists.txt): the shipped campaigns as examples to copy,
# and the documentation the README and `--help` texts point to.
install(DIRECTORY campaigns/ DESTINATION share/orowan/campaigns FILES_MATCHING PATTERN "*.yaml")
install(FILES README.md DESTINATION share/doc/orowan)
# The Python reader as a pip-installable project: `pip install P/share/orowan/python`.
install(DIRECTORY python/ DESTINATION share/orowan/python
        PATTERN "__pycache__" EXCLUDE PATTERN "*.egg-info" EXCLUDE PATTERN "build" EXCLUDE)
# The batch script that `orowan plan --walltime` names in its sbatch line.
install(PROGRAMS slurm/campaign.sbatch DESTINATION share/orowan/slurm)
install(DIRECTORY docs/ DESTINATION share/doc/orowan/docs)

if(OROWAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OROWAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
