# Enter the SwipeBot environment:  source tools/env.sh
# The venv (torch, pybullet) first, then Debian's /usr/bin (ROS tools and the
# python3 that has rospy), then the catkin devel space ($DEVEL_DIR or devel/). The master and nodes
# advertise loopback unless ROS_IP / ROS_HOSTNAME / ROS_MASTER_URI say otherwise.
_swipebot_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)"
export SWIPEBOT_ROOT="$_swipebot_root"
export VIRTUAL_ENV="$_swipebot_root/.venv"
export PATH="$VIRTUAL_ENV/bin:/usr/bin:/bin:$PATH"
_swipebot_devel="${DEVEL_DIR:-$_swipebot_root/devel}"
if [ -f "$_swipebot_devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$_swipebot_devel/setup.bash"
else
  echo "swipebot: no devel space yet; run 'make build'" >&2
fi
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  export ROS_HOSTNAME=localhost
fi
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
export PYTHONDONTWRITEBYTECODE=1
unset _swipebot_root _swipebot_devel
