# docs/slurm-array.sh under a real single-node Slurm (run_slurm_test.sh): the
# array and report job it submits, one task stopped by SIGTERM and resumed by
# a second submission, the merged report against a single-machine run. It
# starts munged, slurmctld and slurmd as root, so it skips (77) without root
# or without slurm-wlm and munge (scripts/packages-ci.txt); labelled `slurm`
# (ctest -LE slurm leaves it out).
set(name slurm/array_and_resubmit)
if(AIDRL_SANITIZE)
  # The array tasks' exit status is the test's evidence (143 after SIGTERM);
  # a sanitized aidrl may change it at exit, and the Slurm path is the same
  # code as in CI's Release stage, which runs this test.
  add_test(NAME ${name} COMMAND sh -c "echo 'skipped: the Slurm test runs on the Release build only'; exit 77")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm)
  return()
endif()
add_test(NAME ${name}
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_slurm_test.sh $<TARGET_FILE:aidrl>
          ${CMAKE_CURRENT_SOURCE_DIR}/experiment.toml ${PROJECT_SOURCE_DIR}/docs/slurm-array.sh)
math(EXPR slurm_timeout "900 * ${AIDRL_TEST_TIMEOUT_SCALE}")
set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${slurm_timeout} LABELS slurm)
