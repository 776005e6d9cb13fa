<launch>
  <!-- planner_node with its documented parameters; override any key with <param> or rosparam. -->
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="swipebot_planner" type="planner_node" name="planner_node" output="screen">
    <rosparam command="load" file="$(find swipebot_planner)/config/planner_node.yaml"/>
  </node>
</launch>
