# A project outside vtt that uses an installed vtt the way the README says: find_package(vtt)
# and link vtt:: targets. tests/install configures it with CMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.25)
project(vtt_consumer LANGUAGES CXX)

find_package(vtt 0.1 REQUIRED)

# Plans a tube on a scenario file and checks commands against it (plan_and_validate.cpp).
add_executable(plan_and_validate plan_and_validate.cpp)
target_link_libraries(plan_and_validate PRIVATE vtt::planning vtt::tracking vtt::scenario)

# Every exported library linked at once: each one's file and every package its static
# dependencies come from must be there (a package missing from vttConfig.cmake fails here).
get_directory_property(imported IMPORTED_TARGETS)
list(FILTER imported INCLUDE REGEX "^vtt::")
add_executable(link_every_library link_every_library.cpp)
target_link_libraries(link_every_library PRIVATE ${imported})
list(LENGTH imported count)
message(STATUS "vtt_consumer: ${count} vtt targets from ${vtt_DIR}")
