// Every layer loads through pluginlib by its name; the ROS ring's conversions (no master needed).
#include <gtest/gtest.h>

#include <pluginlib/class_loader.hpp>
#include <sensor_msgs/PointField.h>
#include <swipebot_msgs/SemanticObject.h>

#include "swipebot_costmap_layers/costmap_ros.h"
#include "swipebot_costmap_layers/layer.h"

using namespace swipebot_costmap_layers;

TEST(Plugins, EveryLayerLoadsByItsName)
{
  pluginlib::ClassLoader<Layer> loader("swipebot_costmap_layers", "swipebot_costmap_layers::Layer");
  const std::vector<std::string> names{
    "swipebot_costmap_layers::StaticLayer",     "swipebot_costmap_layers::MovableLayer",
    "swipebot_costmap_layers::UnmovableLayer",  "swipebot_costmap_layers::ActionCostLayer",
    "swipebot_costmap_layers::BackgroundLayer", "swipebot_costmap_layers::InflationLayer"
  };
  EXPECT_EQ(loader.getDeclaredClasses().size(), names.size());
  for (const std::string& name : names)
  {
    ASSERT_TRUE(loader.isClassAvailable(name)) << name;
    boost::shared_ptr<Layer> layer = loader.createInstance(name);
    ASSERT_TRUE(layer) << name;
    EXPECT_TRUE(layer->name().empty());
  }
  EXPECT_THROW(loader.createInstance("swipebot_costmap_layers::NoSuchLayer"), pluginlib::PluginlibException);
}

TEST(Conversions, StatesMatchTheMessage)
{
  EXPECT_EQ(kStateMovable, swipebot_msgs::SemanticObject::STATE_MOVABLE);
  EXPECT_EQ(kStateTooHeavy, swipebot_msgs::SemanticObject::STATE_TOO_HEAVY);
  EXPECT_EQ(kStateUnmovable, swipebot_msgs::SemanticObject::STATE_UNMOVABLE);
  EXPECT_EQ(kStateFragile, swipebot_msgs::SemanticObject::STATE_FRAGILE);
}

TEST(Conversions, OccupancyScalesFollowTheContract)
{
  CostmapGrid g(6, 1, 0.05, -5.0, -10.0);
  const std::uint8_t costs[6] = { 0, 1, 252, 253, 254, 255 };
  for (int i = 0; i < 6; ++i)
  {
    g.setCost(i, 0, costs[i]);
  }
  nav_msgs::OccupancyGrid msg;
  toOccupancyGrid(g, GridScale::kCost, "map", ros::Time(1.0), msg);
  const std::vector<std::int8_t> expected{ 0, 1, 98, 99, 100, -1 };
  EXPECT_EQ(msg.data, expected);
  EXPECT_EQ(msg.header.frame_id, "map");
  EXPECT_FLOAT_EQ(msg.info.resolution, 0.05f);
  EXPECT_DOUBLE_EQ(msg.info.origin.position.y, -10.0);

  CostmapGrid a(3, 1, 0.05, 0.0, 0.0);
  a.objectIds() = { 3, 4, 0 };
  a.pushCosts() = { 3.92f, 80.0f, 0.0f };
  toOccupancyGrid(a, GridScale::kPushSeconds, "map", ros::Time(1.0), msg);
  const std::vector<std::int8_t> seconds{ 8, 98, 0 };  // round(2 s), saturating at 98
  EXPECT_EQ(msg.data, seconds);
}

TEST(Conversions, CloudLayoutIsChecked)
{
  sensor_msgs::PointCloud2 msg;
  msg.height = 1;
  msg.width = 2;
  msg.point_step = 16;
  msg.data.resize(32);
  auto field = [](const std::string& name, std::uint32_t offset, std::uint8_t type)
  {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    return f;
  };
  msg.fields = { field("x", 0, sensor_msgs::PointField::FLOAT32), field("y", 4, sensor_msgs::PointField::FLOAT32),
                 field("z", 8, sensor_msgs::PointField::FLOAT32) };
  CloudView view;
  std::string error;
  EXPECT_FALSE(cloudViewFromMsg(msg, view, error));
  EXPECT_NE(error.find("label"), std::string::npos) << error;
  msg.fields.push_back(field("label", 12, sensor_msgs::PointField::UINT32));
  EXPECT_TRUE(cloudViewFromMsg(msg, view, error)) << error;
  EXPECT_EQ(view.num_points, 2u);
  msg.data.resize(20);
  EXPECT_FALSE(cloudViewFromMsg(msg, view, error));
  msg.data.resize(32);
  msg.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  EXPECT_FALSE(cloudViewFromMsg(msg, view, error));
}

TEST(Conversions, MarkersNameClassIdAndSeconds)
{
  const auto classes = swipebot_msgs::SemanticClasses::loadFile(SEMANTIC_CLASSES_YAML);
  TrackedObject o;
  o.id = 3;
  o.class_id = 1;
  o.class_name = "box";
  o.footprint = { { 0, 0 }, { 1, 0 }, { 1, 1 } };
  o.centroid = { 0.6, 0.3 };
  o.push_cost_s = 4.0;
  const auto markers = toMarkers({ o }, classes, "map", ros::Time(1.0));
  ASSERT_EQ(markers.markers.size(), 3u);
  EXPECT_EQ(markers.markers[1].points.size(), 4u);  // closed line strip
  EXPECT_NEAR(markers.markers[1].color.r, 0xd2 / 255.0, 1e-6);
  EXPECT_EQ(markers.markers[2].text, "box 3 \xC2\xB7 4.0 s");
  const auto arr = toObjectArray({ o }, "map", ros::Time(1.0));
  ASSERT_EQ(arr.objects.size(), 1u);
  EXPECT_EQ(arr.objects[0].footprint.points.size(), 3u);
  EXPECT_FLOAT_EQ(arr.objects[0].push_cost, 4.0f);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
