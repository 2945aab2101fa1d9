// A scene's text is JSON or it is refused, with the line and the column: protobuf's own parser
// lets a trailing comma through. Folders, missing and empty files are refused by what they are,
// and no message carries the raw bytes of a control character to the terminal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"

namespace meniscus {
namespace {

using test_support::error_text;

// A valid scene's text, which the cases below break in one place each.
const std::string kValid = R"({
  "name": "strict",
  "grains": {"count": 60, "diameter_m": 0.0005, "density_kg_m3": 1050},
  "run": {"strain": 0.1}
})";

std::string parse_error(const std::string& json) {
  return error_text([&] { (void)scene::parse_scene_json(json, "scene.json"); });
}

TEST(StrictParsing, TheValidSceneParses) {
  EXPECT_EQ(scene::parse_scene_json(kValid).grains().count(), 60u);
}

struct NotJson {
  std::string label;
  std::string text;
  std::string where;  // "line L, column C" of the error
};

TEST(StrictParsing, NonJsonIsRefusedWithLineAndColumn) {
  const std::vector<NotJson> cases = {
      {"trailing comma in an object", "{\n  \"run\": {\"strain\": 0.1},\n}", "line 3, column 1"},
      {"trailing comma inside a block", "{\"run\": {\"strain\": 0.1,}}", "line 1, column 24"},
      {"trailing comma in an array",
       "{\"effects\": {\"gravity\": {\"acceleration_m_s2\": [0, -9.81, 0,]}}}",
       "line 1, column 60"},
      {"comment", "// a scene\n{}", "line 1, column 1"},
      {"single quotes", "{'name': 'x'}", "line 1, column 2"},
      {"unquoted key", "{name: \"x\"}", "line 1, column 3"},
      {"NaN literal", "{\"run\": {\"strain\": NaN}}", "line 1, column 20"},
      {"leading zero", "{\"run\": {\"strain\": 01}}", "line 1, column 21"},
      {"truncated", "{\"run\": {\"strain\": 0.1}", "line 1, column 24"},
      {"two documents", "{} {}", "line 1, column 4"},
      {"empty file", "", "line 1, column 1"},
      {"only blanks", "  \n ", "line 2, column 2"},
      {"tab inside a string", "{\"name\": \"a\tb\"}", "line 1, column 12"},
      {"not UTF-8", "{\"name\": \"\xff\"}", "line 1, column 11"},
  };
  for (const NotJson& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string error = parse_error(c.text);
    EXPECT_NE(error.find("scene.json: not valid JSON: parse error at " + c.where),
              std::string::npos)
        << error;
    EXPECT_EQ(error.find("[json.exception"), std::string::npos) << error;
  }
}

// protobuf keeps the last of two equal keys without a word: which strain did the user mean?
TEST(StrictParsing, ARepeatedKeyIsRefusedByItsPath) {
  EXPECT_EQ(parse_error(R"({"run": {"strain": 1, "seed": 2, "strain": 3}})"),
            "scene.json: not valid JSON: the key \"run.strain\" appears twice");
  EXPECT_EQ(parse_error(R"({"name": "a", "name": "b"})"),
            "scene.json: not valid JSON: the key \"name\" appears twice");
  // Equal keys in different objects are different keys.
  EXPECT_EQ(parse_error(R"({"grains": {"count": 60}, "run": {"strain": 1, "seed": 1}})"), "");
  EXPECT_EQ(
      parse_error(
          R"({"effects": {"gravity": {"acceleration_m_s2": [{"a": 1}, {"a": 2, "a": 3}]}}})"),
      "scene.json: not valid JSON: the key \"effects.gravity.acceleration_m_s2.a\" appears twice");
}

// Windows editors start UTF-8 files with a byte order mark; it is not part of the scene.
TEST(StrictParsing, AByteOrderMarkIsSkipped) {
  EXPECT_EQ(scene::parse_scene_json("\xEF\xBB\xBF" + kValid).grains().count(), 60u);
}

// Valid JSON that protobuf's JSON mapping reads as a number: accepted, as the mapping says.
TEST(StrictParsing, AQuotedNumberIsANumber) {
  EXPECT_EQ(
      scene::parse_scene_json(R"({"grains": {"diameter_m": "0.0005"}})").grains().diameter_m(),
      0.0005);
}

TEST(StrictParsing, NumberOverflowIsRefused) {
  EXPECT_EQ(parse_error("{\"run\": {\n  \"strain\": 1e400}}"),
            "scene.json: not valid JSON: number overflow parsing '1e400' at line 2, column 17");
}

TEST(StrictParsing, JsonThatIsNoSceneNamesWhatIsWrong) {
  EXPECT_NE(parse_error("[1, 2]").find("not a valid scene"), std::string::npos);
  EXPECT_NE(parse_error(R"({"colour": "red"})").find("colour"), std::string::npos);
  EXPECT_NE(parse_error(R"({"grains": {"count": "many"}})").find("count"), std::string::npos);
}

// An escape sequence in a field name would otherwise reach the terminal through protobuf's
// "Cannot find field" message.
TEST(StrictParsing, ControlCharactersInMessagesAreEscaped) {
  const std::string error = parse_error(R"({"\u001b[31mred": 1})");
  EXPECT_EQ(error.find('\x1b'), std::string::npos) << error;
  EXPECT_NE(error.find("\\x1b[31mred"), std::string::npos) << error;
}

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("meniscus-scene-files-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string load_error(const std::filesystem::path& path) {
    return error_text([&] { (void)scene::load_scene_file(path.string()); });
  }
  std::filesystem::path dir_;
};

TEST_F(SceneFiles, ADirectoryIsRefusedAsOne) {
  EXPECT_EQ(load_error(dir_), dir_.string() + ": is a directory, not a scene file");
}

TEST_F(SceneFiles, AMissingFileCannotBeOpened) {
  EXPECT_EQ(load_error(dir_ / "none.json"),
            (dir_ / "none.json").string() + ": cannot open the scene file");
}

TEST_F(SceneFiles, AnEmptyFileIsNotJson) {
  std::ofstream(dir_ / "empty.json").close();
  EXPECT_NE(load_error(dir_ / "empty.json").find("not valid JSON: parse error at line 1, column 1"),
            std::string::npos);
}

TEST_F(SceneFiles, AFileWithATrailingCommaNamesItselfLineAndColumn) {
  std::ofstream(dir_ / "comma.json") << "{\n  \"name\": \"x\",\n  \"run\": {\"strain\": 1},\n}\n";
  EXPECT_EQ(load_error(dir_ / "comma.json"),
            (dir_ / "comma.json").string() +
                ": not valid JSON: parse error at line 4, column 1: syntax error while parsing "
                "object key - unexpected '}'; expected string literal");
}

}  // namespace
}  // namespace meniscus
