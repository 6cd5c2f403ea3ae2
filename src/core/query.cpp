#include "stegnav/core/query.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav {

std::string_view to_string(QueryModality modality) {
  switch (modality) {
    case QueryModality::object: return "object";
    case QueryModality::description: return "description";
    case QueryModality::image: return "image";
  }
  return "object";
}

QueryModality parse_query_modality(std::string_view name) {
  if (name == "object") return QueryModality::object;
  if (name == "description" || name == "language") return QueryModality::description;
  if (name == "image") return QueryModality::image;
  throw Error(cat("unknown query modality '", name, "' (object, description or image)"));
}

std::string Query::question() const {
  switch (modality) {
    case QueryModality::object: return cat("Can you find the ", category, "?");
    case QueryModality::description:
      return cat("Can you find the ", category, " exactly described as: \"", description, "\"?");
    case QueryModality::image: return cat("Can you find the ", category, " shown in the reference image?");
  }
  return cat("Can you find the ", category, "?");
}

}  // namespace stegnav
