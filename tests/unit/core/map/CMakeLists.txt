# core/map (pixel rules, merge, boxes cell by cell) and the map-file loader of components/map_io
# (here rather than in a tests/unit/map_io of its own: its checks share grid_check.hpp).
vtt_add_test(map_unit_test
  SOURCES occupancy_rule_test.cpp grid_boxes_test.cpp
  LIBS vtt::map
  LABELS unit
  TIMEOUT 60)

find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_MAP_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)  # writes test PNGs
vtt_add_test(map_io_unit_test
  SOURCES map_file_test.cpp
  LIBS vtt::map_io PkgConfig::VTT_MAP_TEST_CAIRO
  LABELS unit
  TIMEOUT 60)
# The shipped maps (config/maps) are read from the source tree.
target_compile_definitions(map_io_unit_test PRIVATE VTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
