# A box in the Dubins state space: position x, y (metres) and heading theta (radians).
Interval x
Interval y
Interval theta
