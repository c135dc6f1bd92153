# The reducer: steady values, errors, fits and collapse measures from a store; and the figures,
# which it has the Python module orowan.figures (python/, installed with the package) draw.
file(GLOB OROWAN_REDUCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_reduce ${OROWAN_REDUCE_SOURCES})
target_include_directories(orowan_reduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Beside the engine, not above it: the reducer reads a store through the schema and the HDF5
# wrappers, never through the engine's farm or campaign parser.
target_link_libraries(orowan_reduce PUBLIC orowan_kernel orowan_stats orowan_hdf5 orowan_store_schema
                      orowan_store_identity
                      orowan_support Eigen3::Eigen spdlog::spdlog PRIVATE orowan_options)

# The Python for the figures: Debian's python3-matplotlib/h5py/numpy belong to /usr/bin/python3
# (a python3 earlier on PATH, e.g. pyenv's, may lack them). Overridable at run time by
# $OROWAN_PYTHON.
if(EXISTS /usr/bin/python3)
  set(OROWAN_PYTHON_DEFAULT /usr/bin/python3)
else()
  find_program(OROWAN_PYTHON_DEFAULT NAMES python3)
endif()
set(OROWAN_PYTHON "${OROWAN_PYTHON_DEFAULT}" CACHE FILEPATH
    "Python with matplotlib, h5py, numpy and pandas")
# The source tree's Python package, for a build that is not installed (an installed orowan
# finds it in share/orowan/python, installed by the top-level CMakeLists.txt).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/figure_module.cpp PROPERTIES
  COMPILE_DEFINITIONS "OROWAN_PYTHON=\"${OROWAN_PYTHON}\";OROWAN_PYTHON_PACKAGE_SOURCE=\"${PROJECT_SOURCE_DIR}/python\"")
add_subdirectory(claims)   # the claims tool (reduce/claims/), above the reducer
