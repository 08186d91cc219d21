# The launcher's Python unit tests (launch_scripts/ssmlaunch), standard-library
# unittest; no LCM and no built binaries needed.
add_test(NAME launch_py_tests
  COMMAND python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -t ${CMAKE_CURRENT_SOURCE_DIR})
# No __pycache__ written into the source tree.
set_tests_properties(launch_py_tests PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
