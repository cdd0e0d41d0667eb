# The Python module: `import variplan`, pybind11 over the core (run/ProjectRuns, studies), NumPy
# arrays in and out. Debian's python3 (/usr/bin/python3) is the one python3-numpy and pybind11-dev
# belong to; another interpreter first on PATH (pyenv) would lack NumPy, so Debian's is asked for
# unless Python3_EXECUTABLE names one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(WARNING "The Python module is not built: it needs pybind11-dev, python3-dev and python3-numpy "
                  "(apt-get install pybind11-dev python3-dev python3-numpy; setup.sh installs them)")
  set(VARIPLAN_PYTHON_MODULE_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(VARIPLAN_PYTHON_MODULE_BUILT ON PARENT_SCOPE)
set(VARIPLAN_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
# The module is built for this Python only (its ABI): the package recommends it.
math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
set(VARIPLAN_PYTHON_VERSION ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR} PARENT_SCOPE)
set(VARIPLAN_PYTHON_NEXT_VERSION ${Python3_VERSION_MAJOR}.${next_minor} PARENT_SCOPE)

# NO_EXTRAS: no link-time optimisation of the module's sources (minutes on two cores for no
# measurable gain: the work is in the core), and no stripping, so the sanitizer builds keep symbols.
pybind11_add_module(variplan_python MODULE NO_EXTRAS
    module.cpp
    Bindings.h
    BlockingCall.h BlockingCall.cpp
    PythonValues.h PythonValues.cpp
    ProjectBindings.cpp
    IkBindings.cpp
    PlanBindings.cpp
    StudyBindings.cpp
)
set_target_properties(variplan_python PROPERTIES OUTPUT_NAME variplan CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# QT_NO_KEYWORDS: Python.h names a struct member "slots", which is a macro of Qt's otherwise.
target_compile_definitions(variplan_python PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}" QT_NO_KEYWORDS)
target_link_libraries(variplan_python PRIVATE variplan_core variplan_warnings)

# Debian's python3 looks in lib/python3/dist-packages under /usr (the .deb) and in
# lib/python3.X/dist-packages under /usr/local; the folder is a cache variable for other layouts.
set(VARIPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module is installed, relative to the prefix")
install(TARGETS variplan_python LIBRARY DESTINATION ${VARIPLAN_PYTHON_INSTALL_DIR})
