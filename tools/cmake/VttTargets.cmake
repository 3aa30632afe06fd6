# Small helpers so every target is declared the same way: explicit sources, a vtt:: alias,
# the warnings target, and the components/ folder as the include root ("core/...", "dds/...").
# What is installed (the public libraries, the programs) is decided in VttInstall.cmake.
function(vtt_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(vtt_${name} ${ARG_SOURCES})
  add_library(vtt::${name} ALIAS vtt_${name})
  set_target_properties(vtt_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(vtt_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/components>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vtt>)
  target_link_libraries(vtt_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE vtt::warnings ${ARG_PRIVATE_LIBS})
  target_compile_features(vtt_${name} PUBLIC cxx_std_20)
endfunction()

function(vtt_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vtt::warnings ${ARG_LIBS})
  # Each program also as <build>/bin/<program> (a symlink): one folder to put on PATH.
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${name}>
            ${CMAKE_BINARY_DIR}/bin/$<TARGET_FILE_NAME:${name}>
    VERBATIM)
endfunction()

# A gtest executable registered with ctest; LABELS e.g. "unit", "slow", "dds".
function(vtt_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vtt::warnings GTest::gtest_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()
