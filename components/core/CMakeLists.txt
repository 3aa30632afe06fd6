# The method: no middleware, no threads, no I/O beyond config parsing.
vtt_add_library(core
  SOURCES
    # interval/
    interval/interval.cpp
    interval/elementary.cpp
    # ode/
    # model/
  PUBLIC_LIBS Eigen3::Eigen)
