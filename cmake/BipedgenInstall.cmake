# Install rules and the package config, so that other projects can
#   find_package(bipedgen) and use bipedgen::models (the committed headers),
#   bipedgen::bipedgen (the generator) and bipedgen_generate().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(BIPEDGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bipedgen)

# the committed headers, as <bipedgen/paper_biped/*.hpp> (never the _plain twins: they are not committed)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*_plain.hpp" EXCLUDE)
install(FILES ${BIPEDGEN_BUNDLED_MODEL_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/bipedgen/models)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/generator/paper/printed_formulas.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/bipedgen/paper)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/cmake/BipedgenGenerate.cmake DESTINATION ${BIPEDGEN_CMAKE_DIR})
if(TARGET bipedgen)
  install(TARGETS bipedgen EXPORT bipedgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT bipedgenTargets NAMESPACE bipedgen:: DESTINATION ${BIPEDGEN_CMAKE_DIR})
endif()
install(TARGETS biped RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/bipedgenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/bipedgenConfig.cmake INSTALL_DESTINATION ${BIPEDGEN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bipedgenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bipedgenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/bipedgenConfigVersion.cmake
        DESTINATION ${BIPEDGEN_CMAKE_DIR})
