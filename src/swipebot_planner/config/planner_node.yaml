# planner_node parameters (private namespace ~). Every key is documented here once; the core structs
# (NodeParams, SearchGridParams, AStarParams, PurePursuitParams, SupervisorParams) hold the same defaults
# and validate() them: the node refuses to start with the reason when a value is invalid.

# --- node (NodeParams) ---
global_frame: map               # planning frame: costmap, goal, path, markers
robot_frame: base_link          # robot pose = tf global_frame -> robot_frame
# semantic_classes: <swipebot_msgs>/config/semantic_classes.yaml   # the fragile classes' keep_out_m (as the costmap's)
control_rate: 20.0              # Hz, control loop (pursuit, supervisor, cmd_vel)
replan_period: 1.0              # s between replans while following/approaching (pushing replans every cycle;
                                #   a costmap that cuts the current path triggers an immediate replan)
state_rate: 2.0                 # Hz, /planner/state heartbeat (also published on every mode change)
marker_rate: 10.0               # Hz, /planner/markers
costmap_timeout: 1.0            # s without /costmap/combined -> zero cmd_vel until it is back
odom_timeout: 1.0               # s without /odom -> zero cmd_vel
currents_timeout: 1.0           # s without /wheel_currents -> zero cmd_vel
goal_timeout: 300.0             # s per goal before it aborts with "timed out" (0 = never)
failure_patience: 1.0           # s a plan may keep failing (costmap catching up) before the goal aborts with the
                                #   failure's text ("goal in an obstacle", "no path", ...); "goal off the map" aborts at once
collision_check_distance: 0.6   # m of path ahead checked for lethal/unknown cells (the pushed object excepted)
shortcut_max_segment: 2.0       # m, longest straight segment of the cost-safe shortcutting (0 = unbounded)
plan_hysteresis: 0.1            # a replan keeps the route being followed while it is open and a fresh plan does not cost
                                #   this fraction less than what is left of it: two routes of nearly the same cost (round
                                #   an object or through it) do not swap with every costmap update (0 = always fresh)
align_push: true                # approach the object to push from behind (pre-push pose, A*), then push straight
                                #   through its centroid along the direction the plan crosses it (snapped to a face)
push_run_up: 0.5                # m of straight run-up on the push line before the object's zone (pre-push pose)
push_lateral_tolerance: 0.1     # m: the robot this close to the push line (and behind its start) pushes on along it;
                                #   farther off (the object slid or turned away) it lines up again
push_wall_clearance: 0.15       # m: the pre-push pose slides sideways (at most a quarter of the object's width) to keep
                                #   the robot's rim this far off lethal cells where it can (a box against the wall:
                                #   turning in behind it the robot scraped the wall); 0 = off
push_snap_angle: 0.5            # rad: a push direction this close to a footprint face's normal pushes square onto it
push_sweep_distance: 0.5        # m: among those faces the best aligned whose push moves the footprint this far without
                                #   covering another obstacle's lethal cell wins (the best aligned when every one jams)
push_jam_distance: 0.2          # m: a push that stalls (current or progress) after the object's centroid moved this far
                                #   since the push began is a jam (driven into something unseen), not a too-heavy object:
                                #   back off and push it another way (never within 45 degrees of a jammed direction)
push_max_jams: 2                # jams per object before its next stall counts as too heavy after all
push_max_jams_moved: 4          # the same for an object that moved push_jam_distance in a push of this goal: it is light
                                #   enough, so its stalls without moving are jams too (wedged: something unseen holds
                                #   it that way) until these run out; then it is reported too heavy after all
push_max_line_ups: 3            # back-offs (stuck, oscillating) on the way to one pre-push pose, its push direction
                                #   within 45 degrees, before that way in is given up like one dithered at for
                                #   oscillation_timeout (a jam, or too heavy once they ran out); a stall short of the
                                #   object counts, a push that moved it 0.2 m (push_jam_distance) counts afresh; 0 = off
