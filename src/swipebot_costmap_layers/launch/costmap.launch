<launch>
  <!-- costmap_node with its documented parameters (config/costmap_node.yaml); pass another file
       (e.g. a scenario's grid) with config:=<path>. -->
  <arg name="config" default="$(find swipebot_costmap_layers)/config/costmap_node.yaml"/>
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="swipebot_costmap_layers" type="costmap_node" name="costmap_node" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
