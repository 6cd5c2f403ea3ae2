#include <catch2/catch.hpp>

#include "offline_prompts.hpp"
#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using namespace stegnav::vlm::offline_test;

namespace {

bool verify(const std::string& question, const std::vector<std::pair<std::string, RgbImage>>& observations,
            const RgbImage* reference = nullptr) {
  Fill fill;
  fill.fields["<QUESTION>"] = question;
  if (reference != nullptr) fill.images["<REFERENCE_IMAGE>"] = *reference;
  fill.lists["<TERMINAL_OBSERVATIONS>"] = observations;
  OfflineReasoner reasoner(test_config());
  return parse_yes_no(reasoner.complete(fill_prompt("verification", PromptKind::stop_verification, fill)).text);
}

std::vector<std::pair<std::string, RgbImage>> one(const std::string& caption, const RgbImage& view) {
  return {{"Observation 1 (step 11, view 0): detector sees table 0.70 at 2.10 m", solid(32, kBlue)},
          {"Observation 2 (step 12, view 4): " + caption, view}};
}

}  // namespace

TEST_CASE("verification says Yes when the target is seen close by", "[vlm][offline]") {
  const RgbImage view = solid(32, kRed);
  CHECK(verify("Can you find the chair?", one("detector sees chair 0.91 at 0.82 m, table 0.64 at 1.90 m", view)));
  CHECK_FALSE(verify("Can you find the chair?", one("detector sees chair 0.91 at 2.40 m", view)));
  CHECK_FALSE(verify("Can you find the chair?", one("detector sees sofa 0.91 at 0.80 m", view)));
  CHECK_FALSE(verify("Can you find the chair?", one("detector sees chair 0.10 at 0.80 m", view)));
  CHECK_FALSE(verify("Can you find the chair?", one("detector sees nothing", view)));
}

TEST_CASE("verification of an instance query checks the view", "[vlm][offline]") {
  const RgbImage reference = solid(32, kRed);
  const std::string question = "Can you find the chair shown in the reference image?";
  const std::string caption = "detector sees chair 0.91 at 0.82 m";
  CHECK(verify(question, one(caption, solid(32, kRed)), &reference));
  CHECK_FALSE(verify(question, one(caption, solid(32, kGreen)), &reference));
  const std::string described = "Can you find the chair exactly described as: \"the red chair in the bedroom\"?";
  CHECK(verify(described, one(caption, square_image(32, kWhite, kRed))));
  CHECK_FALSE(verify(described, one(caption, square_image(32, kWhite, kBlue))));
}

TEST_CASE("verification of a description checks the neighbours it names", "[vlm][offline]") {
  const std::string described =
      "Can you find the chair exactly described as: \"the red chair in the office, next to the desk\"?";
  const RgbImage red = square_image(32, kWhite, kRed);
  // the desk is in view in another terminal observation: Yes
  CHECK(verify(described, {{"Observation 1 (step 11, view 0): detector sees desk 0.70 at 2.10 m", red},
                           {"Observation 2 (step 12, view 4): detector sees chair 0.91 at 0.82 m", red}}));
  // a red chair with no desk anywhere around it: another instance
  CHECK_FALSE(verify(described, {{"Observation 1 (step 11, view 0): detector sees table 0.70 at 2.10 m", red},
                                 {"Observation 2 (step 12, view 4): detector sees chair 0.91 at 0.82 m", red}}));
}

TEST_CASE("identity compares the two goals' evidence", "[vlm][offline]") {
  const auto same = [](const std::string& old_query, const std::string& new_query, const RgbImage* old_image,
                       const RgbImage* new_image) {
    Fill fill;
    fill.fields["<OLD_QUERY>"] = old_query;
    fill.fields["<NEW_QUERY>"] = new_query;
    if (old_image != nullptr) fill.images["<OLD_REFERENCE_IMAGE>"] = *old_image;
    if (new_image != nullptr) fill.images["<NEW_REFERENCE_IMAGE>"] = *new_image;
    OfflineReasoner reasoner(test_config());
    return parse_yes_no(reasoner.complete(fill_prompt("identity", PromptKind::identity_verification, fill)).text);
  };
  const RgbImage red = solid(48, kRed);
  const RgbImage blue = solid(48, kBlue);
  const std::string image_query = "Can you find the chair shown in the reference image?";
  CHECK(same(image_query, image_query, &red, &red));
  CHECK_FALSE(same(image_query, image_query, &red, &blue));
  // the category alone is no evidence
  CHECK_FALSE(same("Can you find the chair?", "Can you find the chair?", nullptr, nullptr));
  const std::string a = "Can you find the chair exactly described as: \"the red chair in the bedroom\"?";
  const std::string b = "Can you find the chair exactly described as: \"the blue chair in the bedroom\"?";
  CHECK(same(a, a, nullptr, nullptr));
  CHECK_FALSE(same(a, b, nullptr, nullptr));
  CHECK(same(a, image_query, nullptr, &red));
  CHECK_FALSE(same(a, image_query, nullptr, &blue));
  CHECK_FALSE(same(a, "Can you find the sofa shown in the reference image?", nullptr, &red));
}
