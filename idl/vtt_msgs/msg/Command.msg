# A control to apply from `start` for `horizon`, with the validated enclosure of the robot over
# that window (step by step, times in seconds relative to `start`) that justified sending it.
std_msgs/Header header
uint64 seq
uint64 plan_id                      # the Tube this command follows
float64 v                           # speed, m/s
float64 u                           # turn rate, rad/s
builtin_interfaces/Time start
builtin_interfaces/Duration horizon
uint32 target_box                   # index into Tube.boxes
TimedStateBox[] enclosure
