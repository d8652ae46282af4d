# The Python module fsq (docs/python.md): the extension fsq._fsq over fsq.hpp and the particle
# library, and the package python/fsq/ around it. Both are laid out in the build tree as they are
# installed (<build>/python/fsq/), so that PYTHONPATH=<build>/python imports the module built.
#
# The module is built for Debian's /usr/bin/python3 when it exists: that is the interpreter
# python3-numpy, python3-pytest and python3-pybind11 install into, while the python3 first on
# PATH may be another one without them (a pyenv). Python_EXECUTABLE overrides it.
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# an extension module is a shared object: what it links must be position independent
set_target_properties(fsq fsq_sph fsq_particles PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(fsq_python MODULE NO_EXTRAS  # no LTO: the libraries it links have none
  src/module.cpp
  src/errors.cpp
  src/arrays.cpp
  src/json.cpp
  src/evaluate.cpp
  src/particles.cpp
)
set_target_properties(fsq_python PROPERTIES OUTPUT_NAME _fsq
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/fsq)
target_link_libraries(fsq_python PRIVATE fsq fsq_particles fsq_warnings)
# the static libraries' symbols stay inside the module: bound directly rather than through the
# PLT as interposable exports, and never clashing with another extension's copy of them
target_link_options(fsq_python PRIVATE -Wl,--exclude-libs,ALL)
foreach(file __init__.py snapshots.py)
  configure_file(fsq/${file} ${PROJECT_BINARY_DIR}/python/fsq/${file} COPYONLY)
endforeach()

set(FSQ_PYTHON_INSTALL_DIR lib/python3/dist-packages/fsq CACHE PATH
    "Where cmake --install puts the Python package, relative to the prefix")
# installed when built: an install after building only the C++ targets (docs/library.md) skips it
install(CODE "
  if(EXISTS \"$<TARGET_FILE:fsq_python>\")
    file(INSTALL \"$<TARGET_FILE:fsq_python>\" \"${CMAKE_CURRENT_SOURCE_DIR}/fsq/__init__.py\"
                 \"${CMAKE_CURRENT_SOURCE_DIR}/fsq/snapshots.py\"
         DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${FSQ_PYTHON_INSTALL_DIR}\")
  else()
    message(STATUS \"Skipping the Python module fsq: the target fsq_python is not built\")
  endif()")

if(FSQ_BUILD_TESTS)
  # the pytest suite and the examples, with the interpreter the module is built for; no
  # __pycache__ or .pytest_cache is written into the source tree
  set(env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
      FSQ_BINARY=$<TARGET_FILE:fsq-cli> FSQ_SOURCE_DIR=${PROJECT_SOURCE_DIR})
  add_test(NAME Python.Module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME Python.CheckGradientExample
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/check_gradient.py)
  add_test(NAME Python.ConvergenceCiExample
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/convergence_ci.py)
  # the Dask cross-check on 10^4 particles, bit-identical to one process (it exits 1 otherwise)
  add_test(NAME Python.DaskCrosscheckExample
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/dask_crosscheck.py
                   --particles 10000 --chunks 16 --check)
  add_test(NAME Python.ErrorSplitExample
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/error_split.py
                   ${CMAKE_CURRENT_BINARY_DIR}/error_split.png)
  set_tests_properties(Python.Module Python.CheckGradientExample Python.ConvergenceCiExample
                       Python.DaskCrosscheckExample Python.ErrorSplitExample
                       PROPERTIES ENVIRONMENT "${env}" TIMEOUT 300)
endif()
