# A light box stands on the goal, 4.5 m ahead: the goal is inside its footprint. The camera, pitched
# down at the floor ahead, sees no farther than about 2.7 m, so at the start only the LIDAR has the
# box: lethal cells, the goal "in an obstacle". The planner drives nearer to look at it (the look
# recovery); classified, the box is pushed off the goal, and the goal is reached.
name: box_on_goal
description: a light box stands on the goal, beyond the camera's view at the start; look at it, push it off
corridor: {length: 7.6, width: 2.2, x_start: -1.0}
robot_start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 4.5, y: 0.0, yaw: 0.0}
objects:
  - {name: box_goal, class: box, size: [0.5, 0.5, 0.4], mass: 5.0, friction: 0.4, pose: {x: 4.6, y: 0.05, yaw: 0.3}}
