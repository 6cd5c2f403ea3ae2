#include "furnish_rules.hpp"

namespace stegnav::scene {
namespace {

using P = Placement;

// Rules are applied in order, so partners come before what relates to them.
const std::vector<FurnitureRule> kLivingRoom = {
    {"sofa", P::wall, 1.0f, 1, 1, nullptr, false},
    {"cabinet|tv_stand", P::facing, 0.9f, 1, 1, "sofa", false},
    {"tv_monitor", P::on_surface, 0.95f, 1, 1, "cabinet|tv_stand", false},
    {"table|coffee_table", P::center, 0.8f, 1, 1, nullptr, false},
    {"armchair", P::wall, 0.6f, 1, 2, nullptr, true},
    {"plant", P::wall, 0.9f, 1, 2, nullptr, false},
    {"lamp", P::wall, 0.5f, 1, 1, nullptr, false},
    {"bookcase|bookshelf", P::wall, 0.5f, 1, 1, nullptr, false},
    {"piano", P::wall, 0.15f, 1, 1, nullptr, false},
    {"vase", P::on_surface, 0.5f, 1, 1, "table|coffee_table|cabinet", false},
    {"picture", P::hang, 0.9f, 1, 2, nullptr, false},
    {"clock", P::hang, 0.4f, 1, 1, nullptr, false},
    {"rug", P::rug, 0.4f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kKitchen = {
    {"refrigerator", P::wall, 1.0f, 1, 1, nullptr, false},
    {"counter|kitchen_counter|cabinet", P::wall, 1.0f, 1, 3, nullptr, true},
    {"stove|oven", P::wall, 0.9f, 1, 1, nullptr, false},
    {"sink", P::wall, 0.8f, 1, 1, nullptr, false},
    {"microwave", P::on_surface, 0.7f, 1, 1, "counter|kitchen_counter|cabinet", false},
    {"table|dining_table", P::center, 0.6f, 1, 1, nullptr, false},
    {"chair", P::around, 1.0f, 2, 4, "table|dining_table", true},
    {"vase", P::on_surface, 0.3f, 1, 1, "table|dining_table", false},
    {"plant", P::wall, 0.3f, 1, 1, nullptr, false},
    {"clock", P::hang, 0.5f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kBedroom = {
    {"bed", P::wall, 1.0f, 1, 1, nullptr, false},
    {"nightstand", P::beside, 0.85f, 1, 2, "bed", true},
    {"lamp", P::on_surface, 0.7f, 1, 2, "nightstand", true},
    {"dresser|chest_of_drawers", P::wall, 0.7f, 1, 1, nullptr, false},
    {"cabinet|wardrobe", P::wall, 0.5f, 1, 1, nullptr, false},
    {"tv_monitor", P::on_surface, 0.3f, 1, 1, "dresser|chest_of_drawers", false},
    {"chair|armchair", P::wall, 0.3f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.4f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.8f, 1, 2, nullptr, false},
    {"mirror", P::hang, 0.4f, 1, 1, nullptr, false},
    {"rug", P::rug, 0.3f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kBathroom = {
    {"toilet", P::wall, 1.0f, 1, 1, nullptr, false},
    {"sink", P::wall, 1.0f, 1, 1, nullptr, false},
    {"bathtub|shower", P::wall, 0.8f, 1, 1, nullptr, false},
    {"cabinet", P::wall, 0.3f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.2f, 1, 1, nullptr, false},
    {"mirror", P::hang, 0.9f, 1, 1, nullptr, false},
    {"towel", P::hang, 0.6f, 1, 2, nullptr, true},
};

const std::vector<FurnitureRule> kDiningRoom = {
    {"table|dining_table", P::center, 1.0f, 1, 1, nullptr, false},
    {"chair", P::around, 1.0f, 4, 6, "table|dining_table", true},
    {"cabinet|sideboard", P::wall, 0.6f, 1, 1, nullptr, false},
    {"vase", P::on_surface, 0.6f, 1, 1, "table|dining_table", false},
    {"plant", P::wall, 0.6f, 1, 2, nullptr, false},
    {"lamp", P::wall, 0.3f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.8f, 1, 2, nullptr, false},
    {"clock", P::hang, 0.3f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kOffice = {
    {"desk|table", P::wall, 1.0f, 1, 1, nullptr, false},
    {"chair", P::in_front, 1.0f, 1, 1, "desk|table", false},
    {"tv_monitor", P::on_surface, 0.8f, 1, 1, "desk|table", false},
    {"bookcase|bookshelf", P::wall, 0.9f, 1, 2, nullptr, true},
    {"lamp", P::on_surface, 0.4f, 1, 1, "desk|table", false},
    {"cabinet", P::wall, 0.4f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.5f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.5f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kHallway = {
    {"cabinet", P::wall, 0.5f, 1, 1, nullptr, false},
    {"plant", P::wall, 0.5f, 1, 1, nullptr, false},
    {"picture", P::hang, 0.6f, 1, 2, nullptr, false},
    {"mirror", P::hang, 0.3f, 1, 1, nullptr, false},
    {"clock", P::hang, 0.3f, 1, 1, nullptr, false},
};

const std::vector<FurnitureRule> kLaundryRoom = {
    {"washing_machine|washer", P::wall, 1.0f, 1, 1, nullptr, false},
    {"sink", P::wall, 0.5f, 1, 1, nullptr, false},
    {"cabinet", P::wall, 0.6f, 1, 1, nullptr, false},
    {"towel", P::hang, 0.4f, 1, 1, nullptr, false},
};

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
