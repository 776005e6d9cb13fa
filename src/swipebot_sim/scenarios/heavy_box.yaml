# The cheapest-looking box (small, in the middle, on the straight way to the goal) is loaded with
# 90 kg: a push stalls the motors at their current limit. The other way is the larger but light box
# at the right wall (4 kg); the oil barrel on the left is unknown (lethal) and the gap beside it is
# too narrow. Gaps between the blockers and to the wall are 0.08-0.1 m: too narrow for the robot
# (0.5 m), wide enough that a pushed box slides out without jamming.
name: heavy_box
description: the small box is loaded (push stalls); push the larger light box instead
corridor: {length: 7.6, width: 2.6, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: box_heavy, class: box, size: [0.4, 0.6, 0.4], mass: 90.0, friction: 0.5, pose: {x: 2.5, y: 0.0, yaw: 0.0}}
  - {name: box_light, class: box, size: [0.6, 0.8, 0.5], mass: 4.0, friction: 0.4, pose: {x: 2.5, y: -0.8, yaw: 0.0}}
  - {name: oil_barrel, class: oil_barrel, size: [0.6, 0.6, 0.88], mass: 200.0, friction: 0.6, pose: {x: 2.5, y: 0.68, yaw: 0.0}}
