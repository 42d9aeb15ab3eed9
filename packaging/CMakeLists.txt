# Installation and the Debian package. Paths are GNUInstallDirs' (relative to the prefix), so
# the installed tree works under any prefix; the programs find share/vigil from bin/.
#   cmake --build --preset release && (cd build/release && cpack -G DEB)
# makes build/release/vigil_<version>_<arch>.deb; packaging/smoke-test.sh builds, checks
# (lintian, appstreamcli) and runs it from a scratch root.
include(GNUInstallDirs)
set(vigil_app_id org.vigilproject.Vigil)

# --- the programs and their shared files ------------------------------------------------
# Debian's hardening: the dynamic symbols bound at start and the relocations read-only
# (link options only: the objects and their build cache stay as they are).
set(vigil_programs vigil-cli)
if(TARGET vigil)
  list(APPEND vigil_programs vigil)
endif()
foreach(program ${vigil_programs})
  target_link_options(${program} PRIVATE -Wl,-z,relro -Wl,-z,now)
endforeach()
install(TARGETS ${vigil_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The French catalogue is compiled into vigil (qt_add_translations, :/i18n): nothing to find.
install(FILES ${PROJECT_SOURCE_DIR}/resources/object_tree.yml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/vigil)
# udev reads <prefix>/lib/udev/rules.d for /usr and /usr/local (not the multiarch libdir).
install(FILES udev/50-vigil-usbrelay.rules DESTINATION lib/udev/rules.d)

# --- desktop integration ------------------------------------------------------------------
install(FILES desktop/${vigil_app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/${vigil_app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES icons/${vigil_app_id}.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# PNG sizes rendered from the SVG at build time (rsvg-convert, packaging/install-deps.sh), and
# the gzipped man pages and changelog (gzip -n: no time stamp, reproducible).
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated_files)
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  foreach(size 16 32 48 64 128 256)
    set(png ${generated}/icons/${size}x${size}/${vigil_app_id}.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/icons/${size}x${size}
      COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${png}
              ${CMAKE_CURRENT_SOURCE_DIR}/icons/${vigil_app_id}.svg
      DEPENDS icons/${vigil_app_id}.svg VERBATIM)
    list(APPEND generated_files ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
else()
  message(WARNING "rsvg-convert not found (packaging/install-deps.sh installs it): "
                  "the package will have the SVG icon only")
endif()
foreach(page vigil.1 vigil-cli.1)
  add_custom_command(OUTPUT ${generated}/${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
    COMMAND sh -c "gzip -9n -c \"$1\" > \"$2\"" sh ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}
            ${generated}/${page}.gz
    DEPENDS man/${page} VERBATIM)
  list(APPEND generated_files ${generated}/${page}.gz)
  install(FILES ${generated}/${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()
add_custom_command(OUTPUT ${generated}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND sh -c "gzip -9n -c \"$1\" > \"$2\"" sh ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog
          ${generated}/changelog.gz
  DEPENDS debian/changelog VERBATIM)
list(APPEND generated_files ${generated}/changelog.gz)
add_custom_target(vigil_package_files ALL DEPENDS ${generated_files})

# --- documentation --------------------------------------------------------------------------
# The guides' screenshots, made by vigil itself (not committed; the package build makes them).
if(TARGET vigil)
  add_custom_target(docs
    COMMAND bash ${PROJECT_SOURCE_DIR}/docs/make-screenshots.sh $<TARGET_FILE:vigil>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DEPENDS vigil USES_TERMINAL
    COMMENT "docs/screenshots: the guides' pictures from vigil --screenshot")
endif()
set(docdir ${CMAKE_INSTALL_DATADIR}/doc/vigil)
install(FILES debian/copyright ${generated}/changelog.gz DESTINATION ${docdir})
file(GLOB vigil_guides CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${vigil_guides} DESTINATION ${docdir})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/screenshots DESTINATION ${docdir}
        FILES_MATCHING PATTERN "*.png")
install(CODE "
  file(GLOB shots \"${PROJECT_SOURCE_DIR}/docs/screenshots/*.png\")
  if(NOT shots)
    message(WARNING \"docs/screenshots has no pictures: the installed guides will show none. \"
                    \"Make them first: cmake --build . --target docs\")
  endif()")
install(FILES debian/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME vigil)

include(${CMAKE_CURRENT_SOURCE_DIR}/cpack_deb.cmake)
