#include "furnish_rules.hpp"

namespace stegnav::scene {
namespace {

using P = Placement;

// What every furnished room has on its walls, as HM3D annotates them: light
// switches and sockets, vents, now and then a thermostat or a wall lamp.
const std::vector<FurnitureRule> kFittings = {
    {"light switch", P::hang, 1.0f, 1, 2, nullptr, true},
    {"outlet", P::hang, 1.0f, 2, 4, nullptr, true},
    {"vent", P::hang, 0.5f, 1, 1, nullptr, false},
    {"thermostat", P::hang, 0.15f, 1, 1, nullptr, false},
    {"wall lamp", P::hang, 0.3f, 1, 2, nullptr, true},
};

std::vector<FurnitureRule> with_fittings(std::vector<FurnitureRule> rules) {
  rules.insert(rules.end(), kFittings.begin(), kFittings.end());
  return rules;
}

// Rules are applied in order, so partners come before what relates to them:
// furniture first, then the clutter on it (on_surface, on_shelf, on_seat) and
// on the floor by the walls, and what hangs on the walls last (a hung object
// keeps clear of everything below it). Categories are HM3D-Semantics' raw
// names (docs/catalogs.md); repetition is as real homes have it: sets of
// chairs, several pictures, pillows, books, towels.
const std::vector<FurnitureRule> kLivingRoom = with_fittings({
    {"sofa", P::wall, 1.0f, 1, 1, nullptr, false},
    {"cabinet|tv stand", P::facing, 0.9f, 1, 1, "sofa", false},
    {"tv", P::on_surface, 0.95f, 1, 1, "cabinet|tv stand", false},
    {"coffee table|table", P::center, 0.8f, 1, 1, nullptr, false},
    {"armchair", P::wall, 0.6f, 1, 2, nullptr, true},
    {"plant", P::wall, 0.9f, 1, 3, nullptr, false},
    {"lamp", P::wall, 0.6f, 1, 2, nullptr, true},
    {"bookshelf", P::wall, 0.6f, 1, 2, nullptr, true},
    {"piano", P::wall, 0.15f, 1, 1, nullptr, false},
    {"pillow", P::on_seat, 0.95f, 2, 5, "sofa", false},
    {"pillow", P::on_seat, 0.6f, 1, 1, "armchair", false},
    {"book", P::on_shelf, 0.95f, 5, 10, "bookshelf|shelf", false},
    {"book", P::on_shelf, 0.8f, 5, 10, "bookshelf|shelf", false},
    {"box|basket|vase", P::on_shelf, 0.5f, 1, 1, "bookshelf|shelf", false},
    {"remote control", P::on_surface, 0.7f, 1, 1, "coffee table|table", false},
    {"book", P::on_surface, 0.6f, 1, 2, "coffee table|table|cabinet", false},
    {"cup", P::on_surface, 0.5f, 1, 2, "coffee table|table", false},
    {"vase|bowl|candle", P::on_surface, 0.7f, 1, 2, "coffee table|table|cabinet", false},
    {"candle", P::on_surface, 0.4f, 1, 2, "cabinet|tv stand", true},
    {"plant", P::on_surface, 0.3f, 1, 1, "cabinet|tv stand", false},
    {"basket|toy", P::wall, 0.4f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.95f, 2, 5, nullptr, false},
    {"clock", P::hang, 0.4f, 1, 1, nullptr, false},
    {"rug", P::rug, 0.4f, 1, 1, nullptr, false},
});

const std::vector<FurnitureRule> kKitchen = with_fittings({
    {"refrigerator", P::wall, 1.0f, 1, 1, nullptr, false},
    {"kitchen counter|counter|cabinet", P::wall, 1.0f, 2, 4, nullptr, true},
    {"stove|oven", P::wall, 0.9f, 1, 1, nullptr, false},
    {"sink", P::wall, 0.8f, 1, 1, nullptr, false},
    {"dishwasher", P::wall, 0.7f, 1, 1, nullptr, false},
    {"island", P::center, 0.35f, 1, 1, nullptr, false},
    {"stool", P::around, 1.0f, 2, 3, "island", true},
    {"table", P::center, 0.6f, 1, 1, nullptr, false},
    {"chair", P::around, 1.0f, 2, 4, "table", true},
    {"microwave", P::on_surface, 0.7f, 1, 1, "kitchen counter|counter|cabinet", false},
    {"coffee machine", P::on_surface, 0.6f, 1, 1, "kitchen counter|counter|cabinet|island", false},
    {"toaster", P::on_surface, 0.5f, 1, 1, "kitchen counter|counter|cabinet", false},
    {"kettle", P::on_surface, 0.6f, 1, 1, "kitchen counter|counter|cabinet|stove", false},
    {"bottle", P::on_surface, 0.8f, 2, 4, "kitchen counter|counter|cabinet|island|table", false},
    {"bowl|cup", P::on_surface, 0.9f, 2, 5, "kitchen counter|counter|cabinet|island|table", false},
    {"cup", P::on_surface, 0.5f, 1, 3, "table|island", true},
    {"vase|bowl", P::on_surface, 0.4f, 1, 1, "table", false},
    {"plant", P::wall, 0.3f, 1, 1, nullptr, false},
    {"trashcan", P::wall, 0.8f, 1, 1, nullptr, false},
    {"clock", P::hang, 0.5f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.6f, 1, 2, nullptr, false},
});

const std::vector<FurnitureRule> kBedroom = with_fittings({
    {"bed", P::wall, 1.0f, 1, 1, nullptr, false},
    {"nightstand", P::beside, 0.85f, 1, 2, "bed", true},
    {"dresser", P::wall, 0.7f, 1, 1, nullptr, false},
    {"wardrobe|cabinet", P::wall, 0.5f, 1, 1, nullptr, false},
    {"chair|armchair", P::wall, 0.3f, 1, 1, nullptr, false},
    {"bookshelf", P::wall, 0.5f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.4f, 1, 1, nullptr, false},
    {"pillow", P::on_seat, 1.0f, 2, 4, "bed", false},
    {"pillow", P::on_seat, 0.6f, 1, 1, "armchair", false},
    {"lamp", P::on_surface, 0.7f, 1, 2, "nightstand", true},
    {"tv", P::on_surface, 0.3f, 1, 1, "dresser", false},
    {"book", P::on_surface, 0.6f, 1, 2, "nightstand|dresser", false},
    {"cup|bottle", P::on_surface, 0.3f, 1, 1, "nightstand", false},
    {"box|candle|vase|bottle", P::on_surface, 0.8f, 1, 3, "dresser|cabinet", false},
    {"box|basket", P::on_surface, 0.3f, 1, 1, "wardrobe", false},
    {"book", P::on_shelf, 0.95f, 5, 10, "bookshelf|shelf", false},
    {"toy|box", P::on_shelf, 0.5f, 1, 1, "bookshelf|shelf", false},
    {"shoe", P::wall, 0.6f, 1, 2, nullptr, true},
    {"shoe", P::beside, 1.0f, 1, 1, "shoe", true},
    {"toy", P::wall, 0.3f, 1, 2, nullptr, false},
    {"basket", P::wall, 0.3f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.9f, 2, 5, nullptr, false},
    {"mirror", P::hang, 0.4f, 1, 1, nullptr, false},
    {"clothes hanger rod", P::hang, 0.3f, 1, 1, nullptr, false},
    {"rug", P::rug, 0.3f, 1, 1, nullptr, false},
});

const std::vector<FurnitureRule> kBathroom = with_fittings({
    {"toilet", P::wall, 1.0f, 1, 1, nullptr, false},
    {"sink", P::wall, 1.0f, 1, 1, nullptr, false},
    {"bathtub|shower", P::wall, 0.8f, 1, 1, nullptr, false},
    {"cabinet", P::wall, 0.5f, 1, 1, nullptr, false},
    {"trashcan", P::wall, 0.6f, 1, 1, nullptr, false},
    {"basket", P::wall, 0.3f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.2f, 1, 1, nullptr, false},
    {"towel", P::on_surface, 0.6f, 1, 2, "cabinet", false},
    {"bottle", P::on_surface, 0.6f, 1, 3, "cabinet", false},
    {"shower dial", P::hang, 1.0f, 1, 1, "bathtub|shower", false},
    {"mirror", P::hang, 0.9f, 1, 1, nullptr, false},
    {"towel", P::hang, 0.9f, 2, 3, nullptr, true},
});

const std::vector<FurnitureRule> kDiningRoom = with_fittings({
    {"table", P::center, 1.0f, 1, 1, nullptr, false},
    {"chair", P::around, 1.0f, 4, 6, "table", true},
    {"cabinet|sideboard", P::wall, 0.7f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.7f, 1, 2, nullptr, false},
    {"lamp", P::wall, 0.4f, 1, 1, nullptr, false},
    {"vase|bowl", P::on_surface, 0.8f, 1, 1, "table", false},
    {"candle", P::on_surface, 0.5f, 1, 3, "table|cabinet|sideboard", true},
    {"cup", P::on_surface, 0.4f, 2, 4, "table", true},
    {"bottle", P::on_surface, 0.4f, 1, 2, "table|cabinet|sideboard", false},
    {"bowl|vase|box", P::on_surface, 0.6f, 1, 2, "cabinet|sideboard", false},
    {"picture", P::hang, 0.9f, 2, 5, nullptr, false},
    {"clock", P::hang, 0.3f, 1, 1, nullptr, false},
    {"rug", P::rug, 0.3f, 1, 1, nullptr, false},
});

const std::vector<FurnitureRule> kOffice = with_fittings({
    {"desk|table", P::wall, 1.0f, 1, 1, nullptr, false},
    {"chair", P::in_front, 1.0f, 1, 1, "desk|table", false},
    {"bookshelf", P::wall, 0.9f, 1, 2, nullptr, true},
    {"cabinet", P::wall, 0.4f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.5f, 1, 1, nullptr, false},
    {"trashcan", P::wall, 0.6f, 1, 1, nullptr, false},
    {"tv", P::on_surface, 0.8f, 1, 1, "desk|table", false},
    {"lamp", P::on_surface, 0.5f, 1, 1, "desk|table", false},
    {"book", P::on_surface, 0.7f, 1, 3, "desk|table", false},
    {"cup", P::on_surface, 0.5f, 1, 1, "desk|table", false},
    {"box", P::on_surface, 0.4f, 1, 1, "cabinet", false},
    {"book", P::on_shelf, 0.95f, 5, 10, "bookshelf|shelf", false},
    {"book", P::on_shelf, 0.9f, 5, 10, "bookshelf|shelf", false},
    {"box|basket|plant", P::on_shelf, 0.5f, 1, 1, "bookshelf|shelf", false},
    {"picture", P::hang, 0.7f, 1, 3, nullptr, false},
    {"clock", P::hang, 0.3f, 1, 1, nullptr, false},
});

const std::vector<FurnitureRule> kHallway = with_fittings({
    {"cabinet", P::wall, 0.6f, 1, 1, nullptr, false},
    {"bench", P::wall, 0.25f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.5f, 1, 1, nullptr, false},
    {"basket", P::wall, 0.3f, 1, 1, nullptr, false},
    {"bowl|vase|box|candle", P::on_surface, 0.8f, 1, 2, "cabinet", false},
    {"shoe", P::wall, 0.7f, 1, 2, nullptr, true},
    {"shoe", P::beside, 1.0f, 1, 1, "shoe", true},
    {"picture", P::hang, 0.8f, 2, 5, nullptr, false},
    {"mirror", P::hang, 0.3f, 1, 1, nullptr, false},
    {"clock", P::hang, 0.3f, 1, 1, nullptr, false},
    {"clothes hanger rod", P::hang, 0.2f, 1, 1, nullptr, false},
});

const std::vector<FurnitureRule> kLaundryRoom = with_fittings({
    {"washing machine", P::wall, 1.0f, 1, 1, nullptr, false},
    {"sink", P::wall, 0.5f, 1, 1, nullptr, false},
    {"cabinet", P::wall, 0.6f, 1, 1, nullptr, false},
    {"basket", P::wall, 0.9f, 1, 2, nullptr, false},
    {"trashcan", P::wall, 0.3f, 1, 1, nullptr, false},
    {"bottle", P::on_surface, 0.7f, 1, 3, "cabinet|washing machine", false},
    {"box", P::on_surface, 0.4f, 1, 1, "cabinet", false},
    {"towel", P::on_surface, 0.5f, 1, 2, "washing machine|cabinet", false},
    {"towel", P::hang, 0.5f, 1, 2, nullptr, false},
    {"clothes hanger rod", P::hang, 0.5f, 1, 1, nullptr, false},
});

// a stairwell holds its flights of stairs (house_stairs), nothing else
const std::vector<FurnitureRule> kStairs = {};

}  // namespace

const std::vector<FurnitureRule>& furniture_rules(RoomType type) {
  switch (type) {
    case RoomType::living_room: return kLivingRoom;
    case RoomType::kitchen: return kKitchen;
    case RoomType::bedroom: return kBedroom;
    case RoomType::bathroom: return kBathroom;
    case RoomType::dining_room: return kDiningRoom;
    case RoomType::office: return kOffice;
    case RoomType::hallway: return kHallway;
    case RoomType::laundry_room: return kLaundryRoom;
    case RoomType::stairs: return kStairs;
  }
  return kHallway;
}

}  // namespace stegnav::scene
