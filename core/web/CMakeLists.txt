# The web layer graspd and `grasp view` share: the HTTP API and its WebSocket event stream (Boost.Beast), the web
# GUI's static files, and what the GUI reads to draw a scene and its datasets.
grasp_add_component(web
  SOURCES src/event_hub.cpp src/gripper_drawing.cpp src/http_api.cpp src/http_client.cpp src/routes.cpp src/shared_files.cpp src/viewer_page.cpp
          src/viewer_endpoints.cpp src/web_assets.cpp
  PUBLIC grasp_dataset grasp_selection nlohmann_json::nlohmann_json Boost::headers spdlog::spdlog
  PRIVATE grasp_config grasp_geometry grasp_util Threads::Threads)
if(GRASP_BUILD_TESTS)
  grasp_add_component_test(web SOURCES tests/event_hub_test.cpp tests/http_api_test.cpp tests/viewer_endpoints_test.cpp
    LINK grasp_test_support grasp_config)
endif()
