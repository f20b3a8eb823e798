# Installs omnitopo as a CMake package: libraries as omnitopo:: targets (omnitopoConfig.cmake with a version
# file), public headers under include/omnitopo/, the `omnitopo` tool, and data/ under share/omnitopo; and
# describes the Debian package `cpack -G DEB` makes of it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries a consumer links, as omnitopo::<name> (ALIAS in this build, exported from the install).
set(OMNITOPO_LIBRARIES core trajectory atsp trajopt ompl_front local planner sim perception)
set(OMNITOPO_BUNDLES solvers)
# The source folders whose headers are public.
set(OMNITOPO_HEADER_FOLDERS core planner solvers sim perception)

function(omnitopo_export_libraries)
  set(installed "")
  foreach(name IN LISTS OMNITOPO_LIBRARIES OMNITOPO_BUNDLES)
    if(TARGET omnitopo_${name})
      add_library(omnitopo::${name} ALIAS omnitopo_${name})
      set_target_properties(omnitopo_${name} PROPERTIES EXPORT_NAME ${name})
      list(APPEND installed omnitopo_${name})
    endif()
  endforeach()
  install(TARGETS ${installed} EXPORT omnitopoTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  foreach(dir IN LISTS OMNITOPO_HEADER_FOLDERS)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omnitopo/${dir}
      FILES_MATCHING PATTERN "*.h")
  endforeach()
  install(EXPORT omnitopoTargets NAMESPACE omnitopo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitopo)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omnitopoConfig.cmake.in
    ${PROJECT_BINARY_DIR}/omnitopoConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitopo)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/omnitopoConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/omnitopoConfig.cmake ${PROJECT_BINARY_DIR}/omnitopoConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnitopo)
  if(TARGET omnitopo)
    install(TARGETS omnitopo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/omnitopo)
endfunction()

# The Debian package: the static libraries, headers and CMake package (a -dev package), the tool and its data.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME omnitopo)
set(CPACK_PACKAGE_VENDOR "omnitopo developers")
set(CPACK_PACKAGE_CONTACT "omnitopo developers <omnitopo-dev@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "UAV exploration on a sparse topological map: library, CLI and simulator")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries the tool links come from dpkg-shlibdeps; the -dev packages are what omnitopoConfig.cmake
# finds for a consumer of the static libraries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libeigen3-dev, libnlopt-cxx-dev, coinor-libipopt-dev, libompl-dev, libyaml-cpp-dev, libopencv-dev, pkg-config, cmake")
include(CPack)
