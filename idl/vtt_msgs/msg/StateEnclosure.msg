# The pose message: a box guaranteed to contain the robot's true state at header.stamp.
std_msgs/Header header
uint64 seq
StateBox box
