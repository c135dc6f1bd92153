// `orowan plan CAMPAIGN`: what a campaign will run and what it costs, before any MPI work.
// Prints the run counts, particle-steps, the estimated core-hours (engine/campaign/
// cost_model.hpp: every run at full length, an upper bound) and, for adaptive campaigns, the
// expected core-hours and wall time with adaptive stopping (engine/campaign/expected_cost.hpp),
// the longest run, the launch line for this machine and, with --walltime, the batch-job shape
// for a cluster (engine/campaign/job_shape.hpp). `--calibrate` times the kernel here and prints
// the speeds the cost model should hold.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app/commands.hpp"
#include "app/duration_text.hpp"
#include "app/logging.hpp"
#include "app/output_location.hpp"
#include "engine/campaign/campaign.hpp"
#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/expected_cost.hpp"
#include "engine/campaign/job_shape.hpp"
#include "engine/campaign/kernel_speed_calibration.hpp"
#include "engine/campaign/memory_estimate.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/campaign/schedule_estimate.hpp"
#include "engine/campaign/spin_warning.hpp"
#include "engine/checkpoint/space_needed.hpp"
#include "engine/store/store_size.hpp"
#include "support/wrapped_text.hpp"

namespace orowan::app {
namespace {

struct PlanOptions {
  std::string campaign_path;
  int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::optional<double> walltime_hours;
  double stop_margin_seconds = 300.0;
  std::optional<double> speed_frictionless;
  std::optional<double> speed_frictional;
  bool calibrate = false;
  bool list_runs = false;
  // The kernel path whose speeds the estimate uses (cost_model.hpp holds one pair per path),
  // e.g. to plan on a login node for compute nodes of another CPU; unset: the path this
  // process runs.
  std::optional<std::string> kernel_path;
};

// "" if `name` names a kernel path of this build, else why not (a CLI11 check).
std::string check_kernel_path_name(const std::string& name) {
  if (kernel::built_kernel_path_named(name)) return "";
  std::string built;
  for (const kernel::KernelPath path : kernel::built_kernel_paths())
    built += (built.empty() ? "" : ", ") + kernel::kernel_path_name(path);
  return fmt::format("'{}' is not a kernel path of this build (built: {}; v3 and v4 name them too)",
                     name, built);
}

// The path the estimate is for (a name checked by check_kernel_path_name).
kernel::KernelPath planned_kernel_path(const PlanOptions& options) {
  if (!options.kernel_path) return kernel::active_kernel_path();
  return kernel::built_kernel_path_named(*options.kernel_path).value();
}

std::string duration(double seconds) {
  return duration_text(seconds);
}

// What the sbatch line names, as absolute paths, so that it runs from any folder: this very
// binary, the batch script installed beside it (bin/../share/orowan/slurm/) or else the source
// tree's, and the campaign.
struct SubmitPaths {
  std::string orowan, batch_script, campaign;
};

SubmitPaths submit_paths(const std::string& campaign_path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  SubmitPaths paths{.orowan = error ? std::string("orowan") : executable.string(),
                    .batch_script = OROWAN_SBATCH_SOURCE,
                    .campaign = fs::absolute(campaign_path).lexically_normal().string()};
  if (!error) {
    const fs::path installed =
        executable.parent_path() / ".." / "share" / "orowan" / "slurm" / "campaign.sbatch";
    if (fs::is_regular_file(installed)) paths.batch_script = fs::weakly_canonical(installed);
  }
  return paths;
}

std::string describe(const engine::PlannedRun& run) {
  const kernel::Scene& s = run.scene;
  std::string text = fmt::format("{} ({},{}) alpha {} restitution {}",
                                 run.kind == engine::RunKind::relaxation ? "relaxation" : "shear",
                                 s.shape.cells_x, s.shape.rows, s.shape.alpha, s.restitution);
  if (run.kind == engine::RunKind::shear) {
    text += fmt::format(" shear_rate {} friction {}", run.shear.shear_rate, run.shear.friction);
  }
  return text;
}

void print_runs(const engine::RunPlan& plan) {
  fmt::print("{:>5} {:16} {:>10} {:>4} {:>4} {:>6} {:>11} {:>10} {:>8} {:>9} {:>10}\n", "index",
             "id", "kind", "N_x", "N_y", "alpha", "restitution", "shear_rate", "friction", "steps",
             "core-s");
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const engine::PlannedRun& run = plan.runs[i];
    const bool shear = run.kind == engine::RunKind::shear;
    fmt::print("{:>5} {:16} {:>10} {:>4} {:>4} {:>6} {:>11} {:>10} {:>8} {:>9} {:>10.4g}\n", i,
               run.id, shear ? "shear" : "relaxation", run.scene.shape.cells_x,
               run.scene.shape.rows, run.scene.shape.alpha, run.scene.restitution,
               shear ? fmt::format("{}", run.shear.shear_rate) : "-",
               shear ? fmt::format("{}", run.shear.friction) : "-", run.steps, run.estimated_cost);
  }
  fmt::print("\n");
}

// `expected`: the plan with each run's expected cost in place of its upper bound, for adaptive
// campaigns (printed beside the upper bound).
void print_by_size(const engine::RunPlan& plan, const std::optional<engine::RunPlan>& expected) {
  struct SizeTotal {
    std::size_t particles = 0, runs = 0;
    double core_seconds = 0.0, expected_core_seconds = 0.0;
  };
  std::map<std::pair<int, int>, SizeTotal> sizes;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const engine::PlannedRun& run = plan.runs[i];
    SizeTotal& total = sizes[{run.scene.shape.cells_x, run.scene.shape.rows}];
    total.particles = engine::particle_count(run.scene.shape, run.scene.material);
    ++total.runs;
    total.core_seconds += run.estimated_cost;
    if (expected) total.expected_core_seconds += expected->runs[i].estimated_cost;
  }
  const char* label = "by size:";
  for (const auto& [size, total] : sizes) {
    fmt::print("{:17}({},{}) {} particles: {} runs, {:.4g} core-hours", label, size.first,
               size.second, total.particles, total.runs, total.core_seconds / 3600.0);
    if (expected) fmt::print(", expected {:.4g}", total.expected_core_seconds / 3600.0);
    fmt::print("\n");
    label = "";
  }
}

