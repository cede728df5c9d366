# Unit and end-to-end tests (GoogleTest through CTest). Every test that touches Vulkan runs with
# the Khronos validation layer and fails on any validation message.
find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(texfilter_tests ${TEST_SOURCES})
target_link_libraries(texfilter_tests PRIVATE texfilter_core GTest::gtest GTest::gtest_main)
target_compile_definitions(texfilter_tests PRIVATE
  TEXFILTER_CLI="$<TARGET_FILE:texfilter>"
  TEXFILTER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(texfilter_tests texfilter)
include(GoogleTest)
gtest_discover_tests(texfilter_tests
  PROPERTIES ENVIRONMENT "TEXFILTER_VALIDATE=1;LP_NUM_THREADS=2"
  DISCOVERY_TIMEOUT 60)
