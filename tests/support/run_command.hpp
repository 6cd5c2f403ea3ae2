#pragma once
// Running shell commands from tests (the CLI tests run the stegnav binary).
#include <string>

namespace stegnav::test {

struct CommandResult {
  int exit_code = -1;   // the command's exit status; 128 + N when killed by signal N
  std::string stdout_text;  // everything written to standard output
  std::string stderr_text;  // everything written to standard error
};

// Runs `command` with /bin/sh and waits for it. Throws stegnav::Error only
// when the command cannot be started; a failing command is a normal result.
CommandResult run_command(const std::string& command);

// Quotes one argument for /bin/sh: abc -> 'abc', it's -> 'it'\''s'.
std::string shell_quote(const std::string& argument);

// The stegnav executable built with the tests, and the source tree's root.
std::string stegnav_binary();
std::string source_dir();

}  // namespace stegnav::test
