// Readers of the list answers: prompt 1 (ranked ids) and prompt 2 (one
// relevance line per candidate).
#include <algorithm>

#include "stegnav/vlm/output_parsers.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm {
namespace {

using namespace detail;

// Drops one trailing ':' or ',' from a token ("3:" -> "3").
std::string without_separator(std::string token) {
  if (!token.empty() && (token.back() == ':' || token.back() == ',')) token.pop_back();
  return token;
}

// One "<id> <relevance> <description>" line; `number` counts from 1.
GroundingScore grounding_line(const std::string& line, size_t number) {
  const std::string where = cat("grounding reply: line ", number, " ", quote(line));
  std::string rest;
  // the description keeps its punctuation: only a list bullet goes
  std::string word = first_word(strip_bullet(line), &rest);
  if (lower(word) == "instance") word = first_word(rest, &rest);
  const std::optional<int> id = parse_id(without_separator(word));
  if (!id) throw ParseError(cat(where, ": does not start with a candidate id"));
  const std::optional<double> relevance = parse_number(without_separator(first_word(rest, &rest)));
  if (!relevance) throw ParseError(cat(where, ": no relevance number after the id"));
  if (*relevance < 0.0 || *relevance > 1.0) {
    throw ParseError(cat(where, ": relevance ", *relevance, " is outside [0, 1]"));
  }
  if (rest.empty()) throw ParseError(cat(where, ": no description"));
  return {*id, *relevance, rest};
}

// An id line of prompt 1: [Object] <id> [: description]; nullopt otherwise.
std::optional<int> ranked_id_line(const std::string& line) {
  std::string rest;
  std::string word = first_word(strip_decoration(line), &rest);
  if (lower(word) == "object") word = first_word(rest, &rest);
  // "12:" or "12:sofa": the id is what comes before the colon
  const size_t colon = word.find(':');
  const bool glued_colon = colon != std::string::npos;
  if (glued_colon) word.erase(colon);
  const std::optional<int> id = parse_id(word);
  if (!id) return std::nullopt;
  // after the id: nothing, or a ':' and an echoed description
  if (glued_colon || rest.empty() || rest[0] == ':') return id;
  return std::nullopt;
}

}  // namespace

std::vector<GroundingScore> parse_grounding_scores(std::string_view reply,
                                                   const std::set<int>& candidate_ids) {
  std::set<int> missing = candidate_ids;
  std::vector<GroundingScore> scores;
  const std::vector<std::string> lines = non_empty_lines(reply);
  // every line counts until each candidate has had its line
  for (size_t i = 0; i < lines.size() && !missing.empty(); ++i) {
    GroundingScore score = grounding_line(lines[i], i + 1);
    if (candidate_ids.count(score.id) == 0) {
      throw ParseError(cat("grounding reply: line ", i + 1, ": id ", score.id, " is not a candidate"));
    }
    if (missing.erase(score.id) == 0) {
      throw ParseError(cat("grounding reply: line ", i + 1, ": candidate ", score.id, " scored twice"));
    }
    scores.push_back(std::move(score));
  }
  if (!missing.empty()) {
    std::string ids;
    for (int id : missing) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    throw ParseError(cat("grounding reply: no line for candidate", missing.size() > 1 ? "s " : " ", ids));
  }
  return scores;
}

std::vector<int> parse_ranked_ids(std::string_view reply, const std::set<int>& valid_ids) {
  std::vector<int> ids;
  const std::vector<std::string> lines = non_empty_lines(reply);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::optional<int> id = ranked_id_line(lines[i]);
    if (!id && ids.empty()) {
      throw ParseError(cat("ranked-id reply: line 1 ", quote(lines[i]), " is not an object id"));
    }
    if (!id) break;  // trailing reasoning
    if (valid_ids.count(*id) == 0) {
      throw ParseError(cat("ranked-id reply: line ", i + 1, ": id ", *id, " was not in the input graph"));
    }
    if (std::find(ids.begin(), ids.end(), *id) != ids.end()) {
      throw ParseError(cat("ranked-id reply: line ", i + 1, ": id ", *id, " listed twice"));
    }
    ids.push_back(*id);
  }
  if (ids.empty()) throw ParseError("ranked-id reply: empty");
  return ids;
}

}  // namespace stegnav::vlm
