#include "lammps_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lammps_data_file.hpp"
#include "lammps_input_script.hpp"

namespace orowan::reference {
namespace {

// A directory made by mkdtemp under the system temporary directory, removed with its content.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(bool keep) : keep_(keep) {
    std::string pattern = (std::filesystem::temp_directory_path() / "orowan-lammps-XXXXXX");
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error(
          fmt::format("cannot create a temporary directory {}: {}", pattern, std::strerror(errno)));
    }
    path_ = pattern;
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    if (keep_) {
      spdlog::info("LAMMPS working directory kept: {}", path_.string());
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool keep_;
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of a LAMMPS log that report an error, or its last lines if none does.
std::string error_lines(const std::string& log) {
  std::istringstream in(log);
  std::string line, errors, tail[5];
  std::size_t count = 0;
  while (std::getline(in, line)) {
    if (line.find("ERROR") != std::string::npos) errors += line + "\n";
    tail[count++ % 5] = line;
  }
  if (!errors.empty()) return errors;
  std::string last;
  for (std::size_t k = count > 5 ? count - 5 : 0; k < count; ++k) last += tail[k % 5] + "\n";
  return last;
}

// Runs `executable -in in.lammps -log log.lammps -screen none` in `directory`; its exit status.
int run_in(const std::filesystem::path& executable, const std::filesystem::path& directory) {
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (child == 0) {
    if (chdir(directory.c_str()) != 0) _exit(127);
    execl(executable.c_str(), "lmp", "-in", lammps_input_file_name, "-log", lammps_log_file_name,
          "-screen", "none", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed for lmp");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::optional<std::filesystem::path> find_lammps_executable() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream directories(path);
  std::string directory;
  while (std::getline(directories, directory, ':')) {
    if (directory.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(directory) / "lmp";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

LammpsResult run_lammps(const LammpsJob& job, bool keep_directory) {
  const std::optional<std::filesystem::path> lmp = find_lammps_executable();
  if (!lmp) {
    throw std::runtime_error(
        "LAMMPS executable 'lmp' not found on PATH (Debian: apt-get install lammps)");
  }
  const TemporaryDirectory directory(keep_directory);
  const std::filesystem::path& dir = directory.path();
  // Margin in y: the fixed boundary must hold the walls and any mobile particle that bulges.
  const double y_margin = 5.0 * job.scene.material.diameter;
  write_lammps_data(dir / lammps_data_file_name, phase_start_state(job), job.box,
                    job.scene.material, y_margin);
  {
    std::ofstream input(dir / lammps_input_file_name);
    input << lammps_input_script(job);
    if (!input) throw std::runtime_error("cannot write the LAMMPS input script in " + dir.string());
  }

  const int status = run_in(*lmp, dir);
  LammpsResult result;
  result.log = read_text(dir / lammps_log_file_name);
  if (status != 0) {
    throw std::runtime_error(fmt::format("lmp failed (exit status {}) in {}:\n{}", status,
                                         dir.string(), error_lines(result.log)));
  }
  result.loop_time = parse_loop_time(result.log);
  for (const long step : job.snapshot_steps) {
    result.snapshots.push_back(read_lammps_snapshot(dir / lammps_snapshot_file_name(step)));
  }
  if (job.observable_interval > 0) {
    result.observables = read_lammps_observables(dir / lammps_observables_file_name);
  }
  return result;
}

}  // namespace orowan::reference
