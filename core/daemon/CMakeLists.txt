# graspd's engine: the teaching session, the tool link, the localisers and the API's endpoints on one Asio event
# loop (the HTTP layer itself is grasp_web).
grasp_add_component(daemon
  SOURCES src/config.cpp src/daemon.cpp src/localiser.cpp src/localisation_editor.cpp src/data_folders.cpp
          src/request_codec.cpp src/session_phase.cpp src/teaching_session.cpp
  PUBLIC grasp_plugins grasp_selection grasp_teaching grasp_tool_link grasp_web nlohmann_json::nlohmann_json
         Boost::headers
  PRIVATE grasp_config grasp_dataset grasp_geometry grasp_util Threads::Threads)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(daemon SOURCES tests/api_routes_test.cpp tests/config_test.cpp tests/data_folders_test.cpp
                                          tests/request_codec_test.cpp tests/session_events_test.cpp tests/session_phase_test.cpp
                                          tests/localisation_editor_test.cpp tests/teaching_session_test.cpp
    LINK grasp_test_support grasp_config
    DEPENDS grasp-plugin-probe grasp_localisation_static_pose grasp_localisation_stereo_tracker_tcp)
endif()
