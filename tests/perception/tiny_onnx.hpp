#pragma once
// Tiny ONNX models for the perception tests, written by make_tiny_onnx.py
// (beside this file) with a python3 that has the onnx module: `python3` on
// the PATH first, then Debian's /usr/bin/python3 (where python3-onnx
// installs it), since a PATH python (pyenv, a venv) often lacks it.
#include <string>

#include <catch2/catch.hpp>

#include "support/run_command.hpp"

namespace stegnav::test {

struct TinyModel {
  std::string path;         // the written model; "" when skipped
  std::string skip_reason;  // why there is none (no python3 with onnx and numpy)
};

// The first python3 that imports onnx and numpy, or "" (cached).
inline const std::string& python_with_onnx() {
  static const std::string found = [] {
    for (const char* candidate : {"python3", "/usr/bin/python3"}) {
      const CommandResult probe = run_command(cat(shell_quote(candidate), " -c 'import onnx, numpy'"));
      if (probe.exit_code == 0) return std::string(candidate);
    }
    return std::string();
  }();
  return found;
}

// make_tiny_onnx.py <kind> <out> <options> (see the script). A script that
// fails for any reason other than a missing python or onnx fails the test.
inline TinyModel make_tiny_onnx(const std::string& kind, const std::string& out, const std::string& options = "") {
  const std::string& python = python_with_onnx();
  if (python.empty()) return {"", "no python3 with the onnx and numpy modules (Debian: python3-onnx)"};
  const std::string script = source_dir() + "/tests/perception/make_tiny_onnx.py";
  const CommandResult result =
      run_command(cat(shell_quote(python), " ", shell_quote(script), " ", kind, " ", shell_quote(out), " ", options));
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  return {out, ""};
}

}  // namespace stegnav::test
