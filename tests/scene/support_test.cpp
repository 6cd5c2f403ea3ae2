// Tests of the small test-support utilities: TempDir and run_command.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

TEST_CASE("temp dir: unique, usable, removed with its contents", "[support]") {
  std::string root;
  {
    const TempDir a, b;
    CHECK(a.root() != b.root());
    CHECK(a.root().rfind("/tmp/stegnav-test-", 0) == 0);
    CHECK(std::filesystem::is_directory(a.root()));
    CHECK(a.path("x.txt") == a.root() + "/x.txt");
    std::filesystem::create_directories(a.path("sub/dir"));
    std::ofstream(a.path("sub/dir/file.txt")) << "data";
    root = a.root();
  }
  CHECK_FALSE(std::filesystem::exists(root));
}

TEST_CASE("run_command: stdout, stderr and exit code", "[support]") {
  const CommandResult ok = run_command("echo out; echo err >&2");
  CHECK(ok.exit_code == 0);
  CHECK(ok.stdout_text == "out\n");
  CHECK(ok.stderr_text == "err\n");
  const CommandResult failed = run_command("printf 'partial'; exit 3  # a trailing comment");
  CHECK(failed.exit_code == 3);
  CHECK(failed.stdout_text == "partial");
  CHECK(run_command("kill -9 $$").exit_code == 128 + 9);
  CHECK(run_command(shell_quote("/no/such/program")).exit_code == 127);
}

TEST_CASE("run_command: shell_quote survives quotes and spaces", "[support]") {
  const std::string tricky = "it's a \"test\" $HOME `x`";
  CHECK(run_command("printf '%s' " + shell_quote(tricky)).stdout_text == tricky);
  CHECK_FALSE(stegnav_binary().empty());
  CHECK(std::filesystem::exists(source_dir() + "/CMakeLists.txt"));
}

}  // namespace stegnav::test
