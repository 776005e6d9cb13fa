# All objects known at header.stamp; footprints and centroids are in header.frame_id.
std_msgs/Header header
swipebot_msgs/SemanticObject[] objects
