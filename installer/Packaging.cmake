# Installable release: data files, man pages, desktop integration and the CPack configuration
# (Debian package and .tar.gz). Included at the end of the top-level CMakeLists.txt, so
# the executables' install rules (app/) are already in place.
#
#   cpack -G DEB    # catenary-studio_<version>-1_<arch>.deb
#   cpack -G TGZ    # catenary-studio-<version>-linux-<arch>.tar.gz (relocatable)

set(CATENARY_DATA_DIR share/catenary-studio)

# ---- Data ----
# The CLI and the GUI look for <exe>/../share/catenary-studio/{ranges,criteria,samples}: keep this layout.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ranges/ DESTINATION ${CATENARY_DATA_DIR}/ranges
  FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/criteria/ DESTINATION ${CATENARY_DATA_DIR}/criteria
  FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/schema/ DESTINATION ${CATENARY_DATA_DIR}/schema
  FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION ${CATENARY_DATA_DIR}/samples
  FILES_MATCHING PATTERN "*.json")
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
  ${CMAKE_CURRENT_LIST_DIR}/copyright
  DESTINATION share/doc/catenary-studio)

# ---- Compressed documentation: man pages and changelogs ----
# gzip -9n: best compression, no file name or time stamp in the header (Debian policy 12.3),
# so the same sources always give the same files.
find_program(CATENARY_GZIP gzip REQUIRED)
mark_as_advanced(CATENARY_GZIP)
set(catenary_gz_dir ${PROJECT_BINARY_DIR}/installer)
set(catenary_gz_files "")
function(catenary_gzip source output)
  add_custom_command(OUTPUT ${catenary_gz_dir}/${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${catenary_gz_dir}
    COMMAND ${CATENARY_GZIP} -9n -c ${source} > ${catenary_gz_dir}/${output}
    DEPENDS ${source} VERBATIM)
  set(catenary_gz_files ${catenary_gz_files} ${catenary_gz_dir}/${output} PARENT_SCOPE)
endfunction()

set(catenary_man_pages catenary-cli)
if(CATENARY_BUILD_GUI)
  list(APPEND catenary_man_pages catenary-studio)
endif()
foreach(page IN LISTS catenary_man_pages)
  catenary_gzip(${CMAKE_CURRENT_LIST_DIR}/man/${page}.1 ${page}.1.gz)
  install(FILES ${catenary_gz_dir}/${page}.1.gz DESTINATION share/man/man1)
endforeach()
catenary_gzip(${PROJECT_SOURCE_DIR}/CHANGELOG.md changelog.gz)
install(FILES ${catenary_gz_dir}/changelog.gz DESTINATION share/doc/catenary-studio)

# ---- Desktop integration (only meaningful with the GUI) ----
if(CATENARY_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/catenary-studio.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/org.catenarystudio.CatenaryStudio.metainfo.xml
    DESTINATION share/metainfo)
  # The desktop entry says Icon=catenary-studio; the PNG is app.svg rendered at 256 px
  # (rsvg-convert -w 256 -h 256 app.svg) for launchers that do not read SVG.
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/app.svg
    DESTINATION share/icons/hicolor/scalable/apps RENAME catenary-studio.svg)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/catenary-studio-256.png
    DESTINATION share/icons/hicolor/256x256/apps RENAME catenary-studio.png)
endif()

