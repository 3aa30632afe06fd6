# Map files in Nav2 map_server's format (YAML via vtt::config, PGM, PNG via cairo): the I/O that
# core/map must not do.
# cairo by its library paths, not pkg-config's imported target: vtt::scenario (public, installed)
# links this library for scenario files that name a map, and an exported link to a non-global
# imported target would name a target that an installed vtt's consumer does not have.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_MAP_IO_CAIRO REQUIRED cairo)
vtt_add_library(map_io
  SOURCES
    map_file.cpp
    map_image.cpp
  PUBLIC_LIBS vtt::map vtt::config
  PRIVATE_LIBS ${VTT_MAP_IO_CAIRO_LINK_LIBRARIES})
target_include_directories(vtt_map_io SYSTEM PRIVATE ${VTT_MAP_IO_CAIRO_INCLUDE_DIRS})
