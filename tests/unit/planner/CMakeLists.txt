vtt_add_test(planner_node_unit_test
  SOURCES planner_node_test.cpp goal_request_test.cpp
  LIBS vtt::planner_node
  LABELS unit
  TIMEOUT 60)
