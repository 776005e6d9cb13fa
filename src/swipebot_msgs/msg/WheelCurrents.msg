# Motor currents as the motor controller reports them (sim_node: /wheel_currents, 50 Hz).
std_msgs/Header header
float32 left     # amperes, magnitude, left drive motor
float32 right    # amperes, magnitude, right drive motor
float32 limit    # amperes, the driver's current limit (the currents saturate here)
