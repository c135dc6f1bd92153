#include "support/child_process.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <string_view>

extern char** environ;

namespace orowan::support {

namespace {

std::string_view name_of(std::string_view setting) {
  return setting.substr(0, setting.find('='));
}

// This process's environment with `settings` in place of the variables they name.
std::vector<std::string> child_environment(const std::vector<std::string>& settings) {
  std::vector<std::string> environment;
  for (char** variable = environ; *variable != nullptr; ++variable) {
    const std::string_view name = name_of(*variable);
    const bool replaced = std::any_of(settings.begin(), settings.end(), [&](const auto& setting) {
      return name_of(setting) == name;
    });
    if (!replaced) environment.emplace_back(*variable);
  }
  environment.insert(environment.end(), settings.begin(), settings.end());
  return environment;
}

// The NULL-terminated array of C strings that exec wants, pointing into `strings`.
std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& string : strings) pointers.push_back(string.data());
  pointers.push_back(nullptr);
  return pointers;
}

}  // namespace

int run_program(const std::vector<std::string>& arguments,
                const std::vector<std::string>& settings) {
  std::vector<std::string> argument_strings = arguments;
  std::vector<std::string> environment = child_environment(settings);
  const std::vector<char*> argv = c_strings(argument_strings);
  const std::vector<char*> envp = c_strings(environment);
  pid_t child = 0;
  if (posix_spawnp(&child, argv[0], nullptr, nullptr, argv.data(), envp.data()) != 0) return 127;
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace orowan::support
