// The detector's default vocabulary (detector_config.hpp): one fixed list of
// HM3D-Semantics raw category names, the text prompts of an open-vocabulary
// detector. It holds the categories of the two shared GOAT-Bench val_unseen
// files' goals (island, microwave, mirror, picture, pillow, shower dial,
// stair, clothes hanger rod, coffee machine, dishwasher, dresser, nightstand,
// refrigerator), HM3D ObjectNav's six (chair, bed, plant, toilet, tv, sofa)
// and common HM3D-Semantics objects, among them every object category the
// scene generator places (tests/perception/detector_config_test.cpp checks
// that against the furnishing rules) and some it never places, as a real
// prompt list would. Walls, floors and ceilings are not prompts.
#include "stegnav/perception/detector_config.hpp"

namespace stegnav::perception {

std::vector<std::string> default_vocabulary() {
  return {
      // seating and tables
      "chair", "armchair", "sofa", "stool", "bench", "ottoman", "office chair", "dining chair", "table",
      "coffee table", "dining table", "desk", "side table",
      // beds and storage
      "bed", "nightstand", "dresser", "wardrobe", "cabinet", "kitchen cabinet", "chest of drawers", "bookshelf",
      "shelf", "tv stand", "clothes hanger rod", "rack",
      // kitchen
      "kitchen counter", "island", "refrigerator", "microwave", "stove", "oven", "dishwasher", "sink",
      "coffee machine", "toaster", "kettle", "cup", "mug", "bowl", "plate", "bottle", "pot", "jar",
      // bathroom and laundry
      "toilet", "bathtub", "shower", "shower dial", "towel", "mirror", "washing machine", "soap bottle",
      "tissue box", "laundry basket",
      // decor and lighting
      "picture", "photo", "plant", "decorative plant", "vase", "flower vase", "clock", "candle", "statue",
      "lamp", "table lamp", "wall lamp", "ceiling lamp", "curtain", "blinds", "rug", "pillow", "cushion",
      "blanket", "fireplace", "piano",
      // electronics and fittings
      "tv", "computer", "laptop", "printer", "speaker", "remote control", "light switch", "outlet", "vent",
      "thermostat", "radiator", "fan",
      // things on the floor and in rooms
      "book", "box", "basket", "trashcan", "shoe", "toy", "bag", "backpack", "suitcase", "bicycle",
      "exercise equipment", "guitar",
      // structure that is an object
      "stair", "railing", "door", "window",
  };
}

}  // namespace stegnav::perception