push_redirect_distance: 1.0     # m: an object pushed this far in one push with the plan still through it is driven
                                #   ahead, not out of the way: when another face within 90 degrees pushes clear,
                                #   push it that way, like after a jam (0 = off; counts towards push_max_jams)
push_block_distance: 0.15       # m: a push that stalls before the object moved push_jam_distance, with an obstacle
                                #   (wall, lethal cell or another object) this close ahead of it in the robot's heading,
                                #   is a jam too: the obstacle held it, its weight is unknown (0 = off; counts towards
                                #   push_max_jams, after which a stall is too heavy)
push_heavy_retries: 1           # a stall proves an object too heavy only the way it was pushed: when the goal has no
                                #   path left with it lethal (or lies in an obstacle: its lethal zone beside the goal),
                                #   the verdict is withdrawn (the costmap hears STATE_MOVABLE) and it is pushed again
                                #   another way, this many times per object and goal (0 = never)
restarts: 0                     # the last recovery before a goal aborts for want of a path (after those retries and
                                #   the look; move_base's aggressive reset, for what the planner learned): when a
                                #   too-heavy verdict in force is in doubt -- its object moved under a push of this
                                #   goal (light: something held it), or its pre-push pose was never reached -- those
                                #   verdicts are withdrawn and the goal starts over from where the robot is, this
                                #   goal's jams, ways in given up, objects set aside and looks forgotten; verdicts on
                                #   objects that stalled the drive unmoved stay, as do the fragile stops. This many
                                #   times per goal. 0 = off, the default: at 2 (session 41, corridors 50-99) it fired in
                                #   5 runs and none of them reached the goal (the objects were jammed where they were)
push_fragile_clearance: 0.15    # m: a pushed object is never driven nearer than this to a fragile object's footprint,
                                #   nor to another object's that stands nearer than this to a fragile one:
push_fragile_lookahead: 0.2     #   m: while pushing, the object's footprint moved this far on in the robot's heading is
                                #   checked; nearer than the clearance (and nearer than now) stops the push at once and
                                #   backs off, and that way is avoided from now on; stopped that way again (no other face
                                #   left), the object is reported like a too-heavy one (0 = off)
push_goal_clearance: 0.3        # m: a push whose object, swept push_sweep_distance on in the robot's heading, would come
                                #   this near the goal point (and nearer than now) is pushed onto the goal: another face
                                #   is pushed instead, as after push_redirect_distance (side with room; carry on when
                                #   none has room, once per direction). The robot cannot stand where the object rests (0 = off)
push_outcome_distance: 3.0      # m: before a new push the object is swept this far along it, in steps of
push_outcome_step: 0.25         #   m: at each step (up to where it would run into an obstacle or another object) it
                                #   is blocked there and A* asked for a way past it to the goal. When no step opens one,
                                #   the other faces within 90 degrees are tried; when none does and the planner's cheapest
                                #   way round the object pushes nothing else, it is set aside (planned round, not
                                #   pushed), else pushed as planned. Pushed as far as its way opens, it is set aside too
                                #   (if the costmap then agrees) (0 = off)
push_outcome_seen_only: true    # the look-ahead counts only ways through space the costmap has seen (its unknown cells
                                #   blocked): a way round out through a wall the LIDAR never saw is none; while the goal
                                #   is unseen the push goes as planned and is looked at again at its next push
push_outcome_unveil: false      # true: the look-ahead also takes what tracked objects hide from the robot and the
                                #   goal's neighbourhood (goal_escape_radius) as free; measured on corridors 50-99:
                                #   36 of 50 against 38 of 50 without (session 16), so off
push_outcome_frontier: false    # while the goal is unseen, look ahead (what tracked objects hide counted as seen) to
                                #   where the plan leaves the seen space, past the object's zone, instead of pushing as
                                #   planned: a push that runs the object into the narrowing the plan takes opens no way
                                #   there, and another face's push that does is taken (neither sets it aside nor releases it)
push_outcome_frontier_min: 0.5  # m of plan past the object's zone that must be seen for that look-ahead
push_outcome_on_sight: true     # a push decided while the goal was unseen (pushed as planned) is looked ahead again,
                                #   from where the object is then, once the goal comes into view during it: another
                                #   face's push that opens a way is taken, or the object is set aside and gone round
