# One tube element: over the whole time interval the robot's state is in `state` and the flat
# output with its derivative is in `flat`.
Interval time     # seconds since the owning Tube's header.stamp
StateBox state
FlatOutputBox flat
