# libFuzzer targets for the two loaders of user files; clang only (scripts/fuzz.sh builds and runs them)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WORKCELL_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

# line tables only: a crash's report still names file:line, and a source builds in 9/10 of its -g time
# (this comes after the build type's -g, and the last one counts)
set(WORKCELL_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
  -gline-tables-only)
# the libraries under test get coverage instrumentation and the sanitizers, but no libFuzzer main
foreach(lib workcell_bt workcell_job)
  target_compile_options(${lib} PRIVATE ${WORKCELL_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
endforeach()

function(workcell_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${WORKCELL_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARGN})
  workcell_warnings(${name})
endfunction()

workcell_fuzzer(workcell_fuzz_tree fuzz_tree.cpp workcell::bt pugixml::pugixml)
workcell_fuzzer(workcell_fuzz_job fuzz_job.cpp workcell::job)
