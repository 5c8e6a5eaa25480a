# Writes version.cpp with the current git commit; run at every build so the commit a model
# records is the one that built the program, not the one CMake last configured.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE TSD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TSD_GIT_COMMIT)
  set(TSD_GIT_COMMIT "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE TSD_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(TSD_GIT_DIRTY)
  string(APPEND TSD_GIT_COMMIT "-dirty")
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