// The plan with every run's estimated_cost replaced by its expected cost under adaptive
// stopping, so the schedule estimate replays it at the expected run lengths. (The master
// orders runs by the upper bound; this replay orders them by the expected cost, which differs
// only in the order of runs that stop early.)
engine::RunPlan expected_plan(engine::RunPlan plan, const engine::KernelSpeed& speed) {
  for (engine::PlannedRun& run : plan.runs)
    run.estimated_cost = engine::expected_core_seconds(run, speed);
  return plan;
}

double total_cost(const engine::RunPlan& plan) {
  double core_seconds = 0.0;
  for (const engine::PlannedRun& run : plan.runs) core_seconds += run.estimated_cost;
  return core_seconds;
}

void print_expected_cost(const engine::RunPlan& expected) {
  const engine::StopModelError& error = engine::stop_model_error;
  const double core_seconds = total_cost(expected);
  // The per-run error as a percentage: one rms of log(predicted / measured), a factor
  // exp(0.58) = 1.79 either way, printed as ~79%.
  fmt::print(
      "expected cost:   {:.4g} core-hours = {} on one core (adaptive stopping, model error "
      "~{:.0f}% per run; upper bound above)\n",
      core_seconds / 3600.0, duration(core_seconds), 100.0 * (std::exp(error.rms_log_ratio) - 1.0));
  fmt::print(
      "  (each shear run until its strain, record window and window of {} dislocation passes "
      "allow a stop; on campaigns/adaptive.yaml predicted / measured stop steps {:.2f} ... "
      "{:.2f}, rms of the log ratio {:.2f}: engine/campaign/expected_cost.hpp)\n",
      engine::window_dislocation_passes, error.min_ratio, error.max_ratio, error.rms_log_ratio);
}

