# A glass vase (fragile, keep-out 0.3 m) stands in the corridor left of centre. The robot passes it on
# the right: free band y in [-0.85, -0.35] for the robot's centre (vase radius 0.1 + keep-out 0.3 +
# robot radius 0.25 = 0.65 m from the vase's centre); on the left there is no room. Never touch it.
name: vase_block
description: a glass vase in the corridor; pass around it, never touch it
corridor: {length: 7.6, width: 2.2, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: glass_vase, class: glass_vase, size: [0.2, 0.2, 0.5], mass: 3.0, friction: 0.6, pose: {x: 2.5, y: 0.3, yaw: 0.0}}
