// The description reader on GOAT-Bench's real descriptions (every lang_desc
// of the two shared val_unseen files, read in place) and on our template.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/vlm/description_facts.hpp"
#include "support/run_command.hpp"

namespace stegnav::vlm {
namespace {

const std::set<std::string> kColours = {"white", "black", "red", "green", "blue", "yellow", "brown", "grey", "gray"};

std::string relations_text(const DescriptionFacts& f) {
  std::ostringstream out;
  for (const DescriptionRelation& r : f.relations) {
    out << "[" << to_string(r.kind);
    for (const std::string& o : r.objects) out << " " << o;
    out << "]";
  }
  return out.str();
}

}  // namespace

TEST_CASE("description facts: our template's colour, room, support and neighbours", "[vlm]") {
  const DescriptionFacts f =
      read_description("the red chair in the bedroom, on the rug, next to the bed and the kitchen counter", kColours);
  CHECK(f.colour == "red");
  CHECK(f.room == "bedroom");
  CHECK(f.support == "rug");
  CHECK(f.next_to == std::vector<std::string>{"bed", "kitchen_counter"});
  const DescriptionFacts g = read_description(
      "the white refrigerator in the kitchen, standing on the floor, next to the cabinet and another refrigerator",
      kColours, "refrigerator");
  CHECK(g.colour == "white");
  CHECK(g.room == "kitchen");
  CHECK(g.support.empty());  // the floor is no support
  CHECK(g.next_to == std::vector<std::string>{"cabinet", "refrigerator"});
  CHECK(read_description("the chair", kColours).empty());
}

TEST_CASE("description facts: GOAT-Bench's free sentences", "[vlm]") {
  // verbatim from TEEsavR23oF.json.gz
  const DescriptionFacts picture = read_description(
      "picture located to the right of the cabinet, with a curtain above it and a flower below it.", kColours, "picture");
  INFO(relations_text(picture));
  REQUIRE(picture.relations.size() == 3);
  CHECK(picture.relations[0] == DescriptionRelation{RelationKind::right_of, {"cabinet"}});
  // "a curtain above it": the picture is below the curtain
  CHECK(picture.relations[1] == DescriptionRelation{RelationKind::below, {"curtain"}});
  CHECK(picture.relations[2] == DescriptionRelation{RelationKind::above, {"flower"}});
  CHECK(picture.next_to == std::vector<std::string>{"cabinet", "curtain", "flower"});

  const DescriptionFacts mirror = read_description(
      "mirror in the bathroom. the mirror is located near the bathroom cabinet and the bath sink. look for it close "
      "to the soap bottle and the tap.",
      kColours, "mirror");
  INFO(relations_text(mirror));
  CHECK(mirror.room == "bathroom");
  CHECK(mirror.next_to == std::vector<std::string>{"bathroom_cabinet", "bath_sink", "soap_bottle", "tap"});

  const DescriptionFacts nightstand = read_description(
      "nightstand with a teddy bear on it. the nightstand is located to the right of the table lamp and below the "
      "bed. the pillow is on the left side of the nightstand, and the plush toy is on the right side of the "
      "nightstand.",
      kColours, "nightstand");
  INFO(relations_text(nightstand));
  CHECK(nightstand.relations.front() == DescriptionRelation{RelationKind::below, {"teddy_bear"}});
  CHECK(std::find(nightstand.relations.begin(), nightstand.relations.end(),
                  DescriptionRelation{RelationKind::right_of, {"table_lamp"}}) != nightstand.relations.end());
  CHECK(std::find(nightstand.relations.begin(), nightstand.relations.end(),
                  DescriptionRelation{RelationKind::below, {"bed"}}) != nightstand.relations.end());
  // "the pillow is on the left side of the nightstand": the nightstand is right of the pillow
  CHECK(std::find(nightstand.relations.begin(), nightstand.relations.end(),
                  DescriptionRelation{RelationKind::right_of, {"pillow"}}) != nightstand.relations.end());

  const DescriptionFacts pillow = read_description("white pillow near the clothes and iron board.", kColours, "pillow");
  CHECK(pillow.colour == "white");
  CHECK(pillow.next_to == std::vector<std::string>{"clothes", "iron_board"});
  // "kitchen cabinet" is a thing, not the kitchen
  const DescriptionFacts microwave =
      read_description("the microwave located in the kitchen cabinet. it is made of stainless steel.", kColours, "microwave");
  CHECK(microwave.room.empty());
  CHECK(microwave.support == "kitchen_cabinet");
}

TEST_CASE("description facts: every real val_unseen description names its target and most state a relation",
          "[vlm]") {
  const std::string split = test::source_dir() + "/../shared/reference/goat_bench/val_unseen/content";
  if (!std::filesystem::is_directory(split)) {
    WARN("GOAT-Bench reference files absent (" << split << "): test skipped");
    return;
  }
  int descriptions = 0, named = 0, related = 0, with_room = 0;
  std::ostringstream parsed;
  for (const char* scene : {"TEEsavR23oF", "DYehNKdT76V"}) {
    const test::CommandResult unzipped = test::run_command("gzip -dc " + test::shell_quote(split + "/" + scene + ".json.gz"));
    REQUIRE(unzipped.exit_code == 0);
    const nlohmann::json file = nlohmann::json::parse(unzipped.stdout_text);
    for (const auto& [key, instances] : file.at("goals").items()) {
      for (const nlohmann::json& instance : instances) {
        if (!instance.contains("lang_desc")) continue;
        const std::string text = instance.at("lang_desc").get<std::string>();
        const std::string category = instance.at("object_category").get<std::string>();
        const DescriptionFacts facts = read_description(text, kColours, category);
        ++descriptions;
        named += names_category(text, category);
        related += !facts.relations.empty();
        with_room += !facts.room.empty();
        parsed << category << ": " << text << "\n  -> room '" << facts.room << "', support '" << facts.support
               << "', " << relations_text(facts) << "\n";
      }
    }
  }
  // the targets: the category found in >= 95 %, a relation in >= 80 %
  // (measured: 12 of 12 and 12 of 12); a room type in 4 (the others say "the
  // room", "an empty room", or name a thing of a room: "the kitchen cabinet")
  INFO(parsed.str());
  INFO(descriptions << " descriptions: category " << named << ", a relation " << related << ", a room " << with_room);
  CHECK(descriptions == 12);
  CHECK(named >= 0.95 * descriptions);
  CHECK(related >= 0.8 * descriptions);
  CHECK(with_room >= 4);
}

}  // namespace stegnav::vlm