void print_cluster(const PlanOptions& options, const engine::RunPlan& plan,
                   const engine::Campaign& campaign) {
  const engine::JobShape shape = engine::suggest_job_shape(
      plan, options.cores, *options.walltime_hours * 3600.0, options.stop_margin_seconds);
  fmt::print("\ncluster jobs of {} cores and {} h ({} s of each kept for checkpoint-and-exit):\n",
             shape.cores, *options.walltime_hours, shape.stop_margin);
  fmt::print("  ranks per job:  {} (mpirun -np {} on {} allocated cores; rank 0 idles)\n",
             shape.ranks, shape.ranks, shape.cores);
  fmt::print("  campaign:       {} of computing = {} job{} ({} requeue{})\n",
             duration(shape.schedule.makespan), shape.jobs, shape.jobs == 1 ? "" : "s",
             shape.requeues, shape.requeues == 1 ? "" : "s");
  fmt::print("  core-hours:     {:.4g} computing, {:.4g} allocated ({:.0f}% busy)\n",
             shape.compute_core_hours, shape.allocated_core_hours,
             100.0 * shape.compute_core_hours / shape.allocated_core_hours);
  const engine::PlannedRun& longest = plan.runs[shape.schedule.longest_run];
  const double checkpoint_seconds = longest.estimated_cost *
                                    static_cast<double>(campaign.protocol.checkpoint_interval) /
                                    static_cast<double>(longest.steps);
  fmt::print(
      "  checkpoints:    every {} steps = {} of the longest run (what a crash can lose; the "
      "time-limit signal loses nothing)\n",
      campaign.protocol.checkpoint_interval, duration(checkpoint_seconds));
  const long minutes = std::lround(*options.walltime_hours * 60.0);
  const SubmitPaths submit = submit_paths(campaign.source_path);
  fmt::print("  submit:         OROWAN={} sbatch --ntasks={} --time={}:{:02}:00 {} {}\n",
             submit.orowan, shape.cores, minutes / 60, minutes % 60, submit.batch_script,
             submit.campaign);
  if (shape.schedule.efficiency() < 0.8) {
    const double useful_cores = shape.schedule.busy_core_seconds / shape.schedule.critical_path;
    fmt::print(
        "  note:           the workers are busy only {:.0f}% of the time: beyond about {:.0f} "
        "cores the longest relaxation + shear chain ({}) bounds the wall time\n",
        100.0 * shape.schedule.efficiency(), std::ceil(useful_cores),
        duration(shape.schedule.critical_path));
  }
}

// With the stable time-step policy: the step of each group of runs that does not take
// time_step.max, and the cost of the policy against every run at max.
void print_time_steps(const engine::Campaign& campaign, const engine::RunPlan& plan,
                      const engine::KernelSpeed& speed) {
  if (campaign.time_step.policy != engine::TimeStepPolicy::stable) return;
  std::map<std::tuple<double, double, bool, double>, std::size_t> groups;  // alpha, e, mu>0, dt
  for (const engine::PlannedRun& run : plan.runs) {
    if (run.kind != engine::RunKind::shear || run.scene.time_step >= campaign.time_step.max)
      continue;
    ++groups[{run.scene.shape.alpha, run.scene.restitution, run.shear.friction > 0.0,
              run.scene.time_step}];
  }
  engine::Campaign fixed = campaign;
  fixed.time_step.policy = engine::TimeStepPolicy::fixed;
  engine::RunPlan fixed_plan = engine::plan_runs(fixed);
  for (engine::PlannedRun& run : fixed_plan.runs)  // at the speeds of the estimate above
    run.estimated_cost = engine::estimated_core_seconds(run, speed);
  const double fixed_cost = total_cost(fixed_plan);
  fmt::print(
      "time step:       policy stable, safety {}: every run at dt <= {:.3g} s and <= {} x "
      "its stability bounds (kernel/stability.hpp)\n",
      campaign.time_step.safety, campaign.time_step.max, campaign.time_step.safety);
  if (groups.empty()) {
    fmt::print("                 every run takes the largest step, {:.3g} s\n",
               campaign.time_step.max);
  }
  for (const auto& [key, count] : groups) {
    const auto& [alpha, restitution, frictional, dt] = key;
    fmt::print("                 alpha {} e {}{}: {} shear runs at dt = {:.4g} s ({:.3f} x max)\n",
               alpha, restitution, frictional ? " mu_p > 0" : "", count, dt,
               dt / campaign.time_step.max);
  }
  fmt::print(
      "                 cost of the policy: {:.4g} core-hours against {:.4g} at the fixed "
      "step (x {:.3f})\n",
      total_cost(plan) / 3600.0, fixed_cost / 3600.0, total_cost(plan) / fixed_cost);
}

