#pragma once
// Reading Java .properties files (Sweet Home 3D's catalog format), following
// java.util.Properties:
//  - one `key=value` a line; the key ends at the first unescaped '=', ':' or
//    white space; white space around the separator is dropped; a line with a
//    key alone has the value "";
//  - lines whose first non-blank character is '#' or '!' are comments;
//  - a line ending in an odd number of backslashes continues on the next
//    line, whose leading white space is dropped;
//  - escapes: \uXXXX, \t \n \r \f, and \c = c for any other c (\: \= \\ \#).
// Text is UTF-8 when it is valid UTF-8, ISO-8859-1 otherwise (as Java 9's
// resource bundles read it); keys and values come out as UTF-8.
// Stricter than Java: a malformed \uXXXX escape, an empty key, and a key
// given twice are stegnav::Errors naming the file and line ("f.properties:12: ...").
#include <map>
#include <string>

namespace stegnav::scene {

class Properties {
 public:
  // Parses `text`; `source` names it in errors (a file path).
  static Properties parse(const std::string& text, const std::string& source);
  // Reads and parses a file; throws naming the file when it cannot be read.
  static Properties read_file(const std::string& path);

  // The value of `key`, or nullptr when absent.
  const std::string* find(const std::string& key) const;
  // The value of `key`, or `fallback` when absent.
  std::string get(const std::string& key, const std::string& fallback = "") const;
  // "file:line" of the line where `key` starts (the file alone when absent),
  // for messages about a value.
  std::string where(const std::string& key) const;
  size_t size() const { return entries_.size(); }
  const std::string& source() const { return source_; }

 private:
  struct Entry {
    std::string value;
    int line = 0;  // 1-based line where the key starts
  };
  std::string source_;
  std::map<std::string, Entry> entries_;
};

}  // namespace stegnav::scene
