#include "palpate/experiment/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

extern char** environ;

namespace palpate::experiment {

pid_t start_child(const std::string& program, const std::vector<std::string>& arguments,
                  const ChildOptions& options) {
  std::vector<std::string> words = {program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (options.directory) posix_spawn_file_actions_addchdir_np(&actions, options.directory->c_str());
  if (options.output) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, options.output->c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  // palpate blocks the signals it handles in every thread (one thread takes
  // them); a child must not inherit that mask.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);

  std::vector<std::string> environment;
  for (char** variable = environ; *variable != nullptr; ++variable)
    if (!std::string_view(*variable).starts_with("PALPATE_DIE_WITH_PARENT=")) environment.emplace_back(*variable);
  if (options.die_with_parent) environment.push_back("PALPATE_DIE_WITH_PARENT=" + std::to_string(::getpid()));
  std::vector<char*> envp;
  for (std::string& variable : environment) envp.push_back(variable.data());
  envp.push_back(nullptr);

  pid_t pid = 0;
  const bool search = program.find('/') == std::string::npos;
  const int error = search ? posix_spawnp(&pid, program.c_str(), &actions, &attributes, argv.data(), envp.data())
                           : posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) throw std::runtime_error("cannot start " + program + ": " + std::strerror(error));
  return pid;
}

FinishedChild wait_for_child(pid_t pid) {
  int status = 0;
  pid_t done = -1;
  do {
    done = ::waitpid(pid, &status, 0);
  } while (done < 0 && errno == EINTR);
  if (done < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  const bool exited = WIFEXITED(status);
  return {done, exited && WEXITSTATUS(status) == 0, exited ? WEXITSTATUS(status) : -1};
}

std::string own_executable() { return "/proc/self/exe"; }

std::string last_output_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    const std::size_t end = line.find_last_not_of(" \r\t");
    if (end != std::string::npos) last = line.substr(0, end + 1);
  }
  // A progress line rewritten in place ends at its last carriage return.
  const std::size_t cr = last.find_last_of('\r');
  if (cr != std::string::npos) last = last.substr(cr + 1);
  return last.substr(std::min(last.size(), last.find_first_not_of(" \t")));
}

}  // namespace palpate::experiment
