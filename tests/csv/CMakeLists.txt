# Every CSV of catenary-cli read back with Python's csv module, on a model whose names hold
# commas, double quotes and line breaks (run, static and sweep outputs).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME csv.read-back
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check-csv-outputs.py $<TARGET_FILE:catenary-cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/odd-names.json ${CMAKE_CURRENT_BINARY_DIR}/csv-read-back)
set_tests_properties(csv.read-back PROPERTIES LABELS unit TIMEOUT 120)
