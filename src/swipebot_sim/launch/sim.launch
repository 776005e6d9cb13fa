<launch>
  <!-- The simulator alone: sim_node on sim time, plus robot_state_publisher for the wheel TFs (rviz). -->
  <arg name="scenario" default="paper_1"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="width" default="640"/>
  <arg name="height" default="480"/>
  <arg name="gui" default="false"/>
  <arg name="camera_workers" default="2"/>
  <arg name="robot_state_publisher" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find swipebot_sim)/urdf/swipebot.urdf"/>
  <node pkg="swipebot_sim" type="sim_node" name="sim_node" output="screen" args="$(eval '--gui' if arg('gui') else '')" required="true">
    <rosparam command="load" file="$(find swipebot_sim)/config/sim_node.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="camera/width" value="$(arg width)"/>
    <param name="camera/height" value="$(arg height)"/>
    <param name="camera_workers" value="$(arg camera_workers)"/>
  </node>
  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
