# Build-time code generation for the wire IDL (idl/<pkg>/msg/<T>.idl), one library per vendor.
# Nothing generated is committed. Both generators write the same header paths
# (<pkg>/msg/<T>.h), so each vendor's output lives in its own tree and its own library.
#
#   vtt_idl_generate(FASTDDS_TARGET t CYCLONEDDS_TARGET t ROOT dir TYPES pkg/msg/T ...)

find_program(VTT_FASTDDSGEN fastddsgen REQUIRED)
find_program(VTT_IDLC idlc REQUIRED)
set(_vtt_idl_dir "${CMAKE_CURRENT_LIST_DIR}")

# Transitive #include "x.idl" closure of one IDL file (absolute paths), for DEPENDS.
function(_vtt_idl_includes root file out_var)
  set(seen "")
  set(todo "${file}")
  while(todo)
    list(POP_FRONT todo f)
    if(f IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${f}")
    file(STRINGS "${f}" lines REGEX "^#include \"[^\"]+\\.idl\"")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" inc "${line}")
      if(NOT EXISTS "${root}/${inc}")
        message(FATAL_ERROR "${f}: included IDL '${inc}' not found under ${root}")
      endif()
      list(APPEND todo "${root}/${inc}")
    endforeach()
  endwhile()
  set(${out_var} "${seen}" PARENT_SCOPE)
endfunction()

function(vtt_idl_generate)
  cmake_parse_arguments(ARG "" "FASTDDS_TARGET;CYCLONEDDS_TARGET;ROOT" "TYPES" ${ARGN})
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(fast_sources "")
  set(cyc_sources "")
  set(packages "")
  set(basenames "")
  foreach(type IN LISTS ARG_TYPES)
    get_filename_component(name "${type}" NAME)
    get_filename_component(pkgdir "${type}" DIRECTORY)   # pkg/msg
    if(name IN_LIST basenames)
      # fastddsgen writes every included IDL into one flat scratch folder per package call.
      message(FATAL_ERROR "IDL type name '${name}' used twice; generated files would collide")
    endif()
    list(APPEND basenames "${name}")
    set(idl "${ARG_ROOT}/${type}.idl")
    if(NOT EXISTS "${idl}")
      message(FATAL_ERROR "vtt_idl_generate: ${idl} does not exist")
    endif()
    _vtt_idl_includes("${ARG_ROOT}" "${idl}" deps)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${deps})  # includes may change
    string(REPLACE "/" "_" pkgkey "${pkgdir}")
    if(NOT pkgkey IN_LIST packages)
      list(APPEND packages "${pkgkey}")
      set(pkgdir_${pkgkey} "${pkgdir}")
    endif()
    list(APPEND idls_${pkgkey} "${idl}")
    list(APPEND deps_${pkgkey} ${deps})
    list(APPEND outs_${pkgkey}
      "${gen}/fastdds/${pkgdir}/${name}.h" "${gen}/fastdds/${pkgdir}/${name}.cxx"
      "${gen}/fastdds/${pkgdir}/${name}PubSubTypes.h" "${gen}/fastdds/${pkgdir}/${name}PubSubTypes.cxx")
    list(APPEND fast_sources
      "${gen}/fastdds/${pkgdir}/${name}.cxx" "${gen}/fastdds/${pkgdir}/${name}PubSubTypes.cxx")

    # Cyclone: one idlc call per file (it does not generate included files); its exit code is
    # not trusted, the script checks that both outputs were written.
    set(cout "${gen}/cyclonedds/${pkgdir}")
    add_custom_command(
      OUTPUT "${cout}/${name}.c" "${cout}/${name}.h"
      COMMAND ${CMAKE_COMMAND} -DIDLC=${VTT_IDLC} -DROOT=${ARG_ROOT} -DIDL=${idl} -DOUT=${cout}
              -DNAME=${name} -P "${_vtt_idl_dir}/VttRunIdlc.cmake"
      DEPENDS ${deps} "${_vtt_idl_dir}/VttRunIdlc.cmake"
      COMMENT "idlc ${type}.idl"
      VERBATIM)
    list(APPEND cyc_sources "${cout}/${name}.c")
  endforeach()

  # Fast DDS: one fastddsgen call per package (one JVM start, ~2 s, instead of one per file),
  # each into its own scratch folder; only the package's own files are kept.
  foreach(pkgkey IN LISTS packages)
    list(REMOVE_DUPLICATES deps_${pkgkey})
    set(out "${gen}/fastdds/${pkgdir_${pkgkey}}")
    add_custom_command(
      OUTPUT ${outs_${pkgkey}}
      COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${VTT_FASTDDSGEN} -DROOT=${ARG_ROOT}
              "-DIDLS=${idls_${pkgkey}}" -DOUT=${out} -DSCRATCH=${gen}/scratch/fastdds/${pkgkey}
              -P "${_vtt_idl_dir}/VttRunFastddsgen.cmake"
      DEPENDS ${deps_${pkgkey}} "${_vtt_idl_dir}/VttRunFastddsgen.cmake"
      COMMENT "fastddsgen ${pkgdir_${pkgkey}}/*.idl"
      VERBATIM)
  endforeach()

  # Generated code is not ours: no project warnings; its headers are SYSTEM for consumers so
  # that our -Wconversion etc. stay quiet about them. The include dirs are only seen by targets
  # linking this vendor's library (the vendor's types library and backend, never both).
  add_library(${ARG_FASTDDS_TARGET} STATIC ${fast_sources})
  target_include_directories(${ARG_FASTDDS_TARGET} SYSTEM PUBLIC
    $<BUILD_INTERFACE:${gen}/fastdds>)
  target_link_libraries(${ARG_FASTDDS_TARGET} PUBLIC fastrtps fastcdr)
  add_library(${ARG_CYCLONEDDS_TARGET} STATIC ${cyc_sources})
  target_include_directories(${ARG_CYCLONEDDS_TARGET} SYSTEM PUBLIC
    $<BUILD_INTERFACE:${gen}/cyclonedds>)
  target_link_libraries(${ARG_CYCLONEDDS_TARGET} PUBLIC CycloneDDS::ddsc)
  foreach(t ${ARG_FASTDDS_TARGET} ${ARG_CYCLONEDDS_TARGET})
    string(REGEX REPLACE "^vtt_" "" export_name "${t}")
    add_library(vtt::${export_name} ALIAS ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  endforeach()
endfunction()

# The C++ a message type costs, generated from its .msg file by tools/idl/generate_messages.py
# (rosidl_adapter reads the .msg): BACKEND plain (the plain structs and the top-level type list),
# fastdds or cyclonedds (that vendor's type support and conversions). The generated headers go
# to <OUT_DIR>/ (an include directory of its own), the generated source to OUT_SOURCE.
#
#   vtt_generate_message_code(BACKEND b TARGET t OUT_DIR var OUT_SOURCE var)
function(vtt_generate_message_code)
  cmake_parse_arguments(ARG "" "BACKEND;TARGET;OUT_DIR;OUT_SOURCE" "" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(msgs "")
  foreach(type IN LISTS VTT_IDL_TYPES)
    string(REGEX MATCH "^[^/]+" pkg "${type}")
    if(pkg STREQUAL "vtt_msgs")
      list(APPEND msgs "${VTT_IDL_ROOT}/${type}.msg")
    else()
      list(APPEND msgs "${VTT_IDL_ROOT}/ros2_reference/${type}.msg")
    endif()
  endforeach()
  if(ARG_BACKEND STREQUAL "plain")
    set(outputs "${out}/dds/messages/standard.hpp" "${out}/dds/messages/vtt_msgs.hpp"
                "${out}/dds/messages/message_types.hpp")
    set(source "")
  else()
    set(outputs "${out}/dds/${ARG_BACKEND}/types/type_support.hpp"
                "${out}/dds/${ARG_BACKEND}/types/wire.hpp" "${out}/conversions.cpp")
    set(source "${out}/conversions.cpp")
  endif()
  set(script "${PROJECT_SOURCE_DIR}/tools/idl/generate_messages.py")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND /usr/bin/python3 ${script} --backend ${ARG_BACKEND} --root ${VTT_IDL_ROOT}
            --out ${out} --types ${VTT_IDL_TYPES} --topics ${VTT_IDL_TOPIC_TYPES}
    DEPENDS ${script} ${msgs}
    COMMENT "generate_messages --backend ${ARG_BACKEND}"
    VERBATIM)
  add_custom_target(${ARG_TARGET} DEPENDS ${outputs})
  set(${ARG_OUT_DIR} "${out}" PARENT_SCOPE)
  set(${ARG_OUT_SOURCE} "${source}" PARENT_SCOPE)
endfunction()
