# Qt 6 widgets of the desktop application. VTK stays private (pimpl in LineView3D).
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# DXF export: Debian's dxflib (pkg-config "dxflib"), private to this library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
# Video export of the animation: FFmpeg's libraries (libavcodec-dev, libavformat-dev, libswscale-dev).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# The rooms of ui/ (docs/dev/ARCHITECTURE.md): the main window, the editors, the results (charts,
# statistics, assessment), the 3D and elevation views with their exports, the report and DXF,
# the Study page and the Compare page. Headers are included by their bare names.
set(UI_ROOMS window editor results views report study compare)
set(UI_SOURCES)
set(UI_INCLUDE_DIRS)
foreach(room IN LISTS UI_ROOMS)
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.h)
  list(APPEND UI_SOURCES ${room_sources})
  list(APPEND UI_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/${room})
endforeach()
add_library(catenary_ui STATIC ${UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/catenary.qrc)
add_library(Catenary::ui ALIAS catenary_ui)
target_include_directories(catenary_ui PUBLIC ${UI_INCLUDE_DIRS})
target_compile_features(catenary_ui PUBLIC cxx_std_20) # public headers use C++20
target_link_libraries(catenary_ui
  PUBLIC Catenary::core Qt6::Widgets Qt6::Gui Qt6::OpenGLWidgets Qt6::Charts
  PRIVATE catenary_warnings Qt6::OpenGL Qt6::Concurrent PkgConfig::DXFLIB PkgConfig::FFMPEG ${VTK_LIBRARIES})
target_compile_definitions(catenary_ui PRIVATE
  CATENARY_SOURCE_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
  CATENARY_INSTALL_SAMPLES_SUFFIX="share/catenary-studio/samples"
  QT_NO_KEYWORDS)
vtk_module_autoinit(TARGETS catenary_ui MODULES ${VTK_LIBRARIES})
