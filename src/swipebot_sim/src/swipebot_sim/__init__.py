"""SwipeBot's pybullet simulator. The core modules (``scenario``, ``models``, ``render``, ``robot``,
``sensors``, ``world``) import no ROS; ``ros_conversions`` is the thin ROS ring used by ``sim_node``."""
