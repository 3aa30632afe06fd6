# Figure rendering (Cairo): a small DDS-free library reused by the demo's Figure 6, and the
# Figure 5 tool (from a tube file, or live from /vtt/tube).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)  # GLOBAL: the tests read PNGs back

vtt_add_library(figure
  SOURCES canvas.cpp scene.cpp
  PUBLIC_LIBS vtt::core
  PRIVATE_LIBS PkgConfig::CAIRO)
# Headers are included as "figure/canvas.hpp" from tools/.
target_include_directories(vtt_figure PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tools>)

if(TARGET vtt::dds)
  vtt_add_executable(vtt_figure5
    SOURCES figure5_main.cpp live_tube.cpp
    LIBS vtt::figure vtt::scenario vtt::dds)
endif()
