#include "stegnav/scene/properties_reader.hpp"

#include <catch2/catch.hpp>

#include <fstream>

#include "stegnav/core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/eval_runs.hpp"

namespace stegnav::scene {
namespace {

using test::write_text;

TEST_CASE("properties: keys, separators, comments and blank lines", "[catalog]") {
  const Properties p = Properties::parse(
      "# a comment\n"
      "! another comment\n"
      "\n"
      "   \t\n"
      "plain=value\n"
      "  spaced  =  padded value  \n"
      "colon:value with : colon\n"
      "blank value\n"
      "key_only\n"
      "empty=\n"
      "crlf=windows\r\n"
      "   # indented comment\n",
      "fixture.properties");
  CHECK(p.size() == 7);
  CHECK(p.get("plain") == "value");
  CHECK(p.get("spaced") == "padded value  ");  // trailing blanks are kept, as in Java
  CHECK(p.get("colon") == "value with : colon");
  CHECK(p.get("blank") == "value");
  CHECK(p.get("key_only", "x") == "");
  CHECK(p.get("empty", "x") == "");
  CHECK(p.get("crlf") == "windows");
  CHECK(p.find("missing") == nullptr);
  CHECK(p.get("missing", "fallback") == "fallback");
  CHECK(p.where("colon") == "fixture.properties:7");
  CHECK(p.where("missing") == "fixture.properties");
}

TEST_CASE("properties: escapes", "[catalog]") {
  const Properties p = Properties::parse(
      "euro=Bill 10\\u20ac\n"
      "a\\=b\\:c=escaped separators in the key\n"
      "value=x\\=y\\:z \\\\ back\\tslash\n"
      "key\\ with\\ spaces=ok\n"
      "hash=\\#not a comment\n",
      "escapes.properties");
  CHECK(p.get("euro") == "Bill 10\xE2\x82\xAC");  // UTF-8 of U+20AC
  CHECK(p.get("a=b:c") == "escaped separators in the key");
  CHECK(p.get("value") == "x=y:z \\ back\tslash");
  CHECK(p.get("key with spaces") == "ok");
  CHECK(p.get("hash") == "#not a comment");
}

TEST_CASE("properties: line continuations", "[catalog]") {
  const Properties p = Properties::parse(
      "long=first \\\n"
      "      second \\\n"
      "  # not a comment here\n"
      "after=1\n"
      "even=ends in a backslash\\\\\n"
      "next=2\n",
      "continued.properties");
  CHECK(p.get("long") == "first second # not a comment here");
  CHECK(p.get("after") == "1");
  CHECK(p.where("after") == "continued.properties:4");
  CHECK(p.get("even") == "ends in a backslash\\");
  CHECK(p.get("next") == "2");
}

TEST_CASE("properties: ISO-8859-1 text becomes UTF-8, UTF-8 stays", "[catalog]") {
  const Properties latin1 = Properties::parse("license=\xA9 eTeks\n", "latin1.properties");
  CHECK(latin1.get("license") == "\xC2\xA9 eTeks");
  const Properties utf8 = Properties::parse("license=\xC2\xA9 eTeks\n", "utf8.properties");
  CHECK(utf8.get("license") == "\xC2\xA9 eTeks");
}

TEST_CASE("properties: bad lines are errors naming file and line", "[catalog]") {
  CHECK_THROWS_WITH(Properties::parse("ok=1\nname#1=Bill \\u20x\n", "bad.properties"),
                    Catch::Contains("bad.properties:2: malformed \\uXXXX escape"));
  CHECK_THROWS_WITH(Properties::parse("a=1\n\nb=2\na=3\n", "dup.properties"),
                    Catch::Contains("dup.properties:4: key 'a' given twice (first on line 1)"));
  CHECK_THROWS_WITH(Properties::parse("x=1\n=no key\n", "empty.properties"),
                    Catch::Contains("empty.properties:2: empty key"));
  // the line of a continued entry is where it starts
  CHECK_THROWS_WITH(Properties::parse("a=1 \\\n  2\nb=\\u12\n", "cont.properties"),
                    Catch::Contains("cont.properties:3:"));
}

TEST_CASE("properties: read_file names the file", "[catalog]") {
  test::TempDir dir;
  const std::string path = dir.path("catalog.properties");
  write_text(path, "id=x\n# comment\nname#1=Chair\n");
  const Properties p = Properties::read_file(path);
  CHECK(p.source() == path);
  CHECK(p.get("name#1") == "Chair");
  CHECK(p.where("name#1") == path + ":3");
  CHECK_THROWS_WITH(Properties::read_file(dir.path("missing.properties")),
                    Catch::Contains("missing.properties: cannot open file"));
}

}  // namespace
}  // namespace stegnav::scene
