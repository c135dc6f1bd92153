# The reducer: steady values, errors, fits and collapse measures from a store, and the figure
# script it runs (figures/orowan_figures.py).
file(GLOB OROWAN_REDUCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Block averaging and steady values depend on nothing else; the engine's adaptive stopping
# rule (engine/farm/stopping_rule.cpp) links them too, so they form their own library.
set(OROWAN_STATISTICS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/block_average.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/steady_value.cpp)
list(REMOVE_ITEM OROWAN_REDUCE_SOURCES ${OROWAN_STATISTICS_SOURCES})
add_library(orowan_statistics ${OROWAN_STATISTICS_SOURCES})
target_include_directories(orowan_statistics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_statistics PRIVATE orowan_options)
add_library(orowan_reduce ${OROWAN_REDUCE_SOURCES})
target_include_directories(orowan_reduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_reduce PUBLIC orowan_statistics orowan_engine orowan_options Eigen3::Eigen
                      spdlog::spdlog)

# The Python for the figures: Debian's python3-matplotlib/h5py/numpy belong to /usr/bin/python3
# (a python3 earlier on PATH, e.g. pyenv's, may lack them). Overridable at run time by
# $OROWAN_PYTHON.
if(EXISTS /usr/bin/python3)
  set(OROWAN_PYTHON_DEFAULT /usr/bin/python3)
else()
  find_program(OROWAN_PYTHON_DEFAULT NAMES python3)
endif()
set(OROWAN_PYTHON "${OROWAN_PYTHON_DEFAULT}" CACHE FILEPATH "Python with matplotlib, h5py and numpy")
set(OROWAN_FIGURE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/figures/orowan_figures.py)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/figure_script.cpp PROPERTIES
  COMPILE_DEFINITIONS "OROWAN_PYTHON=\"${OROWAN_PYTHON}\";OROWAN_FIGURE_SCRIPT_SOURCE=\"${OROWAN_FIGURE_SCRIPT}\"")
install(PROGRAMS ${OROWAN_FIGURE_SCRIPT} DESTINATION share/orowan)
