# Presets, icon, desktop entry and AppStream metainfo; the presets are also compiled
# into pfslam_resources (Qt resource) for the GUI, and installed for the CLI.
if(PFSLAM_BUILD_GUI)
  qt_add_library(pfslam_resources STATIC)
  qt_add_resources(pfslam_resources "pfslam_resources" PREFIX "/" FILES
    icons/pfslam.svg)
endif()

install(DIRECTORY presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pfslam/presets
        FILES_MATCHING PATTERN "*.json")
install(FILES pfslam-workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/pfslam.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME pfslam-workbench.svg)
install(FILES org.pfslam.Workbench.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES sweep.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/pfslam)
install(DIRECTORY sweeps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pfslam/sweeps
        FILES_MATCHING PATTERN "*.json")
