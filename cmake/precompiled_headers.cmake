# Precompiled headers (WORKCELL_PCH): the big library headers that many sources of one target include
# are parsed once per target instead of once per source. Only headers from outside the project go in,
# so a change to workcell's own headers never rebuilds a precompiled header. A source compiles the
# same with or without them: they are only included ahead of its own includes.
include_guard(GLOBAL)

# the standard headers most sources include
set(WORKCELL_PCH_STD <string> <vector> <map> <memory> <optional> <functional> <algorithm> <sstream>
  <stdexcept>)

# workcell_pch(TARGET HEADER...): TARGET's sources get HEADERs (and the standard ones) precompiled,
# when TARGET is built here
function(workcell_pch target)
  if(WORKCELL_PCH AND TARGET ${target})
    target_precompile_headers(${target} PRIVATE ${WORKCELL_PCH_STD} ${ARGN})
  endif()
endfunction()

# workcell_unity(TARGET): TARGET's sources compile as two unity sources (WORKCELL_UNITY), so that what
# every one of them instantiates is compiled twice instead of once per source, on both cores
function(workcell_unity target)
  if(WORKCELL_UNITY AND TARGET ${target})
    get_target_property(_sources ${target} SOURCES)
    list(LENGTH _sources _count)
    math(EXPR _batch "(${_count} + 1) / 2")
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${_batch})
  endif()
endfunction()
