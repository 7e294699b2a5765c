# The layer rule of DESIGN.md over the #include lines and the link graph (a script:
# scripts/check_layers.py; this test also plants violations and expects them named).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.py
         ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(test_layers PROPERTIES LABELS core TIMEOUT 120)
