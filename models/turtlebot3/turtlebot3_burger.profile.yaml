# The TurtleBot3 Burger's published limits (ROBOTIS e-Manual, TurtleBot3 specifications:
# maximum translational velocity 0.22 m/s, maximum rotational velocity 2.84 rad/s). Its URDF
# has no joint limits to give them.
max_speed: 0.22
max_turn_rate: 2.84
