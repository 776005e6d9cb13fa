// The generated C++ messages exist, carry their constants and survive a
// serialisation round trip (what every node relies on).
#include <gtest/gtest.h>

#include <ros/serialization.h>

#include <swipebot_msgs/NavigationState.h>
#include <swipebot_msgs/ObjectFeedback.h>
#include <swipebot_msgs/SemanticObjectArray.h>
#include <swipebot_msgs/SetObjectState.h>
#include <swipebot_msgs/WheelCurrents.h>

namespace ser = ros::serialization;

template <typename M>
M roundTrip(const M& in)
{
  const uint32_t size = ser::serializationLength(in);
  boost::shared_array<uint8_t> buffer(new uint8_t[size]);
  ser::OStream out_stream(buffer.get(), size);
  ser::serialize(out_stream, in);
  M out;
  ser::IStream in_stream(buffer.get(), size);
  ser::deserialize(in_stream, out);
  return out;
}

TEST(Messages, SemanticObjectArrayRoundTrip)
{
  swipebot_msgs::SemanticObjectArray array;
  array.header.frame_id = "map";
  swipebot_msgs::SemanticObject obj;
  obj.id = 3;
  obj.class_id = 1;
  obj.class_name = "box";
  obj.push_cost = 4.0f;
  obj.state = swipebot_msgs::SemanticObject::STATE_TOO_HEAVY;
  geometry_msgs::Point32 p;
  p.x = 1.0f;
  p.y = 2.0f;
  obj.footprint.points.push_back(p);
  array.objects.push_back(obj);

  const auto back = roundTrip(array);
  ASSERT_EQ(back.objects.size(), 1u);
  EXPECT_EQ(back.header.frame_id, "map");
  EXPECT_EQ(back.objects[0].id, 3u);
  EXPECT_EQ(back.objects[0].class_name, "box");
  EXPECT_FLOAT_EQ(back.objects[0].push_cost, 4.0f);
  EXPECT_EQ(back.objects[0].state, swipebot_msgs::SemanticObject::STATE_TOO_HEAVY);
  EXPECT_FLOAT_EQ(back.objects[0].footprint.points[0].y, 2.0f);
}

TEST(Messages, Constants)
{
  EXPECT_EQ(swipebot_msgs::SemanticObject::STATE_MOVABLE, 0);
  EXPECT_EQ(swipebot_msgs::SemanticObject::STATE_FRAGILE, 3);
  EXPECT_EQ(swipebot_msgs::NavigationState::MODE_PUSHING, 3);
  EXPECT_EQ(swipebot_msgs::NavigationState::MODE_FAILED, 7);
}

TEST(Messages, WheelCurrentsAndServiceTypes)
{
  swipebot_msgs::WheelCurrents currents;
  currents.left = 1.5f;
  currents.right = 9.0f;
  currents.limit = 8.0f;
  const auto back = roundTrip(currents);
  EXPECT_FLOAT_EQ(back.right, 9.0f);
  EXPECT_FLOAT_EQ(back.limit, 8.0f);

  swipebot_msgs::SetObjectState srv;
  srv.request.object_id = 7;
  EXPECT_EQ(roundTrip(srv.request).object_id, 7u);
  EXPECT_STREQ(ros::service_traits::datatype<swipebot_msgs::SetObjectState>(), "swipebot_msgs/SetObjectState");

  swipebot_msgs::ObjectFeedback feedback;
  feedback.reason = "too heavy";
  EXPECT_EQ(roundTrip(feedback).reason, "too heavy");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
