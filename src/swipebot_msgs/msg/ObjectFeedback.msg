# What the robot learned about an object by acting on it (planner_node ->
# costmap_node on /costmap/object_feedback). The costmap applies the state:
# STATE_TOO_HEAVY makes the object lethal; STATE_MOVABLE withdraws that (the planner
# pushes it again another way when no path is left with it lethal).
std_msgs/Header header
uint32 object_id
uint8 state          # a SemanticObject STATE_* value
string reason        # human-readable, e.g. "current 9.8 A > 8.0 A for 0.6 s"
