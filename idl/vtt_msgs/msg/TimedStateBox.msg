# A state box over a time interval (seconds relative to the owning message's time origin).
Interval time
StateBox box
