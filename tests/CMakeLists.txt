# One test executable per tests/test_<name>.cpp; tests/test_agent_*.cpp link the LibTorch agent.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(emnav_test_support STATIC ${_support} ${CMAKE_CURRENT_SOURCE_DIR}/support_dummy.cpp)
target_include_directories(emnav_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(emnav_test_support PUBLIC emnav_render GTest::gtest)
target_compile_definitions(emnav_test_support PUBLIC
  EMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMNAV_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  EMNAV_BINARY="$<TARGET_FILE:emnav>")
foreach(lib emnav_scenes emnav_sim emnav_agent_formats)
  if(TARGET ${lib})
    target_link_libraries(emnav_test_support PUBLIC ${lib})
  endif()
endforeach()
foreach(src ${_tests})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_agent" AND NOT TARGET emnav_agent)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE emnav_test_support GTest::gtest_main)
  if(name MATCHES "^test_agent")
    target_link_libraries(${name} PRIVATE emnav_agent)
  endif()
  add_dependencies(${name} emnav)
  # EMNAV_MESH_TRIAL: the mesh precheck's trial program (assets/mesh_precheck.h), which the
  # tests, not next to it, would otherwise go without.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "EMNAV_MESH_TRIAL=$<TARGET_FILE:emnav-mesh-trial>")
endforeach()

# The tree's structure (layering, file and function sizes, include cycles, LibTorch only in
# agent/), and that the check catches each in a tree made for the purpose.
add_test(NAME tree_layering COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-tree.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tree_check_catches_what_it_checks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_tree_selftest.sh ${PROJECT_SOURCE_DIR}/tools/check-tree.sh)
# The user documentation: README.md at most 200 lines, no history outside docs/results/, every
# link and image path resolving (tools/docs/check-docs.py).
add_test(NAME docs_check COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/docs/check-docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs_check_catches_what_it_checks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_check_selftest.sh ${PROJECT_SOURCE_DIR}/tools/docs/check-docs.py)
# EXPERIMENTS.md's tables are what the committed results file gives (`emnav experiment
# --update-doc`): every reported number recomputable.
if(TARGET emnav_agent)
  add_test(NAME experiments_doc
           COMMAND $<TARGET_FILE:emnav> experiment --update-doc ${PROJECT_SOURCE_DIR}/EXPERIMENTS.md --results
                   ${PROJECT_SOURCE_DIR}/docs/results/experiments/results.csv --check)
endif()
# The code follows .clang-format (tools/format.sh rewrites it; Debian's clang-format).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME tree_format COMMAND bash ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
endif()

# The Python modules' pytest suites (Debian's python3-pytest); they run `emnav` to make a
# small house and its graph, and use the real Matterport graphs when ../shared/data has them.
if(TARGET MatterSim)
  add_test(NAME python_modules
           COMMAND ${EMNAV_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tools/python/tests)
  set_tests_properties(python_modules PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:MatterSim>;EMNAV_BINARY=$<TARGET_FILE:emnav>;EMNAV_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
  # `pip install --no-build-isolation .` (pyproject.toml, tools/python/setup.py) into a venv,
  # reusing this build.
  add_test(NAME python_pip_install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tools/python/tests/pip_install_check.sh ${EMNAV_PYTHON}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 600)
endif()

# Crash safety (issue #22): a few kills of each pipeline command, then rerun or resume and
# compare with an uninterrupted run (tools/soak.py; its 50-kill runs are in README.md).
if(TARGET emnav_agent)
  set(_soak_python ${EMNAV_PYTHON})
  if(NOT _soak_python)
    set(_soak_python /usr/bin/python3)  # Debian's (json, subprocess only)
  endif()
  add_test(NAME soak_smoke
           COMMAND ${_soak_python} ${PROJECT_SOURCE_DIR}/tools/soak.py --kills 3 --commands gen-houses,graph,gen-tasks,features,train
                   --emnav $<TARGET_FILE:emnav> --work ${CMAKE_CURRENT_BINARY_DIR}/soak_smoke)
  set_tests_properties(soak_smoke PROPERTIES TIMEOUT 900)
endif()