std::string byte_size(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.3g} MB", bytes / 1e6);
  return fmt::format("{:.3g} kB", bytes / 1e3);
}

// The memory of one rank (engine/campaign/memory_estimate.hpp): a worker at the plan's most
// demanding run, term by term, the master, and what the launch line's ranks and a serial run
// hold in all.
void print_memory(const PlanOptions& options, const engine::RunPlan& plan) {
  const engine::PlannedRun& run = plan.runs[engine::most_demanding_run(plan)];
  const engine::MemoryEstimate worker = engine::worker_memory(run, plan.runs.size());
  const engine::MemoryEstimate master = engine::master_memory(plan);
  fmt::print("memory per rank: worker up to {}, master {} (engine/campaign/memory_estimate.hpp)\n",
             byte_size(worker.total_bytes()), byte_size(master.total_bytes()));
  std::vector<std::string> words = {fmt::format("worker at {}:", describe(run))};
  for (std::size_t k = 0; k < worker.terms.size(); ++k) {
    words.push_back(fmt::format("{} {}{}", worker.terms[k].name, byte_size(worker.terms[k].bytes),
                                k + 1 < worker.terms.size() ? "," : ""));
  }
  std::string indent = "  ";
  for (const std::string& line : support::wrapped_lines(words, 88, "")) {
    fmt::print("{}{}\n", indent, line);
    indent = "    ";
  }
  fmt::print(
      "  in all: {} for the {} ranks of the launch line below; {} for `orowan run` without "
      "mpirun (one process)\n",
      byte_size(master.total_bytes() + options.cores * worker.total_bytes()), options.cores + 1,
      byte_size(engine::serial_memory(plan).total_bytes()));
}

