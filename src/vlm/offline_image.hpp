#pragma once
// What the offline reasoner sees in an image (private to src/vlm): the
// perception stage's appearance feature (compared by cosine similarity) and
// a colour reading of the central region in the priors' colour vocabulary.
#include <map>
#include <string>
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/vlm/offline_priors.hpp"

namespace stegnav::vlm::offline {

using Feature = std::vector<float>;

// The appearance feature of the whole image (docs/perception.md).
Feature appearance(const RgbImage& image);
// Cosine similarity in [0, 1] (0 when either feature is all zero).
double similarity(const Feature& a, const Feature& b);

// A reference image searched for an object: the features of the whole image
// and of windows laid over it (perception::window_features), so that an
// object's crop is compared with the part of the reference that shows it,
// not with the whole scene around it (docs/vlm.md, "Offline reasoner").
struct ReferenceWindows {
  std::vector<Feature> windows;
};
ReferenceWindows reference_windows(const RgbImage& reference);
// The best similarity of the crop `view` to a window of the reference, in [0, 1].
double located_similarity(const ReferenceWindows& reference, const RgbImage& view);

// The colours of the central box (side centre_fraction of the image's),
// pixels named by the priors' HSV rules. When the most common name is also
// the border's (the background around an object) and another name holds at
// least a fifth of the centre, the border's name is dropped and the shares
// renormalised: the object is what differs from its surroundings.
struct ColourReading {
  std::map<std::string, double> share;  // colour name -> fraction of the counted pixels
  std::string dominant;                 // the name of largest share ("" for an empty image)

  double share_of(const std::string& name) const;
};
ColourReading read_colour(const RgbImage& image, const ReasonerPriors& priors, double centre_fraction);

// HSV of an 8-bit RGB pixel: hue in degrees [0, 360), saturation and value in [0, 1].
void rgb_to_hsv(const std::uint8_t* rgb, double* hue_deg, double* saturation, double* value);

}  // namespace stegnav::vlm::offline
