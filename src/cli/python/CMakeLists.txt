# The Python module (TREMOR_PYTHON): the package tremor with its compiled part tremor._core, a
# front end beside the command line (it links io, studies and report as the command does).
# In the build tree the package is assembled in ${PROJECT_BINARY_DIR}/python/tremor, so that
# PYTHONPATH=<build>/python imports it; installed (component "python"), it goes to the
# interpreter's site-packages, TREMOR_PYTHON_INSTALL_DIR.
find_package(pybind11 2.10 CONFIG REQUIRED)

set(TREMOR_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/tremor)
pybind11_add_module(tremor_python MODULE NO_EXTRAS module.cpp model_bindings.cpp)
set_target_properties(tremor_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${TREMOR_PYTHON_PACKAGE})
target_link_libraries(tremor_python PRIVATE tremor::report tremor::io)
target_compile_definitions(tremor_python PRIVATE TREMOR_VERSION="${PROJECT_VERSION}")
target_compile_options(tremor_python PRIVATE -Wall -Wextra)

set(TREMOR_PYTHON_FILES __init__.py errors.py _core.pyi py.typed)
foreach(name IN LISTS TREMOR_PYTHON_FILES)
  configure_file(tremor/${name} ${TREMOR_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE _tremor_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TREMOR_PYTHON_INSTALL_DIR "${_tremor_site}" CACHE PATH "Where `cmake --install --component python` puts the package tremor")
install(TARGETS tremor_python LIBRARY DESTINATION ${TREMOR_PYTHON_INSTALL_DIR}/tremor COMPONENT python)
list(TRANSFORM TREMOR_PYTHON_FILES PREPEND tremor/)
install(FILES ${TREMOR_PYTHON_FILES} DESTINATION ${TREMOR_PYTHON_INSTALL_DIR}/tremor COMPONENT python)
