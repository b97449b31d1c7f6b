# The Python module icub_forcesim (pybind11): built into build/python/icub_forcesim/, importable
# with PYTHONPATH=build/python. Debian's python3 (/usr/bin first: a pyenv or conda python3 on PATH
# lacks Debian's numpy), pybind11-dev and python3-numpy.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(icub_forcesim_core MODULE bindings/module.cc bindings/frames.cc bindings/estimator.cc)
set_target_properties(icub_forcesim_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/icub_forcesim)
target_include_directories(icub_forcesim_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(icub_forcesim_core PRIVATE forcesim::app forcesim::offline forcesim::session forcesim::scenario_config
  forcesim::robot)
# the package's Python files beside the module
foreach(file __init__.py runs.py)
  configure_file(icub_forcesim/${file} ${PROJECT_BINARY_DIR}/python/icub_forcesim/${file} COPYONLY)
endforeach()

# Installed as Debian installs its own modules: <prefix>/lib/python3/dist-packages/icub_forcesim/
# (the module finds the data four folders up: <prefix>/share/icub_forcesim/).
set(FORCESIM_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/icub_forcesim)
install(TARGETS icub_forcesim_core LIBRARY DESTINATION ${FORCESIM_INSTALL_PYTHONDIR})
install(FILES icub_forcesim/__init__.py icub_forcesim/runs.py DESTINATION ${FORCESIM_INSTALL_PYTHONDIR})
