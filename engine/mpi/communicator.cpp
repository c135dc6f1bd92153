#include "engine/mpi/communicator.hpp"

#include <stdexcept>

namespace orowan::mpi {

Communicator::Communicator(MPI_Comm parent) {
  if (MPI_Comm_dup(parent, &communicator_) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Comm_dup failed");
  }
  MPI_Comm_rank(communicator_, &rank_);
  MPI_Comm_size(communicator_, &size_);
}

Communicator::~Communicator() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (communicator_ != MPI_COMM_NULL && !finalized) MPI_Comm_free(&communicator_);
}

void Communicator::barrier() const {
  MPI_Barrier(communicator_);
}

void Communicator::broadcast(int& value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, communicator_);
}

void Communicator::broadcast(std::string& text) const {
  mpi::broadcast(communicator_, text);
}

void broadcast(MPI_Comm communicator, std::string& text) {
  long long length = static_cast<long long>(text.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, communicator);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, communicator);
}

std::string processor_name() {
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  return std::string(name, static_cast<std::size_t>(length));
}

}  // namespace orowan::mpi
