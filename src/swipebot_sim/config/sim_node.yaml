# sim_node parameters (private ~ namespace). Each key is documented once, here. The core mirrors
# them in swipebot_sim.world.WorldParams (+ RobotParams, LidarParams, CameraParams) and
# swipebot_sim.config.NodeParams, whose validate() refuses bad values with the key's name.
scenario: paper_1          # shipped scenario name, path to a YAML file, or "random:<seed>"
seed: 0                    # appearance and sensor-noise seed
real_time_factor: 1.0      # 1.0 = wall clock; 2.0 = twice as fast; 0 = as fast as possible
gui: false                 # pybullet GUI window (needs a display); also the --gui argument
camera_workers: 2          # processes rendering the camera in parallel with physics (0 = render in the main loop)
publish_labels: true       # publish /camera/ground_truth/labels (costs one LUT per frame, no extra render)
physics_rate_hz: 200.0     # physics steps per simulated second; /clock is published every step
odom_rate_hz: 50.0         # /odom, odom->base_link and map->odom TF, /joint_states, /wheel_currents, /sim/contacts
objects_rate_hz: 5.0       # /sim/ground_truth/objects
semantic_classes: ""       # path to semantic_classes.yaml; "" = swipebot_msgs' shipped file
robot:
  radius: 0.25             # m, body radius (the URDF's geometry)
  wheel_radius: 0.08       # m (URDF)
  wheel_separation: 0.32   # m, distance between the wheel contact points (the URDF's; checked at start)
  gear_ratio: 20.0         # motor turns per wheel turn
  torque_constant: 0.05    # N·m/A at the motor shaft
  no_load_current: 0.2     # A drawn at zero torque
  current_limit: 3.0       # A, the driver's limit; caps the wheel torque at (limit - no_load) * kt * gear = 2.8 N·m
  max_linear_vel: 0.6      # m/s, |cmd_vel.linear.x| is clipped here
  max_angular_vel: 1.5     # rad/s, |cmd_vel.angular.z| is clipped here
  max_linear_acc: 1.0      # m/s², ramp of the applied linear velocity
  max_angular_acc: 3.0     # rad/s², ramp of the applied angular velocity
  cmd_vel_timeout: 0.5     # s of sim time without /cmd_vel after which the robot is commanded to stop
  wheel_friction: 1.5      # Coulomb coefficient wheel-floor (floor 1.0; pybullet multiplies): traction ~290 N > 70 N push force
  body_friction: 0.4       # robot body against objects
  odom_noise: 0.0          # std of multiplicative noise on each wheel speed used by /odom (0 = exact)
lidar:
  fov_deg: 270.0           # Hokuyo UTM-30LX field of view, centred on the laser's x axis
  step_deg: 0.25           # angular step (1081 rays)
  range_min: 0.1           # m
  range_max: 30.0          # m; no return = +inf
  rate_hz: 20.0            # /scan
  noise_std: 0.0           # m, Gaussian range noise (0 = exact)
camera:
  width: 640               # px, colour, aligned depth and labels
  height: 480              # px
  fov_y_deg: 42.0          # vertical field of view (D435 colour: 42°)
  near: 0.01               # m, render near plane (closer surfaces are clipped: keep it below min_range)
  min_range: 0.17          # m: surfaces closer than this give depth 0 (no return), as a D435 at 640x480 (min Z ≈ 0.17 m)
  far: 10.0                # m; depth beyond is 0 (no return)
  rate_hz: 10.0            # colour, depth, labels and both camera_info topics
