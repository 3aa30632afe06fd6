# Algorithm 1 of the paper (flatness-based validated tracking), on top of vtt::core.
vtt_add_library(tracking
  SOURCES
    hermite_spline.cpp
    flat_feedback.cpp
    tube_cover.cpp
    tube_locator.cpp
    command_validator.cpp
    reference_planner.cpp
    tracker_settings.cpp
    tracker.cpp
    scenario_settings.cpp
  PUBLIC_LIBS vtt::core)
