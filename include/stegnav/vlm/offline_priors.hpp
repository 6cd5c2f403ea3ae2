#pragma once
// The offline reasoner's priors, read from a data file
// (configs/priors/reasoner.json; docs/vlm.md, "Offline reasoner"):
//
//   { "description": "...",
//     "look_alikes": [["chair", "stool", "armchair"], ...],
//     "co_occurrence": {"bed": {"nightstand": 0.9, ...}, ...},
//     "colours": [{"name": "white", "saturation_max": 0.15, "value_min": 0.78}, ...] }
//
// Room affinity (which categories a room type holds) is the shared table of
// include/stegnav/core/room_priors.hpp, not repeated here.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "stegnav/core/json_fields.hpp"

namespace stegnav::vlm {

// One colour name over a box of HSV space; a pixel gets the first rule that holds.
struct ColourRule {
  std::string name;           // colour word as descriptions write it ("red")
  double hue_min_deg = 0.0;   // hue range in degrees [0, 360); min > max wraps through 0
  double hue_max_deg = 360.0;
  double saturation_min = 0.0;  // HSV saturation range in [0, 1]
  double saturation_max = 1.0;
  double value_min = 0.0;       // HSV value (brightness) range in [0, 1]
  double value_max = 1.0;

  bool holds(double hue_deg, double saturation, double value) const;
};

struct ReasonerPriors {
  std::vector<std::set<std::string>> look_alikes;  // groups of categories that look alike
  // category -> {category -> weight in [0, 1]}: how much one points to the other nearby
  std::map<std::string, std::map<std::string, double>> co_occurrence;
  std::vector<ColourRule> colours;  // the colour vocabulary, tried in order
  std::string sha256;               // of the file's bytes ("" when not read from a file)

  // True when a != b and some group holds both.
  bool look_alike(const std::string& a, const std::string& b) const;
  // The larger of co_occurrence[a][b] and co_occurrence[b][a] (0 when absent).
  double co_occurs(const std::string& a, const std::string& b) const;
  // The first rule's name that holds, "" when none does.
  std::string colour_name(double hue_deg, double saturation, double value) const;
  // Every colour name, once.
  std::set<std::string> colour_names() const;
  // Every category the priors mention.
  std::set<std::string> categories() const;
};

// Strict: an unknown field, a weight outside [0, 1], a group of fewer than two
// categories, a colour without a name or a range outside its domain is a
// stegnav::Error naming the file and the field.
ReasonerPriors read_reasoner_priors(JsonFields fields);
ReasonerPriors read_reasoner_priors_file(const std::string& path);

}  // namespace stegnav::vlm
