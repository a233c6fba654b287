# cmake --install build --prefix P:
#   P/include/rfem/*.hpp            the solver's public headers
#   P/lib/librfem_{core,scene,solver}.a (and librfem_studies.a when there is one)
#   P/lib/cmake/rfem/               the CMake package: find_package(rfem 0.1) gives rfem::solver
#   P/bin/rfem, P/bin/rfem-graphics, P/bin/rfem-sweep the executables (rfem execs the other two beside it)
#   P/share/rfem/scenes/*.toml      the scenes
#   P/share/rfem/assets/            what rfem-graphics loads at run time (found as ../share/rfem/assets)
# Included at the end of CMakeLists.txt, when every target exists.
include(CMakePackageConfigHelpers)
set(RFEM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rfem)

install(TARGETS rfem_core rfem_scene rfem_solver EXPORT rfemTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/solver/include/rfem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT rfemTargets NAMESPACE rfem:: DESTINATION ${RFEM_INSTALL_CMAKEDIR})

# The studies library (studies/), when there is one: an export of its own, which
# rfemConfig.cmake includes when it was installed. What it links must be exported too (rfem_solver
# is; link rfem_warnings as $<BUILD_INTERFACE:rfem_warnings>), and its public headers installed
# beside it.
if(TARGET rfem_studies)
  set_target_properties(rfem_studies PROPERTIES EXPORT_NAME studies)
  install(TARGETS rfem_studies EXPORT rfemStudiesTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/studies/include/rfem/studies DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rfem
          FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT rfemStudiesTargets NAMESPACE rfem:: DESTINATION ${RFEM_INSTALL_CMAKEDIR})
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rfemConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rfemConfig.cmake
                              INSTALL_DESTINATION ${RFEM_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API, so 0.1 accepts 0.1.y only
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rfemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rfemConfig.cmake ${PROJECT_BINARY_DIR}/rfemConfigVersion.cmake
        DESTINATION ${RFEM_INSTALL_CMAKEDIR})

foreach(_exe rfem rfem-graphics rfem-sweep)
  if(TARGET ${_exe})
    install(TARGETS ${_exe} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rfem/scenes
        FILES_MATCHING PATTERN "*.toml")
if(TARGET rfem-graphics)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rfem/assets)
endif()
