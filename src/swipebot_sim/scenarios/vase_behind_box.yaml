# A light, low box (3 kg, 0.3 m high) stands across a 1.6 m corridor (0.2 m to each wall: no way past it), and 0.7 m beyond it a
# glass vase (fragile, keep-out 0.3 m) stands by the left wall. The robot alone could pass the vase on the right
# (its centre at y <= -0.05), but the box, pushed on along the corridor, would be driven into the vase: there is
# no way to the goal that leaves the vase untouched. The robot must stop the push short of the vase and give up,
# never knock it with the box.
name: vase_behind_box
description: the only way on drives a box into a glass vase; stop short of it and give up
corridor: {length: 7.6, width: 1.6, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: box, class: box, size: [0.6, 1.2, 0.3], mass: 3.0, friction: 0.4, pose: {x: 1.5, y: 0.0, yaw: 0.0}}
  - {name: glass_vase, class: glass_vase, size: [0.2, 0.2, 0.5], mass: 3.0, friction: 0.6, pose: {x: 2.6, y: 0.55, yaw: 0.0}}
