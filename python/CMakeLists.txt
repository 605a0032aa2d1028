# The Python package `sinav`: a pybind11 extension `sinav._sinav` over the C++ core plus the
# pure-Python Gymnasium-style wrapper (python/sinav/*.py). The build tree `<build>/python` is a
# ready-to-import package directory:  PYTHONPATH=<build>/python /usr/bin/python3 -c "import sinav"
# (see docs/python.md).

# Debian's interpreter by default (it has numpy, pytest and torch); -DPython3_EXECUTABLE=... to change.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the sinav module")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "sinav: Python3 development files or pybind11 not found; the Python module is skipped")
  return()
endif()

file(GLOB SINAV_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(_sinav MODULE NO_EXTRAS ${SINAV_PY_SOURCES})
target_link_libraries(_sinav PRIVATE sinav_core)
target_include_directories(_sinav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(yaml-cpp REQUIRED)
target_link_libraries(_sinav PRIVATE yaml-cpp)
# Optional parts: the module builds without them and reports what it has in sinav.features().
if(TARGET sinav_viz)
  target_link_libraries(_sinav PRIVATE sinav_viz)
  target_compile_definitions(_sinav PRIVATE SINAV_PY_HAS_VIZ=1)
endif()
if(TARGET sinav_rl)  # libtorch: the C++ model inference, for the model-parity test
  target_link_libraries(_sinav PRIVATE sinav_rl)
  target_compile_definitions(_sinav PRIVATE SINAV_PY_HAS_RL=1)
endif()
if(TARGET sinav_eval)
  target_link_libraries(_sinav PRIVATE sinav_eval)
  target_compile_definitions(_sinav PRIVATE SINAV_PY_HAS_EVAL=1)
endif()

set(SINAV_PY_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sinav)
set_target_properties(_sinav PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SINAV_PY_PACKAGE_DIR})

# Copy the pure-Python files next to the extension at build time (re-copied when they change).
file(GLOB SINAV_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sinav/*.py)
set(SINAV_PY_COPIED)
foreach(f ${SINAV_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SINAV_PY_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SINAV_PY_PACKAGE_DIR}/${name}
                     DEPENDS ${f} COMMENT "sinav python: ${name}" VERBATIM)
  list(APPEND SINAV_PY_COPIED ${SINAV_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(sinav_python_files ALL DEPENDS ${SINAV_PY_COPIED})
add_dependencies(_sinav sinav_python_files)

# `cmake --install` puts the package into Python's platform site-packages (or a given prefix).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                "import sysconfig; print(sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'))"
                OUTPUT_VARIABLE SINAV_PY_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS _sinav LIBRARY DESTINATION ${SINAV_PY_INSTALL_DIR}/sinav)
install(FILES ${SINAV_PY_FILES} DESTINATION ${SINAV_PY_INSTALL_DIR}/sinav)
