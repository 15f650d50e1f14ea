# grasp_add_plugin(<target> SOURCES <files>... [LINK <libraries>...] [NO_INSTALL])
#
# Builds a plugin library that exports only grasp_plugin_entry (hidden visibility plus a version script) and
# resolves every symbol at link time (-z defs). Used in-tree and, through find_package(GraspPlanner), by
# third-party plugins. In-tree plugins land in the build tree's plugin folder and install beside `grasp`.
function(grasp_add_plugin target)
  cmake_parse_arguments(PLUGIN "NO_INSTALL" "" "SOURCES;LINK" ${ARGN})
  add_library(${target} MODULE ${PLUGIN_SOURCES})
  target_link_libraries(${target} PRIVATE GraspPlanner::sdk ${PLUGIN_LINK})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE "LINKER:--version-script=${GRASP_PLUGIN_VERSION_SCRIPT}" "LINKER:-z,defs")
  if(DEFINED GRASP_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRASP_PLUGIN_OUTPUT_DIRECTORY})
  endif()
  if(NOT PLUGIN_NO_INSTALL)
    set_property(GLOBAL APPEND PROPERTY GRASP_INSTALLED_PLUGINS ${target})
    if(DEFINED GRASP_PLUGIN_INSTALL_DIR)
      install(TARGETS ${target} LIBRARY DESTINATION ${GRASP_PLUGIN_INSTALL_DIR})
    else()
      install(TARGETS ${target} LIBRARY DESTINATION lib/grasp/plugins)
    endif()
  endif()
endfunction()
