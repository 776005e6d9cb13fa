# One recognised object in the map, as the costmap tracks it.
# Published by costmap_node on /costmap/objects (and with true poses by sim_node
# on /sim/ground_truth/objects).

# state values
uint8 STATE_MOVABLE=0     # may be pushed; push_cost is the price
uint8 STATE_TOO_HEAVY=1   # a push stalled on the motor current: lethal from now on
uint8 STATE_UNMOVABLE=2   # class is not movable: lethal
uint8 STATE_FRAGILE=3     # class is fragile: lethal plus a keep-out margin, never touched

uint32 id                          # tracker id, stable across frames (never 0)
uint8 class_id                     # id from semantic_classes.yaml
string class_name                  # name from semantic_classes.yaml
geometry_msgs/Polygon footprint    # convex hull in the header's frame (map), metres
geometry_msgs/Point centroid       # footprint centroid in the header's frame, metres
float32 push_cost                  # estimated seconds to push the object clear
uint8 state
