# A box in the plane (metres): workspace bounds and obstacles.
Interval x
Interval y
