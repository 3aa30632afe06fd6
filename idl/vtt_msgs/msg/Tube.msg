# The planner's output: time-ordered, overlapping, obstacle-free boxes from the initial box to the
# goal box, each guaranteed obstacle-free over its whole time interval (proved by interval
# computation). Times are seconds relative to header.stamp.
std_msgs/Header header
uint64 plan_id            # changes whenever the planner publishes a new plan
PlanarBox workspace
PlanarBox[] obstacles
StateBox initial          # the box the plan was made for
StateBox goal             # theta may be [-inf, inf]: any heading
TubeBox[] boxes
