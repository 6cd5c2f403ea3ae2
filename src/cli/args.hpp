#pragma once
// A small command-line parser for the subcommands: options are "--name value"
// or "--name=value" and boolean "--flag"; anything left over is an error.
#include <map>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"

namespace stegnav::cli {

class Args {
 public:
  // `command` names the subcommand in messages ("stegnav render").
  Args(std::string command, const std::vector<std::string>& args);

  // True when the flag is present (and consumes it).
  bool flag(const std::string& name);
  std::optional<std::string> value(const std::string& name);
  std::string required(const std::string& name);
  // All values of a repeatable option, in order.
  std::vector<std::string> values(const std::string& name);
  // Arguments not starting with "--"; call after every value() so option
  // values are not taken for positionals.
  std::vector<std::string> positionals();

  double number(const std::string& name, double fallback);
  int integer(const std::string& name, int fallback);
  // A seed: a non-negative integer below 2^64, in decimal digits; throws
  // "<command>: --seed = 'x': must be a non-negative integer" otherwise.
  std::uint64_t seed(const std::string& name);
  std::uint64_t seed(const std::string& name, std::uint64_t fallback);
  // "x,y,z" in metres.
  Vec3f vec3(const std::string& name);

  // Throws naming the first argument nobody asked for.
  void finish() const;

 private:
  struct Item {
    std::string text;
    bool used = false;
  };
  std::string command_;
  std::vector<Item> items_;
};

// A command made of subcommands ("stegnav bench render ..."): with no
// argument or --help it prints `help` (exit 2 or 0); the first argument names
// the subcommand, which gets the rest (--help among them prints `help`); an
// unknown one is an error listing those there are.
struct Subcommand {
  const char* name;
  int (*run)(Args& args);
};
int run_subcommand(const std::string& command, const std::vector<std::string>& arguments, const char* help,
                   const std::vector<Subcommand>& subcommands);

double parse_number(const std::string& text, const std::string& what);
// A non-negative integer below 2^64 in decimal digits; throws
// "<what> = 'x': must be a non-negative integer" otherwise.
std::uint64_t parse_seed(const std::string& text, const std::string& what);
Vec3f parse_vec3(const std::string& text, const std::string& what);

}  // namespace stegnav::cli
