# The web GUI (docs/gui.md): built by npm and esbuild into share/grasp/web, which graspd and `grasp view` serve. The
# build needs the npm registry once per lockfile; without it the GUI is skipped with a message, never the C++ build.
set(GRASP_WEB_DIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/grasp/web)
file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web-gui.stamp
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/build-web-gui.sh ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/npm
          ${GRASP_WEB_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/web-gui.stamp
  DEPENDS ${web_sources} package.json package-lock.json build.mjs ${PROJECT_SOURCE_DIR}/scripts/build-web-gui.sh
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Building the web GUI (npm ci, esbuild)"
  VERBATIM)
add_custom_target(web_gui ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/web-gui.stamp)
install(DIRECTORY ${GRASP_WEB_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/grasp/web OPTIONAL)

# The browser tests: playwright-core driving Debian's Chromium headless (WebGL through SwiftShader). They skip (exit
# 77) with a message when the GUI, playwright-core or Chromium is missing.
if(GRASP_BUILD_TESTS)
  find_program(GRASP_NODE node)
  if(GRASP_NODE)
    set(browser_environment
        GRASP_BIN_DIR=${PROJECT_BINARY_DIR}/bin GRASP_WEB_DIR=${GRASP_WEB_DIR}
        GRASP_WEB_MODULES=${CMAKE_CURRENT_BINARY_DIR}/npm/node_modules
        GRASP_SCREENSHOT_DIR=${PROJECT_BINARY_DIR}/screenshots)
    foreach(test demo_gui view_gui)
      add_test(NAME web_gui.${test} COMMAND ${GRASP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/${test}_test.mjs)
      # RUN_SERIAL: the software rasteriser takes every core, and timing-bound tests beside it (the conformance
      # suite's per-check timeouts) failed under the sanitizers.
      set_tests_properties(web_gui.${test} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE
                                                      ENVIRONMENT "${browser_environment}")
    endforeach()
    # No browser: the GUI's readers against what the C++ writes (grasp view's answers).
    add_test(NAME web_gui.candidate_reader COMMAND ${GRASP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/candidate_reader_test.mjs)
    set_tests_properties(web_gui.candidate_reader PROPERTIES TIMEOUT 120 ENVIRONMENT "${browser_environment}")
  else()
    message(STATUS "web GUI: node not found, the browser tests are not registered")
  endif()
endif()
