<!--
  The SwipeBot stack for roslaunch users: the same nodes and parameter files as
  `rosrun swipebot_bringup bringup`, which additionally sends the scenario's goal,
  records the run and judges it. Here the goal comes from rviz ("2D Nav Goal" on
  /move_base_simple/goal) or any move_base action client.

    roslaunch swipebot_bringup swipebot.launch scenario:=paper_1 perception:=oracle rviz:=true
-->
<launch>
  <arg name="scenario" default="paper_1" doc="shipped scenario name, YAML path or random:SEED"/>
  <arg name="perception" default="oracle" doc="oracle (simulator labels) or network (the shipped CNN)"/>
  <arg name="seed" default="0"/>
  <arg name="gui" default="false" doc="pybullet's own window"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0" doc="1 = wall clock, 0 = as fast as possible"/>
  <arg name="camera_width" default="320"/>
  <arg name="camera_height" default="240"/>
  <arg name="allow_push" default="true" doc="false = the lethal baseline (classic navigation)"/>

  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find swipebot_sim)/urdf/swipebot.urdf"/>

  <node pkg="swipebot_sim" type="sim_node" name="sim_node" output="screen" required="true">
    <rosparam command="load" file="$(find swipebot_sim)/config/sim_node.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="gui" value="$(arg gui)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="camera/width" value="$(arg camera_width)"/>
    <param name="camera/height" value="$(arg camera_height)"/>
  </node>

  <node pkg="swipebot_segmentation" type="segmentation_node" name="segmentation_node" output="screen" respawn="true">
    <rosparam command="load" file="$(find swipebot_segmentation)/config/segmentation_node.yaml"/>
    <param name="perception" value="$(arg perception)"/>
  </node>

  <node pkg="swipebot_costmap_layers" type="costmap_node" name="costmap_node" output="screen" required="true">
    <rosparam command="load" file="$(find swipebot_costmap_layers)/config/costmap_node.yaml"/>
  </node>

  <node pkg="swipebot_planner" type="planner_node" name="planner_node" output="screen" required="true">
    <rosparam command="load" file="$(find swipebot_planner)/config/planner_node.yaml"/>
    <param name="allow_push" value="$(arg allow_push)"/>
  </node>

  <group if="$(arg rviz)">
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find swipebot_bringup)/rviz/swipebot.rviz"/>
  </group>
</launch>
