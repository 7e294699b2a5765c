# CPack: `cpack -G DEB` in the build folder makes pfslam_<version>_<arch>.deb with
# both executables, the desktop entry, icon, metainfo and presets.
set(CPACK_PACKAGE_NAME "pfslam")
set(CPACK_PACKAGE_VENDOR "PF-SLAM Workbench developers")
set(CPACK_PACKAGE_CONTACT "pfslam developers <pfslam@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
include(CPack)
