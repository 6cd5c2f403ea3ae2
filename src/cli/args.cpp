#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "stegnav/core/error.hpp"

namespace stegnav::cli {

Args::Args(std::string command, const std::vector<std::string>& args) : command_(std::move(command)) {
  for (const std::string& arg : args) {
    const auto equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      items_.push_back({arg.substr(0, equals)});
      items_.push_back({arg.substr(equals + 1)});
    } else {
      items_.push_back({arg});
    }
  }
}

bool Args::flag(const std::string& name) {
  bool found = false;
  for (Item& item : items_) {
    if (!item.used && item.text == name) {
      item.used = true;
      found = true;
    }
  }
  return found;
}

std::optional<std::string> Args::value(const std::string& name) {
  std::optional<std::string> found;
  for (size_t i = 0; i < items_.size(); ++i) {
    if (items_[i].used || items_[i].text != name) continue;
    if (i + 1 >= items_.size() || items_[i + 1].used) throw Error(cat(command_, ": ", name, " needs a value"));
    items_[i].used = items_[i + 1].used = true;
    found = items_[i + 1].text;
  }
  return found;
}

std::string Args::required(const std::string& name) {
  auto found = value(name);
  if (!found) throw Error(cat(command_, ": missing required option ", name, " (see --help)"));
  return *found;
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> found;
  for (size_t i = 0; i < items_.size(); ++i) {
    if (items_[i].used || items_[i].text != name) continue;
    if (i + 1 >= items_.size()) throw Error(cat(command_, ": ", name, " needs a value"));
    items_[i].used = items_[i + 1].used = true;
    found.push_back(items_[i + 1].text);
  }
  return found;
}

std::vector<std::string> Args::positionals() {
  std::vector<std::string> found;
  for (Item& item : items_) {
    if (!item.used && item.text.rfind("--", 0) != 0) {
      item.used = true;
      found.push_back(item.text);
    }
  }
  return found;
}

double Args::number(const std::string& name, double fallback) {
  auto text = value(name);
  return text ? parse_number(*text, cat(command_, ": ", name)) : fallback;
}

int Args::integer(const std::string& name, int fallback) {
  auto text = value(name);
  if (!text) return fallback;
  const double parsed = parse_number(*text, cat(command_, ": ", name));
  if (parsed != std::floor(parsed) || std::fabs(parsed) > 2e9) {
    throw Error(cat(command_, ": ", name, " = ", *text, ": must be an integer"));
  }
  return static_cast<int>(parsed);
}

std::uint64_t Args::seed(const std::string& name) { return parse_seed(required(name), cat(command_, ": ", name)); }

std::uint64_t Args::seed(const std::string& name, std::uint64_t fallback) {
  const auto text = value(name);
  return text ? parse_seed(*text, cat(command_, ": ", name)) : fallback;
}

Vec3f Args::vec3(const std::string& name) { return parse_vec3(required(name), cat(command_, ": ", name)); }

void Args::finish() const {
  for (const Item& item : items_) {
    if (!item.used) throw Error(cat(command_, ": unknown argument '", item.text, "' (see --help)"));
  }
}

std::uint64_t parse_seed(const std::string& text, const std::string& what) {
  const auto fail = [&] { return Error(cat(what, " = '", text, "': must be a non-negative integer")); };
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) throw fail();
  try {
    return std::stoull(text);
  } catch (const std::out_of_range&) {
    throw fail();
  }
}

int run_subcommand(const std::string& command, const std::vector<std::string>& arguments, const char* help,
                   const std::vector<Subcommand>& subcommands) {
  if (arguments.empty() || arguments[0] == "--help") {
    std::printf("%s", help);
    return arguments.empty() ? 2 : 0;
  }
  std::string names;
  for (const Subcommand& sub : subcommands) {
    names += cat(names.empty() ? "" : ", ", sub.name);
    if (arguments[0] != sub.name) continue;
    Args args(cat(command, " ", sub.name), std::vector<std::string>(arguments.begin() + 1, arguments.end()));
    if (args.flag("--help")) {
      std::printf("%s", help);
      return 0;
    }
    return sub.run(args);
  }
  throw Error(cat(command, ": unknown subcommand '", arguments[0], "' (available: ", names, ")"));
}

double parse_number(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double parsed = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(parsed)) {
    throw Error(cat(what, " = '", text, "': not a number"));
  }
  return parsed;
}

Vec3f parse_vec3(const std::string& text, const std::string& what) {
  std::stringstream in(text);
  std::string part;
  std::vector<double> parts;
  while (std::getline(in, part, ',')) parts.push_back(parse_number(part, what));
  if (parts.size() != 3) throw Error(cat(what, " = '", text, "': expected x,y,z"));
  return Vec3f(static_cast<float>(parts[0]), static_cast<float>(parts[1]), static_cast<float>(parts[2]));
}

}  // namespace stegnav::cli
