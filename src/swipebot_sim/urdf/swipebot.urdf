<?xml version="1.0"?>
<!-- SwipeBot: circular differential-drive robot (radius 0.25 m, about 20 kg) for the simulator and
     rviz's RobotModel. base_link lies on the floor under the centre of the robot (REP-105: x forward,
     z up). The body is a lower deck, a central column and an upper deck: the Hokuyo LIDAR sits in the
     slot between the decks (z = 0.22 m) so its 270° fan clears the robot's own column. The RealSense
     D435 colour camera sits on a mast at the front, pitched 30° down. Wheels: radius 0.08 m, track
     0.32 m; the casters clear the floor by 2 mm, so the robot's weight rests on the driven wheels (the
     traction exceeds the motor torque limit: a push against a heavy object stalls the motors). The
     wheels' collision spheres end 1 cm inside the body's 0.25 m radius: whatever the robot brushes
     touches the low-friction body, never a spinning high-friction wheel, which climbs it and tips the
     robot (at the former 0.40 m track they stuck out 3 cm: grazing a wall at 6-20° tipped the robot
     4-10°, and the corridor runs tipped it up to 35°). -->
<robot name="swipebot">
  <material name="body_grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <material name="deck_white"><color rgba="0.9 0.9 0.88 1"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="sensor_black"><color rgba="0.15 0.15 0.17 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.14"/>
      <mass value="17.5"/>
      <inertia ixx="0.40" ixy="0" ixz="0" iyy="0.40" iyz="0" izz="0.55"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10"/>
      <geometry><cylinder radius="0.25" length="0.14"/></geometry>
      <material name="body_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.22"/>
      <geometry><cylinder radius="0.08" length="0.10"/></geometry>
      <material name="body_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.295"/>
      <geometry><cylinder radius="0.25" length="0.05"/></geometry>
      <material name="deck_white"/>
    </visual>
    <visual>
      <origin xyz="0.20 0 0.41"/>
      <geometry><box size="0.03 0.03 0.18"/></geometry>
      <material name="sensor_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10"/>
      <geometry><cylinder radius="0.25" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.22"/>
      <geometry><cylinder radius="0.08" length="0.10"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.295"/>
      <geometry><cylinder radius="0.25" length="0.05"/></geometry>
    </collision>
  </link>

  <link name="left_wheel_link">
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0026"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel_link"/>
    <origin xyz="0 0.16 0.08" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="right_wheel_link">
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0026"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel_link"/>
    <origin xyz="0 -0.16 0.08" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="front_caster_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.00004" ixy="0" ixz="0" iyy="0.00004" iyz="0" izz="0.00004"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="front_caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="front_caster_link"/>
    <origin xyz="0.18 0 0.032"/>
  </joint>

  <link name="rear_caster_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.00004" ixy="0" ixz="0" iyy="0.00004" iyz="0" izz="0.00004"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="rear_caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="rear_caster_link"/>
    <origin xyz="-0.18 0 0.032"/>
  </joint>

  <!-- Hokuyo UTM-30LX: scan plane = the laser frame's x-y plane. -->
  <link name="laser">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.025" length="0.05"/></geometry>
      <material name="sensor_black"/>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.17 0 0.22"/>
  </joint>

  <!-- RealSense D435 body: x forward, pitched 30° down (rpy pitch = +30° turns x towards -z). -->
  <link name="camera_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/>
    </inertial>
    <visual>
      <origin xyz="-0.0125 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
      <material name="sensor_black"/>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="0.22 0 0.50" rpy="0 0.5235988 0"/>
  </joint>

  <!-- REP-103 optical frame: z forward, x right, y down. -->
  <link name="camera_color_optical_frame">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001"/>
    </inertial>
  </link>
  <joint name="camera_color_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_color_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
</robot>
