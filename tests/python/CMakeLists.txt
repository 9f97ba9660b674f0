# The Python package (python/, ctypes over libaidrl) under pytest, with
# Debian's python3, python3-numpy and python3-pytest. Registered as
# "python/pytest"; skipped (77) when that interpreter lacks numpy or pytest.
# /usr/bin/python3 by default: a python3 earlier on PATH (a pyenv shim) may
# have neither.
set(AIDRL_PYTHON3 "/usr/bin/python3" CACHE FILEPATH "The Python 3 that runs the tests of python/ (needs numpy and pytest)")

# What the tests load: the library, the CLI they compare with, the plugins
# their manifests name.
add_custom_target(test_python ALL)
add_dependencies(test_python aidrl aidrl_capi aidrl_double_tank aidrl_p_controller aidrl_ppo aidrl_pi_controller aidrl_quadruple_tank)

if(AIDRL_SANITIZE)
  # An instrumented libaidrl does not load into an uninstrumented python3 without libasan preloaded.
  add_test(NAME python/pytest
    COMMAND sh -c "echo 'skipped: AIDRL_SANITIZE builds do not load into an uninstrumented python3'; exit 77")
else()
  # No bytecode or pytest cache is written into the source tree.
  add_test(NAME python/pytest
    COMMAND sh -c "if ! \"$0\" -c 'import numpy, pytest' 2>/dev/null; then echo \"skipped: $0 lacks numpy or pytest (apt-get install python3-numpy python3-pytest, or -DAIDRL_PYTHON3=...)\"; exit 77; fi; exec \"$0\" -m pytest -p no:cacheprovider -q \"$1\""
            "${AIDRL_PYTHON3}" "${PROJECT_SOURCE_DIR}/python/tests"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python/pytest PROPERTIES ENVIRONMENT
    "AIDRL_LIBRARY=$<TARGET_FILE:aidrl_capi>;AIDRL_CLI=$<TARGET_FILE:aidrl>;AIDRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
math(EXPR python_timeout "300 * ${AIDRL_TEST_TIMEOUT_SCALE}")
set_tests_properties(python/pytest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${python_timeout})