push_outcome_recheck: 0.25      # m: a push released as planned (no push of the object opens a way, no way round) is
                                #   looked ahead again each time the object has been pushed this far on from where it
                                #   was last looked at, on the costmap as it is then: another face's push that opens a
                                #   way is taken, or the object is set aside and gone round (0 = off)
push_outcome_off_face_angle: 0.26  # rad: when no push onto a face opens a way, pushes off the faces are looked at too:
                                #   along the plan's crossing of the object, then from its centroid towards the goal,
                                #   each if more than this from every face tried (random:54: a box 32 degrees askew in
                                #   a wall's corner leaves it only along the corridor) (0 = off)
push_outcome_other_faces: true  # then pushes onto the faces not looked at yet, each whose pre-push pose is free: a short
                                #   push sideways, towards a wall, that opens the gap beside the object (random:62: a
                                #   box pushed 0.3 m towards the wall, push_solvable's witness; the faces tried before
                                #   all drove it on into the gap ahead)
push_outcome_other_faces_max_angle: 2.1  # rad: those at most this far from the plan's crossing (about 120 degrees;
                                #   in (pi/2, pi]): a face pushed farther back has its pre-push pose on the object's far
                                #   side (random:62: the plan crossed the box along the corridor, the face towards the
                                #   wall 114 degrees from it; the limit was 96 degrees before session 39)
push_outcome_soonest: 0.5       # m: a push that opens a way only after more than this is weighed against the pushes
                                #   looked at after it (the other faces, off them), each looked at only as far as it
                                #   would open one sooner and only where the robot can stand behind it: the one opening a
                                #   way soonest is taken (the first is mostly along the corridor, into what the robot
                                #   cannot see) (0 = off)
push_outcome_tight_step: 0.0    # m: when no push opens a way, the pushes looked at (those the robot can stand behind)
                                #   are looked at again in these finer steps with the pushed object not grown (no room
                                #   to spare) before it is released, pushed as planned into the gap ahead (random:62:
                                #   the witness pushes a box 0.3 m towards the wall, 0.1 m to spare past it). 0 = off,
                                #   the default: at 0.1 m (session 38) none of the 15 runs in which it took a push was
                                #   reached that was not reached without it, and two that had been were lost
push_outcome_tight_distance: 1.0  # m: the farthest push that second look sweeps the object
push_outcome_other_route: true  # when no push opens a way and every way round the object pushes another one, that way
                                #   is tried instead of pushing as planned: set aside, kept if the look-ahead then finds
                                #   a push of the object it leads through that opens a way, else pushed as planned
push_peek: true                 # while the goal is unseen, before the first push of an object drive to a place beside
                                #   its front face (push-free) and face along the push: what the object hides from
                                #   behind it (the gap it would be driven into, a vase) comes into view first
push_peek_clearance: 0.15       # m: the robot's rim off the object's side there
push_peek_max_distance: 3.0     # m: the longest drive there that is made
push_peek_timeout: 20.0         # s: a look not done by then is given up

# --- search grid (SearchGridParams) ---
cost_weight: 3.0                # a step costs length * (1 + cost_weight * cost / 252), cost on costmap_2d's 0..252 scale
nominal_speed: 0.3              # m/s: a push cost of t s is charged as t * nominal_speed metres, once per object entered
robot_radius: 0.25              # m: a movable object's zone = footprint dilated by this (robot centre there = contact)
footprint_margin: 0.1           # m: lethal cells farther than this from a movable footprint (walls) stay lethal in its zone
allow_unknown: true             # plan through unknown (-1) cells (the costmap tracks where no sensor has looked) ...
unknown_cost: 0                 #   ... priced at this cost (0..252; 0 = as free space: a robot without a map explores)
allow_push: true                # false = the lethal baseline (classic navigation): every movable object's zone is
                                #   blocked like a lethal obstacle, nothing is ever pushed

