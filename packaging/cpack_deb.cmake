# CPack: `cpack -G DEB` in the build folder makes the `vigil` Debian package.
set(CPACK_PACKAGE_NAME vigil)
set(CPACK_PACKAGE_VENDOR "The Vigil developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CCTV operator workstation that tells a knife from an umbrella")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR})

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # vigil_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The Vigil developers <maintainers@vigil.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION video)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# The shared libraries' packages from dpkg-shlibdeps; what is loaded at run time by name
# (Qt's platform plugins) and what the maintainer scripts call (addgroup) by hand.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, adduser")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-dejavu-core")
# The extended description below the summary; CPack indents it and writes " ." for the dot.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Vigil is the operator's workstation of a CCTV control room. The operator
draws a rectangle around a suspicious item; two lights beside the camera
flash in turn, and Vigil recovers the item's surface normals (two-light
photometric stereo) and says whether it is a flat blade, a rounded folded
umbrella, or uncertain.
.
Around that core: vanishing points for camera calibration, colour clusters
and danger zone alarms, USB relay boards for the lights (udev rule for the
plugdev group), a tamper-evident incident log with review, evidence hold,
signed export and retention, and vigil-cli, every analysis as a headless
command. A built-in simulated station needs no camera.")
# postinst: the vigil group and /var/lib/vigil; postrm: keeps the incident databases.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_CURRENT_LIST_DIR}/debian/postinst ${CMAKE_CURRENT_LIST_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
