# Paper scenario 2: three different blockers across the corridor at x = 2.5: a larger box (left,
# 8 kg), an oil barrel (middle: unknown, unclassified -> lethal) and a small light box (right, 3 kg).
# The gaps between them (<= 0.25 m) are narrower than the robot (0.5 m). The light box on the right
# is the cheapest way through.
name: paper_2
description: box, oil barrel and the lightest box (right) across the corridor
corridor: {length: 7.6, width: 2.2, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: box_left, class: box, size: [0.7, 0.7, 0.5], mass: 8.0, friction: 0.5, pose: {x: 2.5, y: 0.73, yaw: 0.0}}
  - {name: oil_barrel, class: oil_barrel, size: [0.6, 0.6, 0.88], mass: 200.0, friction: 0.6, pose: {x: 2.5, y: 0.05, yaw: 0.0}}
  - {name: box_right, class: box, size: [0.5, 0.6, 0.4], mass: 3.0, friction: 0.4, pose: {x: 2.5, y: -0.78, yaw: 0.0}}
