# The timing every node's proof, monitors and QoS deadlines share, stated once for all nodes of
# any namespace ("/**": every node reads this block and ignores what it does not use; the
# nodes' own files do not restate it). A node started without --params-file reads this file and
# then its own. vtt_launch checks, before it starts anything, that each robot's tracker and plant
# agree (config/shared_timing.hpp); on the wire DDS deadline matching enforces the same.
/**:
  ros__parameters:
    # Tracker: one command per pose, starting one control period after it (the current command
    # keeps running while the next is computed and sent). Also the deadline the tracker offers on
    # /vtt/cmd, so at least the pose period and at most the plant's command deadline.
    control_period_s: 0.02
    # Plant: one pose enclosure per period (50 Hz), also the deadline it offers on /vtt/pose.
    # The tracker's proof assumes it: both must read the same value.
    pose_period_s: 0.02
    # Plant: requested deadline on /vtt/cmd; a miss while moving brakes at once. 4 control
    # periods: three late or lost commands in a row are tolerated (the command in force is
    # validated up to its horizon, 5 periods), a silent tracker stops the robot before that.
    command_deadline_s: 0.08
