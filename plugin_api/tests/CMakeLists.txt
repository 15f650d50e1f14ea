# The ABI headers must compile as plain C11 and as C++17 (what third-party plugins may use), warning-free.
add_executable(plugin_api_c11 headers_c11.c)
target_include_directories(plugin_api_c11 PRIVATE ../include)
set_target_properties(plugin_api_c11 PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(plugin_api_c11 PRIVATE -Werror)
add_test(NAME plugin_api.headers_compile_as_c11 COMMAND plugin_api_c11)

add_executable(plugin_api_cxx17 headers_cxx17.cpp)
target_include_directories(plugin_api_cxx17 PRIVATE ../include)
set_target_properties(plugin_api_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(plugin_api_cxx17 PRIVATE -Werror)
add_test(NAME plugin_api.headers_compile_as_cxx17 COMMAND plugin_api_cxx17)

# The SDK is C++17: its tests build as C++17 so nothing newer slips in.
add_executable(sdk_test sdk_test.cpp)
target_link_libraries(sdk_test PRIVATE grasp_sdk GTest::gtest_main)
target_compile_definitions(sdk_test PRIVATE GRASP_ABI_HEADERS="${CMAKE_CURRENT_SOURCE_DIR}/../include/grasp/plugin_api")
set_target_properties(sdk_test PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
gtest_discover_tests(sdk_test DISCOVERY_MODE PRE_TEST)
