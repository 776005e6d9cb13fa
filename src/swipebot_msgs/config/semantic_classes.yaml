# The semantic classes of SwipeBot: the single source of truth for the
# segmentation network's output ids, the simulator's ground-truth label image,
# the costmap's layers and rviz colours. Loaded (and validated) by
#   Python: swipebot_msgs.semantic_classes.load_semantic_classes(path)
#   C++:    swipebot_msgs::SemanticClasses::loadFile(path)
#
# Per class (all keys required unless marked optional):
#   id          int 0..254, unique; the label value in mono8 label images
#               (255 is reserved: "ignore" in training masks). id 0 is background.
#   name        lower_snake_case, unique
#   movable     bool: the robot may push objects of this class
#   fragile     bool: never touched (lethal + keep_out_m); cannot be movable
#   push_cost   the time in seconds to push one object of the class clear:
#                 seconds = base_s + per_m2_s * footprint_area_m2
#   keep_out_m  optional float >= 0, metres of extra lethal margin around the
#               object (default 0)
#   lidar_transparent  optional bool (default false): an open frame the LIDAR
#               sees through (a trolley's thin legs below its trays): rays that
#               cross an object of the class prove none of its cells free
#   max_size_m  optional float >= 0 (default 0: no limit): the longest extent
#               an object of the class can show, perception's blur included
#               (voxels, the footprint's minimum depth: a hull is seen up to a
#               quarter larger than the object; the sim's largest box is 1.13 m
#               across, trash can 0.5, food trolley 1.05, glass vase 0.25); the
#               costmap's tracker never grows an object from memory beyond it
#   color       "#rrggbb", rviz / overlay colour
classes:
  - id: 0
    name: background
    movable: false
    fragile: false
    push_cost: {base_s: 0.0, per_m2_s: 0.0}
    color: "#000000"
  - id: 1
    name: box
    movable: true
    fragile: false
    push_cost: {base_s: 2.0, per_m2_s: 12.0}
    max_size_m: 1.5
    color: "#d2a05a"
  - id: 2
    name: trash_can
    movable: true
    fragile: false
    push_cost: {base_s: 4.0, per_m2_s: 20.0}
    max_size_m: 0.8
    color: "#3c9c3c"
  - id: 3
    name: food_trolley
    movable: true
    fragile: false
    push_cost: {base_s: 6.0, per_m2_s: 10.0}
    lidar_transparent: true
    max_size_m: 1.4
    color: "#4682dc"
  - id: 4
    name: glass_vase
    movable: false
    fragile: true
    push_cost: {base_s: 0.0, per_m2_s: 0.0}
    keep_out_m: 0.3
    max_size_m: 0.45
    color: "#dc3cdc"
