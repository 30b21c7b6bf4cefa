#include "cli_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace narrowgap::test {

namespace {

std::vector<std::string> childEnvironment(const EnvChanges& changes) {
  EnvChanges all = changes;
  all.emplace("NARROWGAP_PLUGIN_PATH", std::nullopt);  // no influence from the caller's shell
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    if (all.count(name) == 0) out.push_back(entry);
  }
  for (const auto& [name, value] : all) {
    if (value) out.push_back(name + "=" + *value);
  }
  return out;
}

}  // namespace

namespace {

// Starts the child with stdout and stderr on one pipe; returns the read end.
int spawnChild(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env,
               const std::filesystem::path& cwd, pid_t* pid) {
  std::vector<std::string> argv_text = {program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text = childEnvironment(env);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  const int spawn_error = posix_spawn(pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_error != 0) {
    close(pipe_fds[0]);
    throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(spawn_error));
  }
  return pipe_fds[0];
}

int waitChild(pid_t pid) {
  int wait_status = 0;
  while (waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
}

}  // namespace

CliResult runProgram(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env,
                     const std::filesystem::path& cwd) {
  pid_t pid = 0;
  const int fd = spawnChild(program, args, env, cwd, &pid);
  CliResult result;
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  result.status = waitChild(pid);
  return result;
}

RunningProgram::RunningProgram(const std::string& program, const std::vector<std::string>& args, const EnvChanges& env,
                               const std::filesystem::path& cwd) {
  pid_t pid = 0;
  fd_ = spawnChild(program, args, env, cwd, &pid);
  pid_ = pid;
}

RunningProgram::~RunningProgram() {
  if (fd_ >= 0) close(fd_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitChild(pid_);
  }
}

bool RunningProgram::readSome(int timeout_ms) {
  if (ended_) return false;
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, timeout_ms);
  if (ready <= 0) return true;  // nothing yet (or EINTR)
  char buffer[4096];
  const ssize_t n = read(fd_, buffer, sizeof buffer);
  if (n < 0) return errno == EINTR;
  if (n == 0) {
    ended_ = true;
    return false;
  }
  output_.append(buffer, static_cast<std::size_t>(n));
  return true;
}

bool RunningProgram::waitFor(const std::string& text, double guard_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(guard_s);
  while (output_.find(text) == std::string::npos) {
    if (!readSome(100) || std::chrono::steady_clock::now() > until) return output_.find(text) != std::string::npos;
  }
  return true;
}

void RunningProgram::signal(int signal_number) {
  if (pid_ > 0) kill(pid_, signal_number);
}

CliResult RunningProgram::finish() {
  while (readSome(1000)) {
  }
  CliResult result;
  result.output = output_;
  result.status = waitChild(pid_);
  pid_ = -1;
  return result;
}

std::string fixturePluginPath() { return NARROWGAP_TEST_PLUGIN_PATH; }

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "narrowgap-cli-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path ScratchDir::write(const std::string& name, const std::string& text) const {
  const auto file = path_ / name;
  std::ofstream(file) << text;
  return file;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> entries(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace narrowgap::test
