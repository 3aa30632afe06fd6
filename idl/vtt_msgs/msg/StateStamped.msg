# Ground truth of the simulated plant (debug topic only: tests and figures).
std_msgs/Header header
float64 x       # metres
float64 y       # metres
float64 theta   # radians
