"""SwipeBot semantic segmentation: RGB-D image -> class labels -> labelled point cloud.

ROS-free core: ``models``, ``presets``/``transforms``, ``dataset``, ``synth``, ``metrics``,
``inference``, ``projection``, ``params``. ROS ring: ``ros_conversions``, ``node``.
"""
