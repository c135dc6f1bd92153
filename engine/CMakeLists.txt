# The campaign engine: YAML campaigns, the run plan, the MPI farm and the parallel HDF5 store.
file(GLOB_RECURSE OROWAN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_engine ${OROWAN_ENGINE_SOURCES})
target_include_directories(orowan_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orowan_engine PUBLIC orowan_kernel orowan_stats orowan_hdf5 orowan_store_schema
                      orowan_store_identity
                      MPI::MPI_C yaml-cpp spdlog::spdlog orowan_build_info)
