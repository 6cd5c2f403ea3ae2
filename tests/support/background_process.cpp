#include "support/background_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

#include "stegnav/core/error.hpp"

extern char** environ;

namespace stegnav::test {
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// In the child, between fork and exec: only async-signal-safe calls.
void redirect(const char* path, int target) {
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ::_exit(127);
  if (::dup2(fd, target) < 0) ::_exit(127);  // dup2's copy has no O_CLOEXEC
  ::close(fd);
}

}  // namespace

BackgroundProcess::BackgroundProcess(const std::vector<std::string>& argv, const BackgroundOptions& options) {
  if (argv.empty()) throw Error("background process: no command");
  // everything the child needs is prepared before fork: after it, in a
  // process with threads, only async-signal-safe calls are allowed
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    const std::string name = text.substr(0, text.find('='));
    if (options.env.count(name) == 0) env_strings.push_back(text);
  }
  for (const auto& [name, value] : options.env) env_strings.push_back(name + "=" + value);
  std::vector<char*> env;
  for (std::string& entry : env_strings) env.push_back(entry.data());
  env.push_back(nullptr);
  const std::string out = options.stdout_path.empty() ? "/dev/null" : options.stdout_path;
  const std::string err = options.stderr_path.empty() ? "/dev/null" : options.stderr_path;

  started_ = now_seconds();
  pid_ = ::fork();
  if (pid_ < 0) throw Error(cat("background process: fork failed: ", std::strerror(errno)));
  if (pid_ == 0) {
    if (!options.working_dir.empty() && ::chdir(options.working_dir.c_str()) != 0) ::_exit(127);
    redirect(out.c_str(), STDOUT_FILENO);
    redirect(err.c_str(), STDERR_FILENO);
    ::execve(args[0], args.data(), env.data());
    ::_exit(127);
  }
}

BackgroundProcess::~BackgroundProcess() {
  if (exit_code_ < 0 && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    reap(true);
  }
}

bool BackgroundProcess::reap(bool block) {
  if (exit_code_ >= 0) return true;
  int status = 0;
  pid_t got = 0;
  struct rusage usage {};
  do {
    got = ::wait4(pid_, &status, block ? 0 : WNOHANG, &usage);
  } while (got < 0 && errno == EINTR);
  if (got != pid_) return false;
  cpu_seconds_ = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) exit_code_ = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) exit_code_ = 128 + WTERMSIG(status);
  else exit_code_ = 255;
  return true;
}

bool BackgroundProcess::running() { return !reap(false); }

void BackgroundProcess::send_signal(int signal) {
  if (exit_code_ < 0) ::kill(pid_, signal);
}

int BackgroundProcess::wait() {
  reap(true);
  return exit_code_;
}

bool BackgroundProcess::wait_for(int timeout_ms) {
  const double deadline = now_seconds() + timeout_ms / 1000.0;
  while (!reap(false)) {
    if (now_seconds() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

double BackgroundProcess::elapsed_seconds() const { return now_seconds() - started_; }

double BackgroundProcess::cpu_seconds() {
  if (!running()) return cpu_seconds_;
  // utime and stime, fields 14 and 15 of /proc/<pid>/stat, in clock ticks;
  // the command name (field 2) is in parentheses and may hold spaces
  std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return cpu_seconds_;  // just ended: the last value read
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i >= 14) ticks += std::stod(field);
  }
  cpu_seconds_ = ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
  return cpu_seconds_;
}

}  // namespace stegnav::test
