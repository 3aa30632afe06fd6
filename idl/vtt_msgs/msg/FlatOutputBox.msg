# A box of the flat output z = (x, y) (metres) and of its time derivative
# z' = (v cos(theta), v sin(theta)) (metres per second).
Interval z1
Interval z2
Interval dz1
Interval dz2
