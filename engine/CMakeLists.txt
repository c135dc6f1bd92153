# The campaign engine: YAML campaigns, the run plan, the MPI farm and the parallel HDF5 store.
file(GLOB_RECURSE OROWAN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_engine ${OROWAN_ENGINE_SOURCES})
target_include_directories(orowan_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(orowan_engine PUBLIC ${HDF5_C_DEFINITIONS})
target_link_libraries(orowan_engine PUBLIC orowan_kernel MPI::MPI_C ${HDF5_C_LIBRARIES} yaml-cpp
                      spdlog::spdlog orowan_statistics)
target_compile_definitions(orowan_engine PUBLIC OROWAN_VERSION="${PROJECT_VERSION}"
                           OROWAN_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           OROWAN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
# The MPI C API only: without this, <mpi.h> included from C++ pulls in Open MPI's deprecated C++
# bindings, which need libmpi_cxx at link time.
target_compile_definitions(orowan_engine PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
