# cmake -DFASTDDSGEN=... -DROOT=... -DIDLS="a.idl;b.idl" -DOUT=... -DSCRATCH=... -P VttRunFastddsgen.cmake
# Runs fastddsgen once on the IDL files of one package. It regenerates every included IDL into
# the same flat folder, so it writes into a fresh scratch folder and only the listed files' own
# outputs (X.h X.cxx XPubSubTypes.h XPubSubTypes.cxx) are copied to OUT.
# No -typeros2: our IDL already has the ROS 2 form (pkg::msg::dds_::T_), and -typeros2 would
# register it as pkg::msg::dds_::dds_::T__. No -typeobject: ROS 2 sends no type objects.
file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}" "${OUT}")
execute_process(
  COMMAND "${FASTDDSGEN}" -cs -replace -I "${ROOT}" -d "${SCRATCH}" ${IDLS}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE log
  ERROR_VARIABLE log)
foreach(idl IN LISTS IDLS)
  get_filename_component(name "${idl}" NAME_WE)
  foreach(f "${name}.h" "${name}.cxx" "${name}PubSubTypes.h" "${name}PubSubTypes.cxx")
    if(NOT rc EQUAL 0 OR NOT EXISTS "${SCRATCH}/${f}")
      message(FATAL_ERROR "fastddsgen failed (exit ${rc}), no ${f} for ${idl}:\n${log}")
    endif()
    # Drop the Java object hashes fastddsgen prints in comments, so the output is reproducible.
    file(READ "${SCRATCH}/${f}" text)
    string(REGEX REPLACE "(com\\.eprosima\\.[A-Za-z.]+)@[0-9a-f]+" "\\1" text "${text}")
    file(WRITE "${OUT}/${f}" "${text}")
  endforeach()
endforeach()
file(REMOVE_RECURSE "${SCRATCH}")
