# The method: no middleware, no threads, no I/O beyond config parsing.
vtt_add_library(core
  SOURCES
    # interval/
    interval/interval.cpp
    interval/elementary.cpp
    # ode/
    ode/expression_tape.cpp
    ode/integration_result.cpp
    ode/monomial_basis.cpp
    ode/tape_jacobian.cpp
    ode/taylor_model.cpp
    ode/taylor_sweep.cpp
    ode/validated_integrator.cpp
    # model/
    model/model.cpp
    model/dubins_car.cpp
    model/actuation_disturbance.cpp
  PUBLIC_LIBS Eigen3::Eigen)
# tracking/ and plant/: own libraries vtt::tracking and vtt::plant on top of vtt::core
add_subdirectory(tracking)
# planning/: own library vtt::planning on top of vtt::core
add_subdirectory(planning)
add_subdirectory(plant)
# map/: occupancy grids and their obstacle boxes, vtt::map on top of vtt::core
add_subdirectory(map)