# --- A* (AStarParams) ---
planner_timeout: 0.5            # s of wall time per plan (the search gives up with "planner timed out")
start_escape_radius: 0.35       # m: a start in an inscribed/lethal cell searches from the nearest free cell this close
goal_escape_radius: 0.2         # m: a goal in an inscribed (not lethal) cell moves to the nearest free cell this close

# --- pure pursuit (PurePursuitParams) ---
max_linear_speed: 0.5           # m/s
max_angular_speed: 1.0          # rad/s
max_linear_accel: 0.6           # m/s^2
max_angular_accel: 2.5          # rad/s^2
max_lateral_accel: 0.6          # m/s^2: curvature-limited speed v <= sqrt(a / |curvature|)
lookahead_min: 0.3              # m
lookahead_max: 1.0              # m
lookahead_time: 1.0             # s: lookahead = clamp(lookahead_time * |v|, lookahead_min, lookahead_max)
rotate_in_place_angle: 0.8      # rad: heading error to the lookahead point above this turns on the spot
rotate_gain: 2.0                # 1/s: angular speed = gain * heading error when turning on the spot
goal_tolerance: 0.2             # m, position tolerance of the goal
yaw_tolerance: 0.2              # rad, only with use_goal_yaw
use_goal_yaw: false             # also turn to the goal's yaw
approach_decel: 0.4             # m/s^2: slow approach v <= sqrt(2 * approach_decel * distance to goal)
min_approach_speed: 0.05        # m/s, floor of the approach speed
push_speed: 0.12                # m/s while pushing (robot or lookahead point in the pushed object's zone)

# --- push supervisor (SupervisorParams) ---
push_start_distance: 0.3        # m along the path before the object's zone where approaching becomes pushing
current_ratio: 0.9              # stall: filtered max(left, right) current > current_ratio * limit ...
current_hold_time: 0.5          # s ... for longer than this
current_filter_tau: 0.1         # s, first-order low-pass time constant of the current
default_current_limit: 8.0      # A, used when /wheel_currents reports no positive limit
contact_current_ratio: 0.5      # a push that stalls for lack of progress (not current) with the filtered current never
                                #   above this * limit in the push pressed nothing: a jam, not too heavy (push_max_jams)
contact_step_current: 0.0       # A: a push (robot at the object, driving it on) whose filtered current stands this far
                                #   above the push's own level for current_hold_time has run the object into something
                                #   (a neighbour it hides from the camera, a vase behind a box): stopped and pushed
                                #   another way, nothing reported; pushed that way again (no other face left) it goes
                                #   on. 0 = off, the default: at 0.5 A it fired in 7 of corridors 50-99 (session 19),
                                #   3 of which the batch without it had reached and it failed, none the other way.
                                #   5.9 kg trash can: about 1.4 A steady, samples 0.6-2.0 A
contact_step_tau: 1.5           # s: the push's level is the mean current over its first contact_step_tau s under way
                                #   (driving, the rim within contact_distance, the object's centroid 0.1 m from where
                                #   it was when the rim came that near: the gap is closed at the free-driving current),
                                #   then follows the current with this time constant while within half a step of it
                                #   (a slow rise is no step; a step does not carry the level along)
progress_timeout: 4.0           # s: pushing without moving progress_distance in this time is a stall too
progress_distance: 0.05         # m
stuck_timeout: 8.0              # s: following, approaching or pushing without moving progress_distance in this long,
                                #   whatever was commanded (turning, stopped by the look-ahead check), is stuck too:
                                #   back off and replan (while pushing it is a stall of the object, reported)
oscillation_timeout: 20.0       # s: following or approaching without getting oscillation_distance away from where
oscillation_distance: 0.5       #   m the robot was this long ago (through back-offs and replans) is oscillating
                                #   (move_base's pair): back off; approaching a pre-push pose whose direction was
                                #   chosen this long ago, push that object another way (a jam), after
                                #   push_max_jams report it too heavy. 0 s = off
max_recoveries: 8               # back-offs while following or approaching (stuck, oscillating) with the robot never
recovery_distance: 1.0          #   recovery_distance m from where the first was, and no push, before the goal is
                                #   aborted "stuck: ..." (move_base's recoveries running out); 0 = never give up
