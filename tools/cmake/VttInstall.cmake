# What `cmake --install` puts under the prefix (GNU layout), so that an installed vtt runs and
# another CMake project can find_package(vtt) and link vtt::core, vtt::dds, ...
#
#   bin/             the programs a user runs: the three nodes, the launcher and the tools
#   lib/             the public libraries and every library they link (all static), and
#                    lib/cmake/vtt/ (vttConfig.cmake, vttTargets.cmake)
#   include/vtt/     the public headers, included as "core/...", "dds/transport/...", ...
#   share/vtt/       bringup/ and config/: $(find-pkg-share vtt) of the launch files, and what an
#                    installed vtt_launch and vtt_demo read (they look for ../share/vtt)
#
# Included at the end of the top-level CMakeLists.txt: every target exists by then.
include(CMakePackageConfigHelpers)

# The public API: the method (core: intervals, integration, models, planning, tracking, the
# simulated plant), configuration and scenario files, the vendor-neutral DDS transport and the
# ROS 2 interop. The Fast DDS and Cyclone DDS backends are not public (vtt::dds chooses one at
# run time; their headers need code generated into the build tree), nor are the node libraries
# (the nodes are installed as programs) and the libraries under tools/ (parts of the programs).
set(_vtt_public_libraries
  core planning tracking plant closed_loop config scenario messages dds_transport dds
  ros2 ros2_mcap ros2_bag ros2_graph ros2_bridge)
set(_vtt_public_header_dirs
  core config scenario dds/messages dds/transport ros2)
# (vtt_plant_exe is the target of the program vtt_plant.)
set(_vtt_programs
  vtt_planner vtt_tracker vtt_plant_exe vtt_map_server vtt_launch vtt_demo vtt_ros vtt_bag vtt_figure5)

# The package that defines each imported target the exported libraries link, as vttConfig.cmake
# must find it (find_dependency arguments).
set(_vtt_dependency_packages
  "Eigen3::Eigen=Eigen3 3.3 NO_MODULE"
  "yaml-cpp=yaml-cpp"
  "fastrtps=fastrtps 2.9"
  "fastcdr=fastcdr"
  "CycloneDDS::ddsc=CycloneDDS"
  "OpenSSL::Crypto=OpenSSL COMPONENTS Crypto"
  "zstd::libzstd_shared=zstd CONFIG")

# The vtt targets (real names) that `roots` need at link time, the roots included, and the
# imported targets they link. A static library's private libraries are linked by whoever links
# it, so they all go into the export set.
function(_vtt_link_closure roots out_targets out_imported)
  set(todo ${roots})
  set(targets "")
  set(imported "")
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t})
      continue()  # a plain library name or a linker flag
    endif()
    get_target_property(aliased ${t} ALIASED_TARGET)
    if(aliased)
      set(t ${aliased})
    endif()
    get_target_property(is_imported ${t} IMPORTED)
    if(is_imported)
      list(APPEND imported ${t})
      continue()
    endif()
    if(t IN_LIST targets)
      continue()
    endif()
    list(APPEND targets ${t})
    get_target_property(libs ${t} LINK_LIBRARIES)
    get_target_property(interface_libs ${t} INTERFACE_LINK_LIBRARIES)
    foreach(lib IN LISTS libs interface_libs)
      if(NOT lib MATCHES "^\\$<" AND NOT lib MATCHES "-NOTFOUND$")
        list(APPEND todo ${lib})
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES imported)
  set(${out_targets} "${targets}" PARENT_SCOPE)
  set(${out_imported} "${imported}" PARENT_SCOPE)
endfunction()

# One find_dependency() line per imported target, in the order of _vtt_dependency_packages; an
# imported target without an entry there stops the configure (a consumer would fail later).
function(_vtt_find_dependency_lines imported out)
  set(lines "")
  foreach(entry IN LISTS _vtt_dependency_packages)
    string(REPLACE "=" ";" parts "${entry}")
    list(GET parts 0 target)
    list(GET parts 1 package)
    if(target IN_LIST imported)
      list(REMOVE_ITEM imported ${target})
      string(APPEND lines "find_dependency(${package})\n")
    endif()
  endforeach()
  if(imported)
    message(FATAL_ERROR "VttInstall.cmake: the exported libraries link ${imported}; add the "
                        "package that defines it to _vtt_dependency_packages")
  endif()
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

list(TRANSFORM _vtt_public_libraries PREPEND vtt_ OUTPUT_VARIABLE _vtt_roots)
_vtt_link_closure("${_vtt_roots}" _vtt_exported _vtt_imported)
_vtt_find_dependency_lines("${_vtt_imported}" VTT_FIND_DEPENDENCIES)
set(_vtt_installed_programs "")
foreach(program IN LISTS _vtt_programs)
  if(TARGET ${program})  # vtt_ros, vtt_bag, ... need optional parts (see their CMakeLists.txt)
    list(APPEND _vtt_installed_programs ${program})
  endif()
endforeach()

install(TARGETS ${_vtt_exported} EXPORT vttTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir IN LISTS _vtt_public_header_dirs)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/components/${dir}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vtt/${dir}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()
# The plain message structs are generated (tools/idl/generate_messages.py).
install(DIRECTORY ${VTT_MESSAGES_GENERATED_DIR}/dds/messages/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vtt/dds/messages FILES_MATCHING PATTERN "*.hpp")
install(TARGETS ${_vtt_installed_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# bringup/test holds the fault-injection launch of the tests, not for users.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bringup/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vtt/bringup
  PATTERN test EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vtt/config)

# tests/install installs this build tree: building that test builds everything installed.
if(TARGET vtt_install_test)
  add_dependencies(vtt_install_test ${_vtt_installed_programs} ${_vtt_exported})
endif()

install(EXPORT vttTargets NAMESPACE vtt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/vttConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vttConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vttConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vttConfig.cmake ${PROJECT_BINARY_DIR}/vttConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
