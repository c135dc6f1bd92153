# RAII wrappers over the HDF5 C API (serial and MPI-IO files), shared by the engine's store
# writer, the reducer and the tests. Depends on nothing of orowan.
file(GLOB OROWAN_HDF5_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_hdf5 ${OROWAN_HDF5_SOURCES})
target_include_directories(orowan_hdf5 PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(orowan_hdf5 PUBLIC ${HDF5_C_DEFINITIONS})
# The MPI C API only: without this, <mpi.h> included from C++ pulls in Open MPI's deprecated C++
# bindings, which need libmpi_cxx at link time.
target_compile_definitions(orowan_hdf5 PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
target_link_libraries(orowan_hdf5 PUBLIC MPI::MPI_C ${HDF5_C_LIBRARIES} ${HDF5_C_HL_LIBRARIES} ${HDF5_HL_LIBRARIES}
                      PRIVATE orowan_options)
