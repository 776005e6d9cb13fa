# Paper scenario 1: the robot is boxed in by three light boxes (left, right, front) in a corridor;
# the wall behind it closes the box. The only way out is to push the front box (3 kg).
name: paper_1
description: robot trapped by three light boxes; push the one in front
corridor: {length: 7.6, width: 2.2, x_start: -0.6}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: box_left, class: box, size: [0.8, 0.5, 0.45], mass: 3.0, friction: 0.4, pose: {x: 0.0, y: 0.71, yaw: 0.0}}
  - {name: box_right, class: box, size: [0.8, 0.5, 0.45], mass: 3.0, friction: 0.4, pose: {x: 0.0, y: -0.71, yaw: 0.0}}
  - {name: box_front, class: box, size: [0.5, 0.7, 0.45], mass: 3.0, friction: 0.4, pose: {x: 0.76, y: 0.0, yaw: 0.0}}
