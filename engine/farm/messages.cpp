#include "engine/farm/messages.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <string>
#include <thread>

#include "store/store_layout.hpp"

namespace orowan::engine::messages {
namespace {

constexpr int master = 0;

// RunReport as plain bytes (the ranks of one job run the same binary).
struct WireReport {
  std::int64_t run = 0;
  std::int64_t outcome = 0;
  std::int64_t status = 0;
  std::int64_t steps_done = 0;
  std::int64_t failure_step = -1;
  std::int64_t series_length = 0;
  std::int64_t rank = -1;
  std::int64_t restarts = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  double stop_strain = 0.0;
  double stop_mu_b = 0.0;
  double stop_relative_error = 0.0;
  double phase_seconds[kernel::step_phase_count] = {};
  char failure_reason[store_layout::failure_reason_width] = {};
  char stop_reason[store_layout::stop_reason_width] = {};
  char host[store_layout::host_width] = {};
  char finished_utc[store_layout::utc_width] = {};
};

// WorkerFault as plain bytes; the cause is cut at the buffer's size.
struct WireFault {
  std::int64_t run = 0;
  std::int64_t kind = 0;
  char cause[1024] = {};
};

template <std::size_t N>
void copy_text(char (&destination)[N], const std::string& text) {
  const std::size_t length = std::min(N - 1, text.size());
  std::memcpy(destination, text.data(), length);
  destination[length] = '\0';
}

template <std::size_t N>
std::string text_of(const char (&source)[N]) {
  return std::string(source, strnlen(source, N));
}

}  // namespace

std::optional<Received> probe(MPI_Comm communicator, int source) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, communicator, &flag, &status);
  if (!flag) return std::nullopt;
  return Received{.source = status.MPI_SOURCE, .tag = status.MPI_TAG};
}

Received poll_for_message(MPI_Comm communicator, int source, std::chrono::milliseconds interval) {
  while (true) {
    if (const std::optional<Received> message = probe(communicator, source)) return *message;
    std::this_thread::sleep_for(interval);
  }
}

void send_assign(MPI_Comm communicator, int worker, std::size_t run) {
  const std::int64_t value = static_cast<std::int64_t>(run);
  MPI_Send(&value, 1, MPI_INT64_T, worker, assign, communicator);
}

std::size_t receive_assign(MPI_Comm communicator) {
  std::int64_t value = 0;
  MPI_Recv(&value, 1, MPI_INT64_T, master, assign, communicator, MPI_STATUS_IGNORE);
  return static_cast<std::size_t>(value);
}

void send_signal(MPI_Comm communicator, int worker, Tag tag) {
  MPI_Send(nullptr, 0, MPI_BYTE, worker, tag, communicator);
}

void receive_signal(MPI_Comm communicator, Tag tag) {
  MPI_Recv(nullptr, 0, MPI_BYTE, master, tag, communicator, MPI_STATUS_IGNORE);
}

void send_checkpointed(MPI_Comm communicator, std::size_t run, long step) {
  const std::int64_t values[2] = {static_cast<std::int64_t>(run), step};
  MPI_Send(values, 2, MPI_INT64_T, master, checkpointed, communicator);
}

Checkpointed receive_checkpointed(MPI_Comm communicator, int worker) {
  std::int64_t values[2] = {};
  MPI_Recv(values, 2, MPI_INT64_T, worker, checkpointed, communicator, MPI_STATUS_IGNORE);
  return Checkpointed{.run = static_cast<std::size_t>(values[0]), .step = values[1]};
}

void send_report(MPI_Comm communicator, const RunReport& report) {
  WireReport wire;
  wire.run = static_cast<std::int64_t>(report.run);
  wire.outcome = static_cast<std::int64_t>(report.outcome);
  wire.status = static_cast<std::int64_t>(report.record.status);
  wire.steps_done = report.record.steps_done;
  wire.failure_step = report.record.failure_step;
  wire.series_length = report.record.series_length;
  wire.rank = report.provenance.rank;
  wire.restarts = report.provenance.restarts;
  wire.wall_seconds = report.provenance.wall_seconds;
  wire.particle_steps_per_second = report.provenance.particle_steps_per_second;
  wire.stop_strain = report.record.stop_strain;
  wire.stop_mu_b = report.record.stop_mu_b;
  wire.stop_relative_error = report.record.stop_relative_error;
  std::copy(report.provenance.phase_seconds.begin(), report.provenance.phase_seconds.end(),
            wire.phase_seconds);
  copy_text(wire.failure_reason, report.record.failure_reason);
  copy_text(wire.stop_reason, report.record.stop_reason);
  copy_text(wire.host, report.provenance.host);
  copy_text(wire.finished_utc, report.provenance.finished_utc);
  MPI_Send(&wire, sizeof wire, MPI_BYTE, master, Tag::report, communicator);
}

RunReport receive_report(MPI_Comm communicator, int worker) {
  WireReport wire;
  MPI_Recv(&wire, sizeof wire, MPI_BYTE, worker, Tag::report, communicator, MPI_STATUS_IGNORE);
  RunReport report;
  report.run = static_cast<std::size_t>(wire.run);
  report.outcome = static_cast<RunOutcome>(wire.outcome);
  report.record = RunRecord{.status = static_cast<RunStatus>(wire.status),
                            .steps_done = wire.steps_done,
                            .failure_step = wire.failure_step,
                            .failure_reason = text_of(wire.failure_reason),
                            .stop_reason = text_of(wire.stop_reason),
                            .series_length = wire.series_length,
                            .stop_strain = wire.stop_strain,
                            .stop_mu_b = wire.stop_mu_b,
                            .stop_relative_error = wire.stop_relative_error};
  report.provenance = ProvenanceRecord{.host = text_of(wire.host),
                                       .rank = wire.rank,
                                       .wall_seconds = wire.wall_seconds,
                                       .particle_steps_per_second = wire.particle_steps_per_second,
                                       .finished_utc = text_of(wire.finished_utc),
                                       .restarts = wire.restarts};
  std::copy(std::begin(wire.phase_seconds), std::end(wire.phase_seconds),
            report.provenance.phase_seconds.begin());
  return report;
}

void send_fault(MPI_Comm communicator, const WorkerFault& fault) {
  WireFault wire;
  wire.run = static_cast<std::int64_t>(fault.run);
  wire.kind = static_cast<std::int64_t>(fault.kind);
  copy_text(wire.cause, fault.cause);
  MPI_Send(&wire, sizeof wire, MPI_BYTE, master, Tag::fault, communicator);
}

WorkerFault receive_fault(MPI_Comm communicator, int worker) {
  WireFault wire;
  MPI_Recv(&wire, sizeof wire, MPI_BYTE, worker, Tag::fault, communicator, MPI_STATUS_IGNORE);
  return WorkerFault{.run = static_cast<std::size_t>(wire.run),
                     .kind = static_cast<FaultKind>(wire.kind),
                     .cause = text_of(wire.cause)};
}

void send_alive(MPI_Comm communicator, std::size_t run) {
  const std::int64_t value = static_cast<std::int64_t>(run);
  MPI_Send(&value, 1, MPI_INT64_T, master, alive, communicator);
}

void receive_alive(MPI_Comm communicator, int worker) {
  std::int64_t value = 0;
  MPI_Recv(&value, 1, MPI_INT64_T, worker, alive, communicator, MPI_STATUS_IGNORE);
}

}  // namespace orowan::engine::messages
