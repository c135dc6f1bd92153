#pragma once
// What the HDF5 library does when the process exits.
//
// By default HDF5 registers an atexit handler that closes every identifier still open. A file
// whose H5Fclose failed (a full disk: the final flush of a checkpoint fails with ENOSPC) stays
// registered half-closed, and that handler then dereferences it and the process dies with
// SIGSEGV in H5F__close_cb (HDF5 1.10.8, Debian 12) instead of exiting with its own code: a
// resource fault (exit 5) became exit 139. orowan closes every file it opens through the RAII
// wrappers before it exits, so the handler has nothing left to do but crash; it is turned off.

namespace orowan::hdf5 {

// Keeps HDF5 from registering its atexit cleanup. Must run before any other HDF5 call (the
// library registers the handler when it initialises); called first in main().
void skip_library_cleanup_at_exit();

}  // namespace orowan::hdf5
