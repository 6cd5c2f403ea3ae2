#include "support/run_command.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "stegnav/core/error.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int exit_code_of(int status) {
  if (status == -1) return -1;  // pclose itself failed
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

CommandResult run_command(const std::string& command) {
  // stderr goes to a file, stdout through the pipe
  const TempDir scratch("stegnav-command");
  const std::string stderr_path = scratch.path("stderr.txt");
  // (a newline before ')' so that a trailing comment in `command` is harmless)
  const std::string full = "( " + command + "\n) 2> " + shell_quote(stderr_path);
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) throw Error(cat("cannot run command: ", command));

  CommandResult result;
  char chunk[4096];
  size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof(chunk), pipe)) > 0) result.stdout_text.append(chunk, got);
  result.exit_code = exit_code_of(pclose(pipe));
  result.stderr_text = read_all(stderr_path);
  return result;
}

std::string shell_quote(const std::string& argument) {
  std::string quoted = "'";
  for (char c : argument) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string stegnav_binary() { return STEGNAV_BINARY; }
std::string source_dir() { return STEGNAV_SOURCE_DIR; }

}  // namespace stegnav::test
