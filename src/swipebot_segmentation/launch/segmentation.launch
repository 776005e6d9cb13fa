<launch>
  <!-- segmentation_node with its documented defaults; perception:=oracle uses the simulator's ground truth. -->
  <arg name="perception" default="network"/>
  <arg name="model_path" default=""/>
  <node pkg="swipebot_segmentation" type="segmentation_node" name="segmentation_node" output="screen" required="false">
    <rosparam command="load" file="$(find swipebot_segmentation)/config/segmentation_node.yaml"/>
    <param name="perception" value="$(arg perception)"/>
    <param name="model_path" value="$(arg model_path)"/>
  </node>
</launch>
