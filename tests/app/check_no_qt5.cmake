# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DBINARY=<path> -P check_no_qt5.cmake
# Fails if the binary loads any Qt 5 library (Qt 5 and Qt 6 cannot share a process;
# Debian's VTK Qt module would pull Qt 5 in), or if it does not load Qt 6 at all
# (then this check would be checking nothing).
if(NOT EXISTS "${BINARY}")
  message(FATAL_ERROR "check_no_qt5: no binary at '${BINARY}'")
endif()
execute_process(COMMAND ldd "${BINARY}" OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_no_qt5: ldd ${BINARY} failed (${rc}): ${err}")
endif()
string(REGEX MATCHALL "[^\n]*[Qq]t5[^\n]*" qt5 "${out}")
if(qt5)
  string(REPLACE ";" "\n" qt5 "${qt5}")
  message(FATAL_ERROR "check_no_qt5: ${BINARY} links Qt 5:\n${qt5}")
endif()
string(REGEX MATCHALL "libQt6[A-Za-z]+\\.so" qt6 "${out}")
list(LENGTH qt6 n)
if(n EQUAL 0)
  message(FATAL_ERROR "check_no_qt5: ${BINARY} links no Qt 6 library either; ldd said:\n${out}")
endif()
list(REMOVE_DUPLICATES qt6)
message(STATUS "check_no_qt5: ${BINARY}: no Qt 5; Qt 6 libraries: ${qt6}")
