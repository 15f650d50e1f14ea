# Plugins that misbehave on purpose, one way each, built only for tests: the conformance suite and the catalog
# must report every one with the right reason and carry on.
set(GRASP_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(broken_plugins)
foreach(kind crash_in_entry abort_at_load hang_at_load hang_in_create null_entry future_abi throws_through_boundary
             writes_past_output leaks_per_instance no_entry factory_for_any_id version_not_semver duplicate_ids
             default_outside_schema creates_any_id accepts_wrong_type fails_valid_config position_dependent
             not_reentrant)
  grasp_add_plugin(broken_${kind} SOURCES ${kind}.cpp NO_INSTALL)
  list(APPEND broken_plugins broken_${kind})
endforeach()
# Two faults grasp_add_plugin prevents (an unresolved symbol, an extra export), so these are linked by hand.
foreach(kind missing_symbol extra_export)
  add_library(broken_${kind} MODULE ${kind}.cpp)
  target_link_libraries(broken_${kind} PRIVATE GraspPlanner::sdk)
  set_target_properties(broken_${kind} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  list(APPEND broken_plugins broken_${kind})
endforeach()
# What the tests that use them depend on: every one, so a new fixture cannot be forgotten in a list.
add_custom_target(broken_plugins DEPENDS ${broken_plugins})
set(GRASP_BROKEN_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
