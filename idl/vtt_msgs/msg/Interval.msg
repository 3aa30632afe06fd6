# A closed interval [lower, upper]. Valid: no NaN and lower <= upper; bounds may be infinite only
# where the enclosing message says so.
float64 lower
float64 upper
