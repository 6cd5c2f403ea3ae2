#pragma once
// Building the built-in primitive furniture: a variant table per category
// and a builder that composes boxes, cylinders and ellipsoids with named part
// materials. Every builder fills exactly the variant's size: x in
// [-w/2, w/2], y in [0, h], z in [-d/2, d/2], front facing +z.
#include <map>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/shapes.hpp"

namespace stegnav::scene {

// Base colours of the built-in furniture (display values in [0, 1]).
namespace colors {
const Vec3f kWhite(0.90f, 0.90f, 0.88f);
const Vec3f kBlack(0.06f, 0.06f, 0.07f);
const Vec3f kGrey(0.50f, 0.50f, 0.52f);
const Vec3f kDarkGrey(0.30f, 0.30f, 0.32f);
const Vec3f kSteel(0.62f, 0.63f, 0.65f);
const Vec3f kGlass(0.62f, 0.66f, 0.68f);
const Vec3f kWood(0.45f, 0.28f, 0.15f);
const Vec3f kDarkWood(0.28f, 0.17f, 0.09f);
const Vec3f kLightWood(0.68f, 0.50f, 0.30f);
const Vec3f kBeige(0.86f, 0.78f, 0.62f);
const Vec3f kRed(0.70f, 0.10f, 0.10f);
const Vec3f kOrange(0.90f, 0.50f, 0.15f);
const Vec3f kYellow(0.90f, 0.80f, 0.20f);
const Vec3f kGreen(0.22f, 0.50f, 0.20f);
const Vec3f kBlue(0.15f, 0.30f, 0.65f);
const Vec3f kPurple(0.45f, 0.20f, 0.55f);
const Vec3f kPink(0.90f, 0.55f, 0.65f);
const Vec3f kTerracotta(0.60f, 0.30f, 0.17f);
}  // namespace colors

// One variant of a category: its look and size.
struct PrimitiveVariant {
  std::string suffix;      // id = category + "_" + suffix, e.g. "wood_brown"
  std::string name;        // display name, e.g. "Wooden chair"
  int shape = 0;           // which form the category's builder makes (0, 1, 2)
  Vec3f size_m;            // width x, height y, depth z (in metres)
  std::string color_name;  // dominant colour name (color_palette())
  Vec3f main_color;        // the colour of the largest parts
  Vec3f trim_color;        // the colour of legs, handles, frames
  float elevation_m = 0.0f;  // height above the floor where it is placed (wall items)
  float seat_height_m = 0.0f;  // seat or mattress top where pillows lie (sofas, beds); 0 = none
  std::vector<float> shelf_heights_m = {};  // tops of the inner shelf boards (open cases), lowest first
};

// Composes a model from parts; a part's name is its material's name.
class PartBuilder {
 public:
  explicit PartBuilder(const PrimitiveVariant& variant);

  const PrimitiveVariant& variant() const { return variant_; }
  float hx() const { return 0.5f * variant_.size_m.x(); }  // half width (in metres)
  float h() const { return variant_.size_m.y(); }          // height (in metres)
  float hz() const { return 0.5f * variant_.size_m.z(); }  // half depth (in metres)
  const Vec3f& main() const { return variant_.main_color; }
  const Vec3f& trim() const { return variant_.trim_color; }

  void box(const std::string& part, const Vec3f& color, const Vec3f& min_m, const Vec3f& max_m);
  // A vertical cylinder standing on base_center_m.
  void cylinder(const std::string& part, const Vec3f& color, const Vec3f& base_center_m, float radius_m,
                float height_m);
  void frustum(const std::string& part, const Vec3f& color, const Vec3f& base_center_m, Axis axis,
               float bottom_radius_m, float top_radius_m, float length_m);
  void ellipsoid(const std::string& part, const Vec3f& color, const Vec3f& center_m, const Vec3f& radii_m);
  // Four legs of a given thickness in the corners of the footprint
  // [-x, x] x [-z, z], from the floor to top_m; round legs are cylinders.
  void corner_legs(const std::string& part, const Vec3f& color, float x_m, float z_m, float thickness_m,
                   float top_m, bool round);

  TriangleMesh take() { return std::move(mesh_); }

 private:
  std::uint32_t material(const std::string& part, const Vec3f& color);

  const PrimitiveVariant& variant_;
  TriangleMesh mesh_;
  std::map<std::string, std::uint32_t> materials_;
};

// Case furniture (cabinets, dressers, wardrobes, bookcases): a carcass on
// legs or a plinth, with rows x columns of fronts (drawers or doors, each
// with a handle), or open shelves when `shelves` > 0.
struct CaseStyle {
  int rows = 1;              // fronts stacked vertically
  int columns = 1;           // fronts side by side
  int shelves = 0;           // > 0: an open case with this many shelves, no fronts
  float leg_height_m = 0.0f;  // > 0: on four legs; 0: on a recessed plinth
  bool round_knobs = false;  // knobs instead of bar handles
  float top_thickness_m = 0.0f;  // > 0: a worktop of the trim colour overhanging the carcass
};
void build_case(const CaseStyle& style, PartBuilder* b);
// The tops of the bottom board and the inner shelves of an open case of
// `shelves` shelves and this height on a plinth (build_case's layout), lowest first.
std::vector<float> open_case_shelf_tops(int shelves, float height_m);

using PrimitiveBuildFn = void (*)(PartBuilder* b);

// A benchmark category with its variants and builder.
struct PrimitiveKind {
  std::string category;          // benchmark category (HM3D's raw name), e.g. "chair", "coffee table"
  std::string catalog_category;  // Sweet-Home-3D-style category, e.g. "Living room"
  PrimitiveBuildFn build;
  std::vector<PrimitiveVariant> variants;
};

std::vector<PrimitiveKind> seating_kinds();   // chair, armchair, sofa, stool, bench
std::vector<PrimitiveKind> bedroom_kinds();   // bed, nightstand, dresser, wardrobe, mirror
std::vector<PrimitiveKind> kitchen_kinds();   // refrigerator, microwave, stove, oven, kitchen counter, sink, washing machine
std::vector<PrimitiveKind> table_kinds();     // table, coffee table, desk
std::vector<PrimitiveKind> bathroom_kinds();  // toilet, bathtub, shower, towel
std::vector<PrimitiveKind> living_kinds();    // tv, bookshelf, cabinet, piano, lamp
std::vector<PrimitiveKind> decor_kinds();     // plant, vase, rug, clock, picture
std::vector<PrimitiveKind> tabletop_kinds();  // book, cup, bottle, bowl, candle, remote control
std::vector<PrimitiveKind> household_kinds();  // pillow, shoe, toy, box, basket, trashcan
std::vector<PrimitiveKind> appliance_kinds();  // coffee machine, toaster, kettle, dishwasher, island
std::vector<PrimitiveKind> fixture_kinds();   // shower dial, clothes hanger rod

}  // namespace stegnav::scene
