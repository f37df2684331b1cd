# The Python modules (pybind11, Debian's pybind11-dev), built into BUILD/python:
#   PYTHONPATH=BUILD/python /usr/bin/python3 -c "import MatterSim"
# Debian's interpreter, not the first python3 on PATH, which may lack Debian's packages.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# The compatibility layer as a library of its own, so the module file stays bindings only.
add_library(emnav_python_mattersim STATIC mattersim_simulator.cpp)
target_include_directories(emnav_python_mattersim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(emnav_python_mattersim PUBLIC emnav_sim_nav emnav_assets)

pybind11_add_module(MatterSim mattersim_module.cpp)
target_link_libraries(MatterSim PRIVATE emnav_python_mattersim)
set_target_properties(MatterSim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

pybind11_add_module(emnav_python emnav_module.cpp emnav_scene_bindings.cpp emnav_simulator_bindings.cpp
                    emnav_motion_bindings.cpp emnav_eval_bindings.cpp)
target_link_libraries(emnav_python PRIVATE emnav_sim_nav emnav_sim_eval emnav_sim_tasks emnav_render emnav_assets)
set_target_properties(emnav_python PROPERTIES OUTPUT_NAME emnav LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# The policy (LibTorch), apart so that `import emnav` loads no LibTorch; not in a build
# without the agent (-DEMNAV_WITH_AGENT=OFF).
if(TARGET emnav_agent)
  pybind11_add_module(emnav_agent_python emnav_agent_module.cpp)
  target_link_libraries(emnav_agent_python PRIVATE emnav_agent)
  set_target_properties(emnav_agent_python PROPERTIES OUTPUT_NAME emnav_agent LIBRARY_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/python)
endif()
# For the pytest suites' test (tests/CMakeLists.txt), a scope FindPython3's variables miss.
set(EMNAV_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the modules are built for")