void print_plan(const PlanOptions& options, const engine::Campaign& campaign,
                const engine::RunPlan& plan, const engine::KernelSpeed& speed) {
  double relaxation_particle_steps = 0.0, shear_particle_steps = 0.0;
  for (const engine::PlannedRun& run : plan.runs) {
    (run.kind == engine::RunKind::relaxation ? relaxation_particle_steps : shear_particle_steps) +=
        engine::particle_steps(run);
  }
  const double core_seconds = total_cost(plan);
  std::optional<engine::RunPlan> expected;
  if (campaign.protocol.adaptive_stop) expected = expected_plan(plan, speed);
  fmt::print("campaign '{}' from {} (store {})\n", campaign.name, campaign.source_path,
             campaign.store);
  fmt::print("runs:            {} = {} relaxations + {} shear runs\n", plan.runs.size(),
             plan.relaxation_count, plan.shear_count());
  fmt::print("particle-steps:  {:.3g} (relaxations {:.3g}, shear runs {:.3g})\n",
             relaxation_particle_steps + shear_particle_steps, relaxation_particle_steps,
             shear_particle_steps);
  // For an adaptive campaign the full-length cost is only the bound that no run exceeds.
  const char* bound_note = expected ? " (upper bound: every run at full length)" : "";
  fmt::print("estimated cost:  {:.4g} core-hours = {} on one core{}\n", core_seconds / 3600.0,
             duration(core_seconds), bound_note);
  fmt::print(
      "  (kernel speed per core: {:.3g} particle-steps/s frictionless, {:.3g} with "
      "friction, kernel path {}; engine/campaign/cost_model.hpp)\n",
      speed.frictionless, speed.frictional, kernel::kernel_path_name(planned_kernel_path(options)));
  if (expected) print_expected_cost(*expected);
  print_by_size(plan, expected);
  print_time_steps(campaign, plan, speed);
  if (const std::string spin = engine::spin_warning_block(campaign); !spin.empty())
    spdlog::warn("{}", spin);

  const engine::ScheduleEstimate schedule = engine::estimate_schedule(plan, options.cores);
  const engine::PlannedRun& longest = plan.runs[schedule.longest_run];
  fmt::print("longest run:     {} = {} ({:.3g} particle-steps)\n", describe(longest),
             duration(longest.estimated_cost), engine::particle_steps(longest));
  fmt::print(
      "longest chain:   {} (a relaxation and its longest shear run: no core count is "
      "faster)\n",
      duration(schedule.critical_path));

  const std::uint64_t store_bytes = engine::expected_store_bytes(engine::store_shape(plan));
  const double megabytes = static_cast<double>(store_bytes) / 1e6;
  fmt::print("store size:      {}, allocated at creation (it does not grow as runs finish)\n",
             megabytes >= 1e3 ? fmt::format("{:.3g} GB", megabytes / 1e3)
                              : fmt::format("{:.3g} MB", megabytes));

  print_memory(options, plan);

  fmt::print("\nlaunch on {} core{}:  mpirun -np {} orowan run {}\n", options.cores,
             options.cores == 1 ? "" : "s", options.cores + 1, campaign.source_path);
  fmt::print(
      "  rank 0 is the master and idles between polls (< 2% of a core), so {} ranks on {} "
      "cores keep every core computing ({} workers)\n",
      options.cores + 1, options.cores, options.cores);
  fmt::print("  estimated wall time: {} ({:.0f}% of the workers' time busy){}\n",
             duration(schedule.makespan), 100.0 * schedule.efficiency(),
             expected ? ", upper bound" : "");
  if (expected) {
    const engine::ScheduleEstimate expected_schedule =
        engine::estimate_schedule(*expected, options.cores);
    fmt::print("  expected wall time:  {} with adaptive stopping ({:.0f}% busy)\n",
               duration(expected_schedule.makespan), 100.0 * expected_schedule.efficiency());
  }

  if (options.walltime_hours) print_cluster(options, plan, campaign);
}

engine::KernelSpeed kernel_speed(const PlanOptions& options) {
  const engine::KernelSpeed calibrated =
      engine::calibrated_kernel_speed(planned_kernel_path(options));
  engine::KernelSpeed speed = calibrated;
  if (options.calibrate) {
    const kernel::KernelPath path = kernel::active_kernel_path();
    spdlog::info("timing the kernel on the (100,40) crystal (about 10 s), {}",
                 kernel::kernel_path_summary());
    speed = engine::measure_kernel_speed();
    fmt::print(
        "measured kernel speed on this machine (one core, kernel path {}): {:.3g} "
        "particle-steps/s frictionless, {:.3g} with friction\n"
        "  cost_model.hpp holds {:.3g} and {:.3g}; to adopt the new values set\n"
        "  {}_kernel_speed{{.frictionless = {:.2g}, .frictional = {:.2g}}}\n\n",
        kernel::kernel_path_name(path), speed.frictionless, speed.frictional,
        calibrated.frictionless, calibrated.frictional,
        path == kernel::KernelPath::avx512 ? "avx512" : "baseline", speed.frictionless,
        speed.frictional);
  }
  if (options.speed_frictionless) speed.frictionless = *options.speed_frictionless;
  if (options.speed_frictional) speed.frictional = *options.speed_frictional;
  return speed;
}

