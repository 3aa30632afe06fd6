# Map files in Nav2 map_server's format (YAML via vtt::config, PGM, PNG via cairo): the I/O that
# core/map must not do.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VTT_MAP_IO_CAIRO REQUIRED IMPORTED_TARGET cairo)
vtt_add_library(map_io
  SOURCES
    map_file.cpp
    map_image.cpp
  PUBLIC_LIBS vtt::map vtt::config
  PRIVATE_LIBS PkgConfig::VTT_MAP_IO_CAIRO)
