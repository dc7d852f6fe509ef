// The typed YAML reader shared by the native scene, its blob and superquadric kinds and the
// campaign file: one message style, every value at its own file:line:col.
#include "importers/native/yaml_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace zs {
namespace {

// The message of the SceneError that `read` throws, as "line:col: message" (or "<no error>").
template <typename F>
std::string Error(F read) {
    try {
        read();
    } catch (const SceneError &e) {
        return std::to_string(e.Loc().line) + ":" + std::to_string(e.Loc().column) + ": " +
               e.Message();
    }
    return "<no error>";
}

TEST(YamlReader, ValuesAreTypedAndLocated) {
    const std::string text = "a: 1.5\nb: '2'\nc: [1, 2, 3]\nd: true\ne: 0x10\nf: 7\n";
    const YAML::Node n = LoadYamlDocument(text, "t.yaml", "a test file");
    YamlReader rd("t.yaml", text);
    EXPECT_EQ(rd.Number(n["a"]), 1.5);
    EXPECT_EQ(Error([&] { rd.Number(n["b"]); }), "2:4: expected a number, got '2'");
    EXPECT_EQ(rd.Vector(n["c"]).z, 3);
    EXPECT_EQ(Error([&] { rd.Numbers(n["c"], 2); }), "3:4: expected 2 numbers, got 3");
    EXPECT_TRUE(rd.Bool(n["d"]));
    EXPECT_EQ(Error([&] { rd.Bool(n["a"]); }), "1:4: expected true or false, got '1.5'");
    EXPECT_EQ(Error([&] { rd.Number(n["e"]); }), "5:4: expected a number, got '0x10'");
    EXPECT_EQ(rd.IntIn(n["f"], "'f'", 1, 9), 7);
    EXPECT_EQ(Error([&] { rd.IntIn(n["f"], "'f'", 1, 5); }), "6:4: 'f' must be in 1..5, got 7");
    EXPECT_EQ(Error([&] { rd.NumberIn(n["a"], "'a'", 0, 1); }),
              "1:4: 'a' must be in 0..1, got 1.5");
    EXPECT_EQ(Error([&] { rd.Positive(n["a"], "radius"); }), "<no error>");
}

TEST(YamlReader, KeysAreCheckedAndEmptyValuesReportedAtTheirKey) {
    const std::string text = "radius:\ncentre: [0, 0, 0]\n";
    const YAML::Node n = LoadYamlDocument(text, "t.yaml", "a test file");
    YamlReader rd("t.yaml", text);
    EXPECT_EQ(Error([&] {
                  rd.CheckKeys(n, "'sphere'", {"radius", "center"});
              }),
              "2:1: unknown key 'centre' in 'sphere' (expected: radius, center)");
    // CheckKeys noted the empty value: its error is reported at its key, not at the next token.
    EXPECT_EQ(Error([&] { rd.Number(n["radius"]); }), "1:1: expected a number, got nothing");
}

TEST(YamlReader, OffsetsInsideAScalarAreColumnsInTheFile) {
    const std::string text = "f: \"x + y * z\"\ng: |\n  first\n  second line\n";
    const YAML::Node n = LoadYamlDocument(text, "t.yaml", "a test file");
    YamlReader rd("t.yaml", text);
    EXPECT_EQ(rd.OffsetLoc(n["f"], 4).ToString(), "t.yaml:1:9");  // the 'y' of "x + y * z"
    EXPECT_EQ(rd.OffsetLoc(n["g"], 6).ToString(), "t.yaml:4:3");  // the 's' of "second"
}

}  // namespace
}  // namespace zs