# ---- Package metadata ----
set(CPACK_PACKAGE_NAME catenary-studio)
set(CPACK_PACKAGE_VENDOR "Catenary Studio")
set(CPACK_PACKAGE_CONTACT "Catenary Studio maintainers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Debian shows the description as typed: lines under 80 columns, a blank line between paragraphs.
set(CPACK_PACKAGE_DESCRIPTION
  "Catenary Studio computes the static shape of an overhead contact line
(large-displacement cable statics with dropper form-finding), runs
pantographs through it at speed (finite-element dynamics with penalty
contact and dropper slackening) and reports the contact-force statistics
that EN 50318 and EN 50367 ask for.\n\n")
if(CATENARY_BUILD_GUI)
  string(APPEND CPACK_PACKAGE_DESCRIPTION
    "This package contains the desktop application (catenary-studio), the
command-line tool (catenary-cli), sample models, the EN 50318 reference
ranges and the EN 50367 design criteria.")
else()
  string(APPEND CPACK_PACKAGE_DESCRIPTION
    "This package contains the command-line tool (catenary-cli), sample models,
the EN 50318 reference ranges and the EN 50367 design criteria.")
endif()
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_RESOURCE_FILE_README ${PROJECT_SOURCE_DIR}/README.md)
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_CHECKSUM SHA256)
string(TOLOWER "${CMAKE_SYSTEM_NAME}-${CMAKE_SYSTEM_PROCESSOR}" catenary_platform)
set(CPACK_PACKAGE_FILE_NAME ${CPACK_PACKAGE_NAME}-${CPACK_PACKAGE_VERSION}-${catenary_platform})

# ---- Debian ----
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
# Debian policy wants "Name <address>" here, and the trailer of changelog.Debian is made from
# it: a release build passes one (lintian reports malformed-contact and a malformed changelog
# trailer until then).
set(CATENARY_PACKAGE_MAINTAINER "Catenary Studio maintainers" CACHE STRING "Maintainer field of the .deb")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CATENARY_PACKAGE_MAINTAINER}")
if(NOT CATENARY_PACKAGE_MAINTAINER MATCHES "<[^<>@ ]+@[^<>@ ]+>$")
  message(STATUS "CATENARY_PACKAGE_MAINTAINER has no <address>: fine for local packages, not for a release")
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# The Debian changelog every package carries: one entry for this release (its date from
# SOURCE_DATE_EPOCH when set, else today).
string(TIMESTAMP CATENARY_CHANGELOG_DATE "%a, %d %b %Y 00:00:00 +0000" UTC)
configure_file(${CMAKE_CURRENT_LIST_DIR}/changelog.Debian.in ${catenary_gz_dir}/changelog.Debian @ONLY)
catenary_gzip(${catenary_gz_dir}/changelog.Debian changelog.Debian.gz)
install(FILES ${catenary_gz_dir}/changelog.Debian.gz DESTINATION share/doc/catenary-studio)
# Lintian tags that do not apply to a package distributed outside the Debian archive.
install(FILES ${CMAKE_CURRENT_LIST_DIR}/lintian-overrides DESTINATION share/lintian/overrides
  RENAME catenary-studio)
add_custom_target(catenary_compressed_docs ALL DEPENDS ${catenary_gz_files})

# Runtime dependencies: dpkg-shlibdeps (dpkg-dev) derives them from the linked libraries, with
# the versions the build saw. Without it, fall back to the Debian 12 names of those libraries.
find_program(CATENARY_DPKG_SHLIBDEPS dpkg-shlibdeps)
mark_as_advanced(CATENARY_DPKG_SHLIBDEPS)
set(catenary_depends "")
if(CATENARY_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "dpkg-shlibdeps not found: the .deb gets a fixed Debian 12 dependency list")
  list(APPEND catenary_depends "libc6" "libstdc++6" "libgcc-s1" "libgomp1" "libfftw3-double3"
    "libliquid1")
  if(CATENARY_BUILD_GUI)
    list(APPEND catenary_depends "libqt6core6" "libqt6gui6" "libqt6widgets6" "libqt6charts6"
      "libqt6opengl6" "libqt6openglwidgets6" "libvtk9.1" "libdxflib3" "libavformat59" "libavcodec59"
      "libavutil57" "libswscale6")
  endif()
endif()
if(CATENARY_BUILD_GUI)
  # Loaded as plugins, so invisible to dpkg-shlibdeps: the SVG icon engine (every icon is SVG).
  # The xcb and offscreen platform plugins come with libqt6gui6, Mesa's drivers with the VTK and
  # OpenGL libraries; recommended are the other platform plugins and the software OpenGL driver
  # for machines without one.
  list(APPEND catenary_depends "libqt6svg6")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-qpa-plugins, libgl1-mesa-dri")
endif()
list(JOIN catenary_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)

include(CPack)
