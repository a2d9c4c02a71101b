# The Qt-free, VTK-free solver library.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(catenary_core STATIC ${CORE_SOURCES})
add_library(Catenary::core ALIAS catenary_core)
target_include_directories(catenary_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catenary_core
  PUBLIC Eigen3::Eigen
  PRIVATE catenary_warnings nlohmann_json::nlohmann_json LAPACK::LAPACK Threads::Threads)
if(CATENARY_OPENMP)
  target_link_libraries(catenary_core PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(catenary_core PRIVATE CATENARY_HAVE_OPENMP=1)
endif()
target_compile_definitions(catenary_core PUBLIC CATENARY_VERSION="${PROJECT_VERSION}")
set_target_properties(catenary_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
