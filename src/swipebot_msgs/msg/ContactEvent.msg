# Ground truth from the simulator: the robot touched an object (sim_node: /sim/contacts).
std_msgs/Header header
string object_name    # name of the object in the scenario file
uint8 class_id        # id from semantic_classes.yaml (0 for walls)
bool fragile
float32 normal_force  # newtons, summed over the contact points of this step
