// Unit tests of the C++ semantic classes loader: the shipped file loads, and
// each kind of mistake is an error that names the offending key.
#include <gtest/gtest.h>

#include <string>

#include "swipebot_msgs/semantic_classes.h"

using swipebot_msgs::SemanticClasses;
using swipebot_msgs::SemanticClassesError;

namespace
{
const char* kValidClass = R"(
  - id: 0
    name: background
    movable: false
    fragile: false
    push_cost: {base_s: 0.0, per_m2_s: 0.0}
    color: "#000000"
)";

std::string withSecond(const std::string& second)
{
  return std::string("classes:") + kValidClass + second;
}

// Expects loading to fail with a message that contains `needle`.
void expectError(const std::string& yaml, const std::string& needle)
{
  try
  {
    SemanticClasses::loadString(yaml, "test.yaml");
    FAIL() << "no error; expected one containing: " << needle;
  }
  catch (const SemanticClassesError& e)
  {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message was: " << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << "message was: " << e.what();
  }
}
}  // namespace

TEST(SemanticClasses, ShippedFileLoads)
{
  const SemanticClasses classes = SemanticClasses::loadFile(SEMANTIC_CLASSES_YAML);
  ASSERT_EQ(classes.size(), 5u);
  const auto* box = classes.findByName("box");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->movable);
  EXPECT_FALSE(box->fragile);
  const auto* vase = classes.findByName("glass_vase");
  ASSERT_NE(vase, nullptr);
  EXPECT_TRUE(vase->fragile);
  EXPECT_FALSE(vase->movable);
  EXPECT_GT(vase->keep_out_m, 0.0);
  EXPECT_FALSE(vase->lidar_transparent);
  ASSERT_NE(classes.findByName("food_trolley"), nullptr);
  EXPECT_TRUE(classes.findByName("food_trolley")->lidar_transparent);
  EXPECT_GT(vase->max_size_m, 0.0);
  EXPECT_LT(vase->max_size_m, classes.findByName("food_trolley")->max_size_m);
  EXPECT_EQ(classes.findByName("background")->max_size_m, 0.0);
  EXPECT_EQ(classes.find(vase->id), vase);
  EXPECT_EQ(classes.find(200), nullptr);
  for (const char* name : { "background", "box", "trash_can", "food_trolley", "glass_vase" })
    EXPECT_NE(classes.findByName(name), nullptr) << name;
}

TEST(SemanticClasses, PushCostModel)
{
  const SemanticClasses classes = SemanticClasses::loadString(withSecond(R"(
  - id: 3
    name: crate
    movable: true
    fragile: false
    push_cost: {base_s: 2.0, per_m2_s: 10.0}
    color: "#ff8000"
)"),
                                                              "test.yaml");
  const auto* crate = classes.find(3);
  ASSERT_NE(crate, nullptr);
  EXPECT_DOUBLE_EQ(crate->push_cost.seconds(0.25), 4.5);
  EXPECT_DOUBLE_EQ(crate->push_cost.seconds(-1.0), 2.0);
  EXPECT_EQ(crate->color[0], 255);
  EXPECT_EQ(crate->color[1], 128);
  EXPECT_EQ(crate->color[2], 0);
  EXPECT_EQ(classes.classes().front().id, 0);  // ordered by id
}

TEST(SemanticClasses, DuplicateIdNamesKey)
{
  expectError(withSecond(R"(
  - id: 0
    name: box
    movable: true
    fragile: false
    push_cost: {base_s: 1, per_m2_s: 1}
    color: "#ffffff"
)"),
              "classes[1].id: duplicate id 0");
}

TEST(SemanticClasses, DuplicateNameNamesKey)
{
  expectError(withSecond(R"(
  - id: 1
    name: background
    movable: false
    fragile: false
    push_cost: {base_s: 1, per_m2_s: 1}
    color: "#ffffff"
)"),
              "classes[1].name: duplicate name");
}

TEST(SemanticClasses, MissingFieldNamesKey)
{
  expectError(withSecond(R"(
  - id: 1
    name: box
    fragile: false
    push_cost: {base_s: 1, per_m2_s: 1}
    color: "#ffffff"
)"),
              "classes[1].movable: missing required key");
  expectError(withSecond(R"(
  - id: 1
    name: box
    movable: true
    fragile: false
    push_cost: {base_s: 1}
    color: "#ffffff"
)"),
              "classes[1].push_cost.per_m2_s: missing required key");
}

TEST(SemanticClasses, BadColourNamesKey)
{
  for (const char* colour : { "red", "\"#12345\"", "\"#gggggg\"", "[1, 2, 3]" })
    expectError(withSecond(std::string(R"(
  - id: 1
    name: box
    movable: true
    fragile: false
    push_cost: {base_s: 1, per_m2_s: 1}
    color: )") + colour + "\n"),
                "classes[1].color: expected \"#rrggbb\"");
}

TEST(SemanticClasses, BadTypesAndValues)
{
  const std::string head = "\n  - id: 1\n    name: box\n    fragile: false\n    color: \"#ffffff\"\n";
  expectError(withSecond(head + "    movable: maybe\n    push_cost: {base_s: 1, per_m2_s: 1}\n"),
              "classes[1].movable: expected true or false");
  expectError(withSecond(head + "    movable: true\n    push_cost: {base_s: -1, per_m2_s: 1}\n"),
              "classes[1].push_cost.base_s: expected a number >= 0");
  expectError(withSecond(head + "    movable: true\n    push_cost: {base_s: 1, per_m2_s: 1}\n    colour: x\n"),
              "classes[1].colour: unknown key");
  expectError(withSecond(head + "    movable: true\n    push_cost: {base_s: 1, per_m2_s: 1}\n    max_size_m: -0.5\n"),
              "classes[1].max_size_m: expected a number >= 0");
  expectError(withSecond("\n  - id: 255\n    name: box\n    movable: true\n    fragile: false\n"
                         "    push_cost: {base_s: 1, per_m2_s: 1}\n    color: \"#ffffff\"\n"),
              "classes[1].id: expected an integer 0..254");
  expectError(withSecond("\n  - id: 1\n    name: vase\n    movable: true\n    fragile: true\n"
                         "    push_cost: {base_s: 1, per_m2_s: 1}\n    color: \"#ffffff\"\n"),
              "classes[1].fragile: a fragile class cannot be movable");
}

TEST(SemanticClasses, StructuralErrors)
{
  expectError("{}", "classes: missing required top-level key");
  expectError("classes: []", "classes: expected a non-empty list");
  expectError(
      "classes:\n  - id: 1\n    name: box\n    movable: true\n    fragile: false\n"
      "    push_cost: {base_s: 1, per_m2_s: 1}\n    color: \"#ffffff\"\n",
      "id 0 (background) is required");
  expectError("classes: [", "invalid YAML");
  EXPECT_THROW(SemanticClasses::loadFile("/nonexistent/semantic_classes.yaml"), SemanticClassesError);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
