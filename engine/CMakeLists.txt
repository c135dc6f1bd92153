# The campaign engine: YAML campaigns, the run plan, the MPI farm and the parallel HDF5 store.
file(GLOB_RECURSE OROWAN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_engine ${OROWAN_ENGINE_SOURCES})
target_include_directories(orowan_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orowan_engine PUBLIC orowan_kernel orowan_stats orowan_hdf5 orowan_store_schema
                      orowan_store_identity
                      MPI::MPI_C yaml-cpp spdlog::spdlog)
# The git commit of the source tree at configure time ("unknown" outside a git checkout), for
# /provenance and `orowan --version`; "-dirty" marks uncommitted changes.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE OROWAN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE OROWAN_GIT_RESULT)
if(NOT OROWAN_GIT_RESULT EQUAL 0 OR OROWAN_GIT_COMMIT STREQUAL "")
  set(OROWAN_GIT_COMMIT unknown)
endif()
target_compile_definitions(orowan_engine PUBLIC OROWAN_GIT_COMMIT="${OROWAN_GIT_COMMIT}")
target_compile_definitions(orowan_engine PUBLIC OROWAN_VERSION="${PROJECT_VERSION}"
                           OROWAN_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           OROWAN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
