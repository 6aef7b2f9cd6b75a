# Script mode (cmake -P): writes OUTPUT from TEMPLATE with ADEM_GIT_REVISION = `git describe --always --dirty`
# of SOURCE_DIR ("unknown" outside a git checkout). configure_file leaves OUTPUT untouched when nothing changed.
set(ADEM_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _rev)
    set(ADEM_GIT_REVISION "${_rev}")
  endif()
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
