#pragma once
// A child process started with fork/exec that runs while the test goes on
// (run_command.hpp is for blocking runs): the tests that kill a run at a
// chosen moment (kill -9) and then resume it.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace stegnav::test {

struct BackgroundOptions {
  std::string working_dir;                   // chdir() here before exec ("" = stay)
  std::string stdout_path;                   // the child's standard output (truncated); "" = /dev/null
  std::string stderr_path;                   // the child's standard error (truncated); "" = /dev/null
  std::map<std::string, std::string> env;    // set (over the test's environment) in the child only
};

class BackgroundProcess {
 public:
  // Starts argv[0] (a path, not searched in PATH) with argv. Throws
  // stegnav::Error when fork() fails; an exec failure shows as exit code 127.
  BackgroundProcess(const std::vector<std::string>& argv, const BackgroundOptions& options = {});
  // Kills (SIGKILL) and reaps the child if it is still running.
  ~BackgroundProcess();
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;

  pid_t pid() const { return pid_; }
  // True until the child has been reaped (poll() or wait() saw it end).
  bool running();
  // Sends `signal` to the child (only while it has not been reaped).
  void send_signal(int signal);
  // Waits for the end; the exit status, or 128 + N when killed by signal N.
  int wait();
  // Waits at most timeout_ms; true when the child has ended (exit_code() set).
  bool wait_for(int timeout_ms);
  // The exit code once it has ended (-1 before).
  int exit_code() const { return exit_code_; }
  // Seconds since the start.
  double elapsed_seconds() const;
  // CPU seconds (user + system) the child has used: read from /proc while it
  // runs (in clock ticks, 10 ms), from wait4's rusage once reaped. Unlike
  // the wall clock it hardly grows with the machine's load.
  double cpu_seconds();

 private:
  bool reap(bool block);

  pid_t pid_ = -1;
  int exit_code_ = -1;
  double started_ = 0.0;  // steady clock, seconds
  double cpu_seconds_ = 0.0;
};

}  // namespace stegnav::test
