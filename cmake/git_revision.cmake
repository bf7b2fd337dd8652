# Writes OUT from IN with the source tree's git revision, at every build (not only at
# configure time, so that the revision every output file records is the one built).
# configure_file leaves OUT untouched when nothing changed: no needless recompiles.
#   cmake -DSRC=<source dir> -DIN=<version.hpp.in> -DOUT=<version.hpp> -DPROJECT_VERSION=<v> -P git_revision.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE LF_GIT_REV
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE LF_GIT_DIRTY
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT LF_GIT_REV)
  set(LF_GIT_REV "unknown")
elseif(LF_GIT_DIRTY)
  set(LF_GIT_REV "${LF_GIT_REV}-dirty")
endif()
configure_file(${IN} ${OUT} @ONLY)
