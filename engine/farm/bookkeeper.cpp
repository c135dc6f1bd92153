#include "engine/farm/bookkeeper.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "engine/campaign/cost_model.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {
namespace {

std::vector<RunRecord> read_records(const Store& store, const RunPlan& plan,
                                    const std::string& checkpoint_directory) {
  std::vector<RunRecord> records = store.runs().records();
  for (std::size_t relaxation = 0; relaxation < plan.relaxation_count; ++relaxation) {
    if (records[relaxation].status != RunStatus::done) continue;
    bool needed = false;
    for (std::size_t run = plan.relaxation_count; run < plan.runs.size(); ++run) {
      needed = needed || (plan.runs[run].relaxation_index == relaxation &&
                          (records[run].status == RunStatus::pending ||
                           records[run].status == RunStatus::running));
    }
    const std::string path = relaxed_state_path(checkpoint_directory, plan.runs[relaxation].id);
    if (needed && !std::filesystem::exists(path)) {
      spdlog::warn("relaxation {} is done but its relaxed state '{}' is missing: running it again",
                   plan.runs[relaxation].id, path);
      records[relaxation] = RunRecord{};
    }
  }
  return records;
}

std::vector<RunStatus> statuses(const std::vector<RunRecord>& records) {
  std::vector<RunStatus> status;
  for (const RunRecord& record : records) status.push_back(record.status);
  return status;
}

std::string describe(const PlannedRun& run) {
  const kernel::Scene& s = run.scene;
  if (run.kind == RunKind::relaxation) {
    return fmt::format("relaxation {} (N_x {}, N_y {}, alpha {}, e {})", run.id, s.shape.cells_x,
                       s.shape.rows, s.shape.alpha, s.restitution);
  }
  return fmt::format("shear {} (N_x {}, N_y {}, alpha {}, e {}, rate {} /s, mu_p {})", run.id,
                     s.shape.cells_x, s.shape.rows, s.shape.alpha, s.restitution,
                     run.shear.shear_rate, run.shear.friction);
}

}  // namespace

Bookkeeper::Bookkeeper(const Store& store, const RunPlan& plan,
                       const std::string& checkpoint_directory)
    : store_(store),
      plan_(plan),
      records_(read_records(store, plan, checkpoint_directory)),
      scheduler_(plan, statuses(records_)) {
  for (RunRecord& record : records_) {
    if (record.status == RunStatus::running) record.status = RunStatus::pending;
  }
  for (const std::size_t orphan : scheduler_.fail_orphans()) {
    const PlannedRun& relaxation = plan_.runs[plan_.runs[orphan].relaxation_index];
    records_[orphan].status = RunStatus::failed;
    records_[orphan].failure_reason = fmt::format("its relaxation {} failed", relaxation.id);
    records_[orphan].stop_reason = "failed";
    write(orphan);
  }
}

void Bookkeeper::write(std::size_t run) {
  store_.runs().write_record(run, records_[run]);
}

std::optional<std::size_t> Bookkeeper::start_next() {
  const std::optional<std::size_t> run = scheduler_.next();
  if (!run) return run;
  records_[*run].status = RunStatus::running;
  write(*run);
  spdlog::debug("starting {}", describe(plan_.runs[*run]));
  return run;
}

void Bookkeeper::count_steps(std::size_t run, long steps_done) {
  const PlannedRun& planned = plan_.runs.at(run);
  const long new_steps = steps_done - records_[run].steps_done;
  if (new_steps <= 0) return;
  progress_.add_particle_steps(
      static_cast<double>(particle_count(planned.scene.shape, planned.scene.material)) *
      static_cast<double>(new_steps));
}

void Bookkeeper::checkpointed(std::size_t run, long steps_done) {
  count_steps(run, steps_done);
  records_.at(run).steps_done = steps_done;
  write(run);
}

void Bookkeeper::finish(const RunReport& report) {
  const std::size_t run = report.run;
  const PlannedRun& planned = plan_.runs.at(run);
  count_steps(run, report.record.steps_done);
  if (report.outcome == RunOutcome::interrupted) {
    scheduler_.release(run);
    records_[run].status = RunStatus::pending;
    records_[run].steps_done = report.record.steps_done;
    write(run);
    spdlog::info("{}: checkpointed at step {} of {}", describe(planned), report.record.steps_done,
                 planned.steps);
    return;
  }
  records_[run] = report.record;
  write(run);
  store_.runs().write_provenance(run, report.provenance);
  const bool succeeded = report.outcome == RunOutcome::completed;
  if (succeeded) {
    spdlog::info("{}: done in {:.3g} s ({:.3g} particle-steps/s)", describe(planned),
                 report.provenance.wall_seconds, report.provenance.particle_steps_per_second);
  } else {
    spdlog::warn("{}: FAILED at step {}: {}", describe(planned), report.record.failure_step,
                 report.record.failure_reason);
  }
  for (const std::size_t orphan : scheduler_.finish(run, succeeded)) {
    records_[orphan].status = RunStatus::failed;
    records_[orphan].failure_reason = fmt::format("its relaxation {} failed", planned.id);
    records_[orphan].stop_reason = "failed";
    write(orphan);
  }
}

void Bookkeeper::fault(const WorkerFault& fault) {
  const std::size_t run = fault.run;
  const PlannedRun& planned = plan_.runs.at(run);
  if (fault.kind == FaultKind::resource) {
    scheduler_.release(run);
    records_[run].status = RunStatus::pending;  // steps_done: its last checkpoint
    write(run);
    spdlog::error("{}: {}", describe(planned), fault.cause);
    if (!resource_fault_) resource_fault_ = fault.cause;  // it names the run
    return;
  }
  records_[run].status = RunStatus::failed;
  records_[run].failure_reason = fault.cause.substr(0, store_layout::failure_reason_width - 1);
  records_[run].stop_reason = "failed";
  write(run);
  spdlog::warn("{}: FAILED: {}", describe(planned), fault.cause);
  for (const std::size_t orphan : scheduler_.finish(run, false)) {
    records_[orphan].status = RunStatus::failed;
    records_[orphan].failure_reason = fmt::format("its relaxation {} failed", planned.id);
    records_[orphan].stop_reason = "failed";
    write(orphan);
  }
}

double Bookkeeper::remaining_particle_steps() const {
  double remaining = 0.0;
  for (std::size_t run = 0; run < plan_.runs.size(); ++run) {
    const RunStatus status = scheduler_.status(run);
    if (status != RunStatus::pending && status != RunStatus::running) continue;
    const PlannedRun& planned = plan_.runs[run];
    const double particles =
        static_cast<double>(particle_count(planned.scene.shape, planned.scene.material));
    remaining += particles * static_cast<double>(planned.steps - records_[run].steps_done);
  }
  return remaining;
}

void Bookkeeper::log_progress_if_due() {
  progress_.log_if_due(counts(), remaining_particle_steps());
}

void Bookkeeper::log_summary() {
  progress_.log(counts(), remaining_particle_steps());
}

}  // namespace orowan::engine
