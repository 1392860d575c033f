# Install rules and the CMake package config, so that another project can
#   find_package(Symmetry_axis_correspondence) and link CGAL::Symmetry_axis_correspondence.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SYMAXIS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Symmetry_axis_correspondence")

install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS Symmetry_axis_correspondence EXPORT Symmetry_axis_correspondenceTargets)
install(EXPORT Symmetry_axis_correspondenceTargets
        NAMESPACE CGAL::
        DESTINATION "${SYMAXIS_CMAKE_DIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/Symmetry_axis_correspondenceConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/Symmetry_axis_correspondenceConfig.cmake"
  INSTALL_DESTINATION "${SYMAXIS_CMAKE_DIR}")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/Symmetry_axis_correspondenceConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/Symmetry_axis_correspondenceConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/Symmetry_axis_correspondenceConfigVersion.cmake"
  DESTINATION "${SYMAXIS_CMAKE_DIR}")
install(FILES LICENSE.md README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
