# costmap_node parameters (private, ~name). Every key is documented here once; the core mirrors
# them in CostmapParams / CloudPipelineParams / TrackerParams (semantic_costmap.h,
# cloud_pipeline.h, object_tracker.h) with the same defaults and validate()s them at start-up:
# a bad value stops the node with the reason. Frames and topics: docs/architecture.md.

map_frame: map                    # frame of every grid, footprint and centroid
robot_frame: base_link            # the robot; its footprint (robot_radius) is never an obstacle
cloud_topic: segmentation/points  # sensor_msgs/PointCloud2 x y z label [confidence], any frame
scan_topic: scan                  # sensor_msgs/LaserScan
update_rate: 5.0                  # Hz: layers updated and /costmap/* published at this rate
transform_timeout: 0.2            # s to wait for tf at a message's stamp before dropping it (throttled warning)
# semantic_classes: <path>        # default: swipebot_msgs/config/semantic_classes.yaml

# Grid in the map frame (bringup sets these per scenario).
size_x: 20.0          # m along map x
size_y: 20.0          # m along map y
resolution: 0.05      # m per cell
origin_x: -5.0        # m, map x of the grid's corner (cell 0, 0)
origin_y: -10.0       # m, map y of the grid's corner
robot_radius: 0.25    # m: inscribed radius (253 within it of lethal cells) and the robot's own footprint
raytrace_range: 8.0   # m: LIDAR rays clear cells (and prove object cells free) at most this far
obstacle_range: 8.0   # m: LIDAR hits farther than this are not marked
scan_min_obstacle_height: 0.05  # m, map z (costmap_2d's min/max_obstacle_height, for the LIDAR): a falling ray
scan_max_obstacle_height: 2.0   #   that hits lower met the floor, a rising one that hits higher passed over every
                                #   obstacle; neither marks nor clears. A tipped robot (wedged onto an object,
                                #   random:198) tips its laser: without this, its floor hits fill the map with
                                #   lethal fans. The tilt comes from tf (odom -> base_link carries roll and pitch)
max_pending_scans: 40  # scans buffered between two updates (oldest dropped)

cloud:
  min_obstacle_height: 0.04  # m, map z: lower points are floor (background ones prove their cell free)
  max_obstacle_height: 2.0   # m, map z: higher points (ceiling) are dropped
  max_range: 6.0             # m from the camera: farther points are dropped (depth noise)
  min_fragile_range: 0.4     # m from the camera: nearer fragile-class points are dropped (a close-up of the object being
                             #   lined up behind or pushed is where the labels are least reliable: a phantom "vase" is a
                             #   keep-out in front of the robot; a real one was seen from farther and stays tracked)
  min_confidence: 0.7        # object points with a lower label confidence (softmax probability) are dropped: at 0.5
                             #   the shipped CNN's unsure pixels made phantoms (paper_2 seed 0: a piece of the barrel
                             #   as a movable object, 12 ids for 3 objects); the oracle's confidence is 1.0
  voxel_leaf: 0.04           # m, per-class voxel size (downsampling before SOR)
  sor_mean_k: 8              # Statistical Outlier Removal neighbours (0 = off)
  sor_stddev: 1.0            # SOR threshold, standard deviations of the mean neighbour distance
  cluster_tolerance: 0.07    # m, Euclidean clustering distance: objects closer than this merge (scenarios leave gaps of 0.08 m; > 1.5 voxel_leaf)
  min_cluster_voxels: 4      # smaller clusters are noise
  min_footprint_depth: 0.3   # m: the camera sees near faces only; shallower footprints are extended away from it to this depth (0 = off)

