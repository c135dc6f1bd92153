#include "engine/farm/worker_fault.hpp"

#include <exception>
#include <new>
#include <system_error>

#include "engine/store/storage_fault.hpp"
#include "hdf5/error.hpp"

namespace orowan::engine {

WorkerFault current_fault(std::size_t run) {
  WorkerFault fault{.run = run, .kind = FaultKind::data, .cause = {}};
  try {
    throw;
  } catch (const StorageFault& error) {
    fault = {run, FaultKind::resource, error.what()};
  } catch (const hdf5::Error& error) {
    fault = {run, is_storage_errno(error.system_errno) ? FaultKind::resource : FaultKind::data,
             error.what()};
  } catch (const std::system_error& error) {  // std::filesystem::filesystem_error too
    fault = {run, is_storage_errno(error.code().value()) ? FaultKind::resource : FaultKind::data,
             error.what()};
  } catch (const std::bad_alloc&) {
    fault = {run, FaultKind::resource, "out of memory"};
  } catch (const std::exception& error) {
    fault = {run, FaultKind::data, error.what()};
  } catch (...) {
    fault = {run, FaultKind::data, "an unknown exception"};
  }
  return fault;
}

}  // namespace orowan::engine