contact_distance: 0.2           # m: a push that stalls (current, no progress) with the robot's rim farther than this
                                #   from the object's footprint is held by something else (the wall beside a box,
                                #   scraped turning in behind it): back off as from a stuck approach, report nothing
back_off_distance: 0.4          # m reversed after an aborted push, then replan
back_off_speed: 0.15            # m/s while backing off
back_off_timeout: 5.0           # s: stop backing off after this even if the distance is not reached
back_off_fragile_clearance: 0.1 # m: reversing stops before the robot's disc comes nearer than this to a fragile object
                                #   (and nearer than it is): the back-off is unplanned motion (0 = off)
back_off_clearance: 0.05        # m: nor nearer than this to an obstacle cell (lethal, or unknown where blocked) behind
                                #   the disc's centre that gets nearer: the ray behind the centre misses what stands
                                #   beside the rear of the disc, an object the camera has not seen (0 = off)
back_off_turn_max: 1.05         # rad: a back-off refused by one of those turns the robot in place (the disc sweeps
                                #   nothing new) by the smallest multiple of 15 degrees up to this that frees it, then
                                #   reverses (random:55, session 22: wedged with a wall beside the rear, every back-off
                                #   refused until "stuck"); 0 = off
back_off_face_away: true        # refused at every one of those turns too, the robot turns in place to face away from
                                #   the obstacle cells within 0.1 m of its rim, then replans (random:97, session 28: the
                                #   approach's arc pressed the rim into a barrel after every refused back-off, 50-60 s);
                                #   false = stand still until back_off_timeout
contact_turn_clearance: 0.05    # m: not pushing, where a move along the heading (an arc's start) would bring the rim
                                #   nearer than this to an obstacle cell (and nearer than it is) and one along the line
                                #   to the lookahead point would not, the robot turns on the spot towards that point
                                #   first (random:97: an arc of radius 0.21 m pressed the rim into a barrel and the
                                #   robot stalled); 0 = off
# Rotate recovery (move_base's rotate_recovery): before a goal aborts "no path", the robot turns once in place, so
# that the camera sees and classifies what only the LIDAR has marked round it (lethal to the planner until then; a
# box there is an object the plan may push). Replanning goes on while it turns; a plan found ends the turn. Once per
# place: again only rotate_recovery_distance from where the last one began.
rotate_recovery: true
rotate_recovery_speed: 0.5      # rad/s
rotate_recovery_angle: 6.2832   # rad (one turn); a robot held from turning stops after twice the time it takes
rotate_recovery_distance: 0.5   # m
# Look recovery: no path, the turn in place spent (and no too-heavy verdict left to withdraw), the robot drives to
# look at the obstacle that closes the way -- or, the goal in an obstacle, at the one standing on it (session 42: a
# box on the goal beyond the camera's view is LIDAR cells, lethal; looked at, it is pushed off the goal): the first
# lethal cell of the cheapest way to the goal with the costmap's lethal and inscribed cells crossable at a price
# (tracked fragile and too-heavy objects stay blocked). An object the camera saw only a sliver of behind an unmovable
# one is lethal to the planner until it is classified (random:174: a trolley behind two oil barrels closed the only
# way). Looked at, an obstacle stays lethal in the next such search.
look_recovery: true
look_recovery_crossing_factor: 10.0  # a crossed cell's step factor, x the max non-lethal cost's
look_recovery_view_distance: 1.0     # m: looked at from the point of that way this far short of the obstacle
look_recovery_looked_radius: 0.5     # m round an obstacle looked at: lethal in later searches
look_recovery_wall_radius: 0.1       # m round a cell the camera saw as background (/costmap/background: a wall):
                                     #   its lethal cells stay lethal, no look is spent on a wall; < 0: not used
look_recovery_max_looks: 3           # per goal
look_recovery_dwell: 1.5             # s facing it there
look_recovery_timeout: 20.0          # s: a look not done by then is given up