tracker:
  match_distance: 0.5           # m: a cluster within this of a tracked object's camera-hull centroid (same class) keeps
                                #    its id; a cluster overlapping the object's camera hull keeps it at any distance.
                                #    The footprint becomes the new view + the old extent not proven free
  clear_fraction: 0.5           # an unseen object is forgotten once this fraction of its interior cells is proven free,
  trim_min_area: 0.01           #    unless its camera hull's cells not proven free still cover this much (m^2): it
                                #    shrinks to them (the camera's hull of a far object is stretched along its rays by
                                #    depth noise, random:162: a glass vase forgotten for 26 s while it stood there; the
                                #    footprint's LIDAR growth does not count, random:66). 0 = forgotten
  # The camera sees a close object only in part; the LIDAR sees its whole near face. The hits of a
  # scan segment (one surface) lying on an object join its footprint, recomputed every scan; a hit
  # nearer to another object's camera hull is never taken.
  lidar_attach: 0.04            # m: a segment with lidar_attach_hits hits this close to the camera hull
  lidar_attach_hits: 3          #    is a surface of the object (a neighbour 0.08 m away is not)
  lidar_growth: 0.25            # m: its hits up to this far from the camera hull join the footprint (0 = off)
  lidar_segment_gap: 0.08       # m: consecutive hits closer than this are one surface
  # A food trolley is an open frame: the camera sees its trays (in part, close up), the LIDAR its
  # thin legs. A segment no camera hull explains, no longer than lidar_post_size, is a post and joins
  # the nearest camera hull up to lidar_post_reach away (a vase, a box face, a wall end are wider).
  lidar_post_size: 0.05         # m
  lidar_post_reach: 0.5         # m (0 = off)
  # Objects do not interpenetrate: a cluster with fewer than part_ratio of the voxels of the
  # clusters of one other class within part_gap of it, and its centroid inside their joint hull,
  # is a mislabelled part of that object (a network calls a patch of a box "vase") and joins it
  # (part_ratio 0 = off). A real object beside another lies outside its hull.
  part_ratio: 0.34
  part_gap: 0.07                # m
  # Track confirmation: a cluster no tracked object takes is a candidate (invisible to the layers and
  # the planner) until a cluster of its class has been seen there in confirm_frames frames, each within
  # confirm_window of the one before. A network's mislabel of one or two frames (a patch of wall or
  # floor called "box") then never becomes an object, nor replaces a tracked one of another class
  # (1 = an object at first sight).
  confirm_frames: 3
  confirm_window: 1.0           # s

# Layers, in update order (costmap_2d's plugins list); each reads ~<name>/<key>.
plugins:
  - {name: static_layer, type: "swipebot_costmap_layers::StaticLayer"}
  - {name: unmovable_layer, type: "swipebot_costmap_layers::UnmovableLayer"}
  - {name: movable_layer, type: "swipebot_costmap_layers::MovableLayer"}
  - {name: action_cost_layer, type: "swipebot_costmap_layers::ActionCostLayer"}
  - {name: background_layer, type: "swipebot_costmap_layers::BackgroundLayer"}
  - {name: inflation_layer, type: "swipebot_costmap_layers::InflationLayer"}

static_layer:             # published on /costmap/static
  enabled: true
  use_lidar: true         # mark LIDAR hits (lethal unless explained by a tracked object), clear by ray tracing
  explain_margin: 0.1     # m: hits within this of a tracked object's footprint are that object, not lethal
  static_map: ""          # optional map_server YAML (+ PGM): occupied cells lethal
  track_unknown: false    # true: the static map's unknown cells are 255 (unknown) instead of free
  track_unknown_space: true  # cells no sensor has looked at (no LIDAR ray, no floor seen by the camera, never under
                          # the robot) are 255 (unknown, -1 when published), not free: beyond walls, in shadows

unmovable_layer:          # published on /costmap/unmovable; fragile margin = keep_out_m of the class
  enabled: true

movable_layer:            # published on /costmap/movable
  enabled: true
  cost_base: 60.0         # cost of a movable object's cells = cost_base + cost_per_second * push_cost_s,
  cost_per_second: 8.0    #   clamped to [1, 252]: never inscribed or lethal

action_cost_layer:        # published on /costmap/action_cost (min(98, round(2 x seconds)); too heavy 100)
  enabled: true

background_layer:         # published on /costmap/background: 100 where the camera saw the background class standing
  enabled: true           #   (walls, oil barrels: label 0, no object to push). Writes nothing into the master grid;
                          #   the planner's look recovery reads it (what the camera saw as background is no look's aim)

inflation_layer:
  enabled: true
  inflation_radius: 0.6             # m: lethal cells inflated out to this distance
  cost_scaling_factor: 10.0         # 1/m: 252 * exp(-factor * (d - robot_radius)) beyond the inscribed radius
  inflate_movable: true             # movable objects inflated by their own cost (never 253/254)
  inflate_unknown: false            # false (costmap_2d's default): unknown cells take only inscribed costs, so
                                    #   a wall's inflation does not make the unseen space behind it known
  movable_inflation_radius: 0.6     # m
  movable_cost_scaling_factor: 10.0 # 1/m