int plan(const PlanOptions& options) {
  if (options.walltime_hours && *options.walltime_hours * 3600.0 <= options.stop_margin_seconds) {
    spdlog::error("--walltime {} h: must be longer than --stop-margin {} s",
                  *options.walltime_hours, options.stop_margin_seconds);
    return bad_input;
  }
  if (options.campaign_path.empty() && !options.calibrate) {
    spdlog::error("CAMPAIGN: missing: expected a campaign file (or --calibrate alone)");
    return bad_input;
  }
  const engine::KernelSpeed speed = kernel_speed(options);
  if (options.campaign_path.empty()) return done;

  const engine::Campaign campaign = engine::load_campaign(options.campaign_path);
  // The campaign's `run` would refuse a store it cannot write, so the plan does too.
  if (const auto reason = read_only_store_reason(campaign.store)) {
    spdlog::error("cannot write the store {}: {}", campaign.store, *reason);
    return resource_fault;
  }
  if (const auto reason = unwritable_store_reason(campaign.store)) {
    log_input_error(campaign.source_path, fmt::format("store: {}: cannot write the store there: {}",
                                                      campaign.store, *reason));
    return bad_input;
  }
  engine::RunPlan plan = engine::plan_runs(campaign);
  for (engine::PlannedRun& run : plan.runs) {
    run.estimated_cost = engine::estimated_core_seconds(run, speed);
  }
  if (options.list_runs) print_runs(plan);
  print_plan(options, campaign, plan, speed);
  // As `orowan run` on as many workers would check it before it starts.
  const engine::SpaceNeeded needed =
      engine::space_needed(plan, campaign.store, !std::filesystem::exists(campaign.store),
                           static_cast<std::size_t>(options.cores));
  if (const auto shortfall = engine::space_shortfall(needed, campaign.store)) {
    spdlog::error("{}", *shortfall);
    return resource_fault;
  }
  return done;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command = app.add_subcommand(
      "plan", "The runs of a campaign and what they cost, and how to launch it.");
  command->add_option("campaign", options->campaign_path, "campaign file (YAML, campaigns/)")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--cores,-c", options->cores,
                   "cores to compute on (one worker each; the master idles)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command
      ->add_option("--walltime", options->walltime_hours,
                   "time limit of one batch job [hours]: prints the cluster job shape")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--stop_margin,--stop-margin", options->stop_margin_seconds,
                   "seconds before the time limit at which the job checkpoints and exits "
                   "(sbatch --signal=B:USR1@SECONDS)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--speed_frictionless,--speed-frictionless", options->speed_frictionless,
                   "kernel speed to assume, particle-steps/s per core at mu_p = 0")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--speed_frictional,--speed-frictional", options->speed_frictional,
                   "kernel speed to assume, particle-steps/s per core at mu_p > 0")
      ->check(CLI::PositiveNumber);
  CLI::Option* calibrate =
      command->add_flag("--calibrate", options->calibrate,
                        "time the kernel on this machine first and estimate with that speed");
  command
      ->add_option("--kernel_path,--kernel-path", options->kernel_path,
                   "estimate with the cost model's speeds of this kernel path (x86-64-v3 or "
                   "x86-64-v4, or v3, v4), e.g. for compute nodes of another CPU; default: the "
                   "path this machine runs")
      ->check(check_kernel_path_name)
      ->excludes(calibrate);
  command->add_flag("--runs", options->list_runs, "list every planned run");
  command->callback([options, &exit_code] {
    try {
      exit_code = plan(*options);
    } catch (const engine::CampaignError& error) {
      log_input_error(error.location(), error.problem());
      exit_code = bad_input;
    }
  });
}

}  // namespace orowan::app
