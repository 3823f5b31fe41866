# Fuzz targets (issue 13): one libFuzzer program per reader, built only with -DWHIRL_FUZZ=ON in a clang build
# whose whole project is instrumented (scripts/instrumented_build.sh configures build-asan/ with clang-14 and
# -fsanitize=fuzzer-no-link,address,undefined for every library; scripts/sanitize.sh runs the unit tests there).
# Seed corpora: tests/fuzz/corpus/<target>/. They are not ctest tests: .ci/run runs scripts/fuzz.sh (15 s per target)
# after the README's test command and scripts/sanitize.sh.
option(WHIRL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(WHIRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WHIRL_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++ (scripts/fuzz.sh)")
  endif()
  set(WHIRL_FUZZ_TARGETS "")
  # whirl_add_fuzz(NAME SOURCE LIBRARIES...)
  function(whirl_add_fuzz name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set(WHIRL_FUZZ_TARGETS ${WHIRL_FUZZ_TARGETS} ${name} PARENT_SCOPE)
  endfunction()

  whirl_add_fuzz(fuzz_propeller_file fuzz_propeller_file.cpp whirl_propeller whirl_sim)
  whirl_add_fuzz(fuzz_modal_file fuzz_modal_file.cpp whirl_inputs)
  whirl_add_fuzz(fuzz_csv_matrix fuzz_csv_matrix.cpp whirl_inputs)
  whirl_add_fuzz(fuzz_tm_file fuzz_tm_file.cpp whirl_tm)
  whirl_add_fuzz(fuzz_op4 fuzz_op4.cpp whirl_nastran)
  whirl_add_fuzz(fuzz_punch fuzz_punch.cpp whirl_nastran)
  whirl_add_fuzz(fuzz_bdf fuzz_bdf.cpp whirl_nastran)
  # study files (whirl_study)
  whirl_add_fuzz(fuzz_study_file fuzz_study_file.cpp whirl_study)
  target_compile_definitions(fuzz_study_file PRIVATE WHIRL_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  add_custom_target(fuzz_targets DEPENDS ${WHIRL_FUZZ_TARGETS})
endif()
