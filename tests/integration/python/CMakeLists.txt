# The Python client's tests (pytest, clients/python/tests; label `python`): first the package is
# installed into a fresh venv in the build tree, which is itself the install check; then the tests
# against real daemons run on that venv's Python. Declared here, not in clients/python, because
# ctest only sees tests of folders added after enable_testing(). Debian's /usr/bin/python3 by
# default: its python3-zmq, -protobuf, -pandas and -pytest are what deploy/install-deps.sh
# installs (a pyenv or conda python3 first on PATH has none of them).
set(MENISCUS_PYTHON /usr/bin/python3 CACHE FILEPATH
  "Python of the Python client's tests (with pyzmq, protobuf, pandas, pytest)")
if(NOT EXISTS ${MENISCUS_PYTHON})
  message(WARNING "no ${MENISCUS_PYTHON}: the Python client's tests are left out")
  return()
endif()

set(package ${PROJECT_SOURCE_DIR}/clients/python)
set(venv ${CMAKE_CURRENT_BINARY_DIR}/venv)
set(pytest_options -q -p no:cacheprovider)  # no .pytest_cache in the source tree
# --noconftest: the fixtures import the package, which this Python does not have.
add_test(NAME python_package_installs
  COMMAND ${MENISCUS_PYTHON} -m pytest ${pytest_options} --noconftest tests/test_install.py
  WORKING_DIRECTORY ${package})
set_tests_properties(python_package_installs PROPERTIES LABELS python TIMEOUT 300
  FIXTURES_SETUP meniscus_python_venv ENVIRONMENT "MENISCUS_PYTHON_VENV=${venv}")

# Through `cmake -E env`: the venv's python does not exist until the first test has made it.
add_test(NAME python_client
  COMMAND ${CMAKE_COMMAND} -E env MENISCUS_BUILD_DIR=${PROJECT_BINARY_DIR}
    ${venv}/bin/python -m pytest ${pytest_options} tests --ignore=tests/test_install.py
  WORKING_DIRECTORY ${package})
set_tests_properties(python_client PROPERTIES LABELS python TIMEOUT 300
  FIXTURES_REQUIRED meniscus_python_venv)
