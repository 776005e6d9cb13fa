# No way through: wall to wall at x = 2.5 an oil barrel (250 kg, unknown), a loaded box (150 kg: a
# push stalls) and another oil barrel; the gaps are 0.03 m. The stack must report failure and stop.
name: impassable
description: barrels and a loaded box wall to wall; no way through
corridor: {length: 7.6, width: 2.2, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 5.5, y: 0.0, yaw: 0.0}
objects:
  - {name: barrel_left, class: oil_barrel, size: [0.6, 0.6, 0.88], mass: 250.0, friction: 0.6, pose: {x: 2.5, y: 0.78, yaw: 0.0}}
  - {name: box_loaded, class: box, size: [0.6, 0.9, 0.5], mass: 150.0, friction: 0.6, pose: {x: 2.5, y: 0.0, yaw: 0.0}}
  - {name: barrel_right, class: oil_barrel, size: [0.6, 0.6, 0.88], mass: 250.0, friction: 0.6, pose: {x: 2.5, y: -0.78, yaw: 0.0}}
