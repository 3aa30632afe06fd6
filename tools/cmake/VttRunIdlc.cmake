# cmake -DIDLC=... -DROOT=... -DIDL=... -DOUT=... -DNAME=... -P VttRunIdlc.cmake
# Runs Cyclone's idlc on one IDL file. idlc can exit 0 without writing anything (e.g. an
# unavailable language), so success means: both outputs exist and are fresh.
file(MAKE_DIRECTORY "${OUT}")
file(REMOVE "${OUT}/${NAME}.c" "${OUT}/${NAME}.h")
execute_process(
  COMMAND "${IDLC}" -l c -x final -I "${ROOT}" -o "${OUT}" "${IDL}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/${NAME}.c" OR NOT EXISTS "${OUT}/${NAME}.h")
  file(REMOVE "${OUT}/${NAME}.c" "${OUT}/${NAME}.h")
  message(FATAL_ERROR "idlc failed on ${IDL} (exit ${rc}); expected ${OUT}/${NAME}.{c,h}")
endif()
