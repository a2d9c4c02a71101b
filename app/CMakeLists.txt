find_package(CLI11 REQUIRED)
add_executable(catenary-cli cli/main.cpp cli/Commands.cpp)
target_link_libraries(catenary-cli PRIVATE Catenary::core catenary_warnings CLI11::CLI11)
install(TARGETS catenary-cli RUNTIME DESTINATION bin)
