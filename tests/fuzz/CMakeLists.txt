# Mutation fuzzer of the model files through catenary-cli static and run (tests/fuzz/cli-fuzz.py):
# a fixed seed, CATENARY_FUZZ_MUTANTS mutants of every sample, each command under a time and a
# memory limit. Under the sanitizers the address-space limit gives way to ASan's RSS limit and
# fewer mutants keep the run time near that of the release build.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the fuzz test is not registered")
  return()
endif()
if(CATENARY_SANITIZE)
  set(CATENARY_FUZZ_MUTANTS 30 CACHE STRING "Mutants per sample in the fuzz test")
  set(fuzz_limits --timeout 240 --memory-mb 0)
  set(fuzz_env "ASAN_OPTIONS=hard_rss_limit_mb=3000:detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
else()
  set(CATENARY_FUZZ_MUTANTS 200 CACHE STRING "Mutants per sample in the fuzz test")
  set(fuzz_limits --timeout 60 --memory-mb 4096)
  set(fuzz_env "")
endif()
# Damaged result folders (opened by catenary-studio on an Xvfb display of the script's own) and
# study records (resumed by catenary-cli sweep): about 40 s more.
set(fuzz_folders --record-mutants 40)
if(CATENARY_BUILD_GUI)
  list(APPEND fuzz_folders --studio $<TARGET_FILE:catenary-studio> --folder-mutants 40)
endif()
add_test(NAME fuzz.cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli-fuzz.py
          --cli $<TARGET_FILE:catenary-cli> --samples ${PROJECT_SOURCE_DIR}/samples
          --mutants ${CATENARY_FUZZ_MUTANTS} ${fuzz_limits} ${fuzz_folders}
          --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work)
set_tests_properties(fuzz.cli PROPERTIES LABELS fuzz TIMEOUT 1800 ENVIRONMENT "${fuzz_env}")
