# vtt_msgs and the standard ROS 2 types; code generated per vendor at build time
