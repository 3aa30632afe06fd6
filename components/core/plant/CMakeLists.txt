# The simulated Dubins car (true state in closed form, disturbances, pose sensor).
vtt_add_library(plant
  SOURCES
    disturbance_source.cpp
    dubins_plant.cpp
    pose_sensor.cpp
  PUBLIC_LIBS vtt::core)

# The tracker against the simulated plant in one process (closed-loop tests, tracker benchmark),
# and hand-made tubes that do not need the planner.
vtt_add_library(closed_loop
  SOURCES
    polyline_tube.cpp
    closed_loop.cpp
  PUBLIC_LIBS vtt::plant vtt::tracking)
