# What the planner is doing (planner_node: /planner/state, on every change and at 2 Hz).
uint8 MODE_IDLE=0
uint8 MODE_FOLLOWING=1     # following a collision-free path
uint8 MODE_APPROACHING=2   # driving to the object chosen for a push
uint8 MODE_PUSHING=3       # pushing an object slowly, supervised by the motor current
uint8 MODE_BACKING_OFF=4   # a push was aborted, reversing away from the object
uint8 MODE_REPLANNING=5
uint8 MODE_SUCCEEDED=6
uint8 MODE_FAILED=7

std_msgs/Header header
uint8 mode
string mode_name                    # lower-case name of mode, for rviz and logs
bool has_goal
geometry_msgs/PoseStamped goal      # the active goal (valid when has_goal)
int32 pushed_object_id              # id of the object being approached/pushed, -1 when none
string last_failure                 # reason of the last failure, empty when none
