#pragma once
// Which MPI-IO implementation wrote the store (recorded in /provenance, attribute
// mpi_io_layer): Open MPI chooses between its own OMPIO (with a file-system component: ufs,
// lustre, gpfs, ...) and ROMIO per file system and MCA settings (OMPI_MCA_io=romio321), and
// neither says so through MPI_File_get_info. The components Open MPI has loaded for the open
// file tell: OMPIO loads mca_common_ompio and one mca_fs_* module, ROMIO only mca_io_romio*.

#include <string>

namespace orowan::engine {

// E.g. "OMPIO (fs ufs)", "ROMIO (romio321)", or "unknown" where it cannot tell. Call while
// an MPI-IO file is open.
std::string mpi_io_layer();

// MPI_Get_library_version, first line.
std::string mpi_library_version();

}  // namespace orowan::engine
