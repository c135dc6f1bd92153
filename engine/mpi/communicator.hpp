#pragma once
// A communicator of our own: a duplicate of MPI_COMM_WORLD (or of another communicator), freed
// when the object goes away, so that the engine's messages can never match anyone else's.

#include <mpi.h>

#include <string>

namespace orowan::mpi {

class Communicator {
 public:
  // Duplicates `parent` (collective over it).
  explicit Communicator(MPI_Comm parent = MPI_COMM_WORLD);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  MPI_Comm get() const { return communicator_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  void barrier() const;
  // Rank 0's value on every rank.
  void broadcast(int& value) const;
  void broadcast(std::string& text) const;

 private:
  MPI_Comm communicator_ = MPI_COMM_NULL;
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0's `text` on every rank of `communicator` (collective).
void broadcast(MPI_Comm communicator, std::string& text);

// Name of the machine this process runs on (MPI_Get_processor_name).
std::string processor_name();

}  // namespace orowan::mpi
