#pragma once
// The paper's prompts, kept once each as a template file (configs/prompts/,
// format in docs/event_graph.md) and filled at run time into a VlmRequest.
#include <map>
#include <string>
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/vlm/message.hpp"

namespace stegnav::agent {

// One item of a list marker (<CANDIDATES>, <ORDERED_IMAGE_LIST>, ...): a text
// line and, when present, the image that follows it.
struct PromptListItem {
  std::string text;
  RgbImage image;  // empty = no image part
};

// What fills a template's markers.
struct PromptFields {
  std::map<std::string, std::string> text;                   // <NAME> -> text (may span lines)
  std::map<std::string, RgbImage> images;                    // image marker -> image (absent = dropped)
  std::map<std::string, std::vector<PromptListItem>> lists;  // list marker -> items
};

class PromptTemplate {
 public:
  // Reads and checks a template file; throws stegnav::Error naming the file
  // (missing, no [user] section, text before a section).
  static PromptTemplate load(const std::string& path, vlm::PromptKind kind);

  // The request: a system message (when the template has one) and the user
  // message. Throws stegnav::Error naming the template and the marker for a
  // text marker left unfilled.
  vlm::VlmRequest fill(const PromptFields& fields) const;

  vlm::PromptKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  // SHA-256 (hex) of the file's bytes, recorded with every result.
  const std::string& hash() const { return hash_; }

 private:
  std::string path_;
  std::string hash_;
  vlm::PromptKind kind_ = vlm::PromptKind::navigation;
  std::vector<std::string> system_lines_;
  std::vector<std::string> user_lines_;
};

// The five templates of a prompts folder: prefilter.txt, grounding.txt,
// navigation.txt, verification.txt, identity.txt.
struct PromptSet {
  PromptTemplate prefilter;
  PromptTemplate grounding;
  PromptTemplate navigation;
  PromptTemplate verification;
  PromptTemplate identity;

  static PromptSet load(const std::string& folder);
  // file name -> hash, for the run manifest
  std::map<std::string, std::string> hashes() const;
};

}  // namespace stegnav::agent
