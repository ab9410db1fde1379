# install(): the libraries, their headers, the CLI, the shipped data, and the
# two ways to find the library (pkg-config: loadhq.pc, loadhq-plot.pc; CMake:
# find_package(loadhq) with loadhq::loadhq and loadhq::plot).
include(CMakePackageConfigHelpers)
set(LOADHQ_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/loadhq)

install(TARGETS loadhq loadhq_plot EXPORT loadhqTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS loadhq_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/loadhq DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
# The manual page and the bash completion (generated at build time:
# CMakeLists.txt, loadhq_completion), where man(1) and bash-completion look.
install(FILES docs/loadhq.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${LOADHQ_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME loadhq)
# PREFIX/share/loadhq/data: where the installed CLI looks (cli/datadir.c).
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/loadhq/data
  FILES_MATCHING PATTERN "*.yaml")

install(EXPORT loadhqTargets NAMESPACE loadhq:: DESTINATION ${LOADHQ_CMAKEDIR})
configure_package_config_file(cmake/loadhqConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/loadhqConfig.cmake INSTALL_DESTINATION ${LOADHQ_CMAKEDIR})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/loadhqConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/loadhqConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/loadhqConfigVersion.cmake
  DESTINATION ${LOADHQ_CMAKEDIR})

# The .pc files are written at install time, so that they name the prefix
# actually installed to (cmake --install build --prefix P), not the one
# configured.  A prefix outside the loader's default paths also gets an
# rpath in Libs, so that `cc x.c $(pkg-config --cflags --libs loadhq)` runs
# as built.
set(lhq_pcdir ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig)
install(CODE "
  get_filename_component(prefix \"\${CMAKE_INSTALL_PREFIX}\" ABSOLUTE)
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(LHQ_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(LHQ_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(LHQ_RPATH \"-Wl,-rpath,\\\${libdir} \")
  if(prefix MATCHES \"^/(usr(/local)?)?/?$\")
    set(LHQ_RPATH \"\")
  endif()
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/loadhq.pc.in\" \"${lhq_pcdir}/loadhq.pc\" @ONLY)
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/loadhq-plot.pc.in\" \"${lhq_pcdir}/loadhq-plot.pc\" @ONLY)
")
install(FILES ${lhq_pcdir}/loadhq.pc ${lhq_pcdir}/loadhq-plot.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
