# Unit and end-to-end tests (GoogleTest through CTest). Every test that touches Vulkan runs with
# the Khronos validation layer and fails on any validation message.
find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TEXFILTER_SANITIZE)
  # The AddressSanitizer/UndefinedBehaviorSanitizer build (tools/test_sanitize.sh) compiles only
  # the files of the suites labelled `sanitize` (TEXFILTER_SANITIZE_SUITES in tests/test_labels.cmake),
  # to fit CI's time. A file holds labelled suites only or none, so that the build runs exactly the
  # labelled ones. The include reads the suite lists (its loop over discovered tests has none yet).
  include(${CMAKE_CURRENT_SOURCE_DIR}/test_labels.cmake)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_labels.cmake
                                                                 ${TEST_SOURCES})
  set(all_test_sources ${TEST_SOURCES})
  set(TEST_SOURCES)
  foreach(source ${all_test_sources})
    file(STRINGS ${source} test_lines REGEX "^TEST(_F|_P)?\\([A-Za-z0-9_]+,")
    set(labelled)
    set(unlabelled)
    foreach(line ${test_lines})
      string(REGEX REPLACE "^TEST(_F|_P)?\\(([A-Za-z0-9_]+),.*$" "\\2" suite "${line}")
      if(suite IN_LIST TEXFILTER_SANITIZE_SUITES)
        list(APPEND labelled ${suite})
      else()
        list(APPEND unlabelled ${suite})
      endif()
    endforeach()
    if(labelled AND unlabelled)
      list(REMOVE_DUPLICATES unlabelled)
      message(FATAL_ERROR "${source}: holds suites labelled sanitize and suites that are not (${unlabelled}); label "
                          "them in tests/test_labels.cmake (TEXFILTER_SANITIZE_SUITES) or move them to a file of their own")
    endif()
    if(labelled)
      list(APPEND TEST_SOURCES ${source})
    endif()
  endforeach()
endif()
add_executable(texfilter_tests ${TEST_SOURCES})
target_link_libraries(texfilter_tests PRIVATE texfilter_cli GTest::gtest GTest::gtest_main)
# The suite's files are most of a cold build (CI builds cold): GoogleTest and the other heavy
# headers are precompiled, the files compile 8 to a unity batch (TEXFILTER_PCH, TEXFILTER_UNITY;
# ../CMakeLists.txt), and line tables (-g1) are all the debug information a failing test's stack
# needs (full -g took 40% of a file's compile time at -O2).
texfilter_heavy_headers(texfilter_tests <gtest/gtest.h> <nlohmann/json.hpp> <OpenImageIO/imageio.h> <vulkan/vulkan.h>
                        <glm/glm.hpp> <chrono> <fstream> <thread>)
target_compile_options(texfilter_tests PRIVATE -g1)
target_compile_definitions(texfilter_tests PRIVATE
  TEXFILTER_CLI="$<TARGET_FILE:texfilter>"
  TEXFILTER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TEXFILTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(texfilter_tests texfilter)
file(GENERATE OUTPUT $<TARGET_FILE_DIR:texfilter_tests>/texfilter-paths.txt CONTENT "${TEXFILTER_PATHS_MARKER}")
include(GoogleTest)
# Their environment (validation on, the driver) is set by test_labels.cmake: a list passed through
# gtest_discover_tests' PROPERTIES keeps only its first element.
gtest_discover_tests(texfilter_tests DISCOVERY_TIMEOUT 60)
# The device suites again on SwiftShader, the second conformant Vulkan 1.3 driver (Debian's
# chromium-common ships it; tools/deps.sh installs it): the loader sees only its manifest, so every
# device and every texfilter process a test starts is SwiftShader's. Its tests are named
# swiftshader:<test> and labelled swiftshader (the lavapipe ones lavapipe; test_labels.cmake).
find_file(TEXFILTER_SWIFTSHADER_ICD vk_swiftshader_icd.json PATHS /usr/lib/chromium /usr/lib64/chromium
          NO_DEFAULT_PATH DOC "SwiftShader's Vulkan ICD manifest (the swiftshader test label)")
# (Not in the sanitizer build: its device tests run once, on lavapipe.)
if(TEXFILTER_SANITIZE)
elseif(TEXFILTER_SWIFTSHADER_ICD)
  include(${CMAKE_CURRENT_SOURCE_DIR}/test_labels.cmake)
  # Suite.* and Prefix/Suite.*/N (parameterized), less the excluded tests.
  set(swiftshader_filter)
  foreach(suite ${TEXFILTER_SWIFTSHADER_SUITES})
    list(APPEND swiftshader_filter "${suite}.*" "*/${suite}.*")
  endforeach()
  list(JOIN swiftshader_filter ":" swiftshader_filter)
  if(TEXFILTER_SWIFTSHADER_EXCLUDED)
    list(JOIN TEXFILTER_SWIFTSHADER_EXCLUDED ":" swiftshader_excluded)
    string(APPEND swiftshader_filter "-${swiftshader_excluded}")
  endif()
  gtest_discover_tests(texfilter_tests
    TEST_PREFIX "swiftshader:"
    TEST_LIST texfilter_swiftshader_TESTS
    TEST_FILTER "${swiftshader_filter}"
    DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "texfilter: SwiftShader's vk_swiftshader_icd.json not found (package chromium-common): "
                 "the swiftshader test label is skipped, the device suites run on lavapipe only")
  add_test(NAME swiftshader_skipped COMMAND /bin/sh -c
           "echo 'swiftshader suites skipped: no vk_swiftshader_icd.json (apt-get install chromium)'; exit 77")
  set_tests_properties(swiftshader_skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS swiftshader)
endif()
# Labels by suite (vulkan, input, slow; lavapipe, swiftshader) and the environment, set when CTest
# reads the discovered tests; the SwiftShader manifest's path reaches it through test_drivers.cmake.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_drivers.cmake "set(TEXFILTER_SWIFTSHADER_ICD [==[${TEXFILTER_SWIFTSHADER_ICD}]==])\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/test_drivers.cmake
                                                          ${CMAKE_CURRENT_SOURCE_DIR}/test_labels.cmake)

# The layer rule on #include lines (tests/layer_order_test.sh; src/CMakeLists.txt enforces it at link time).
add_test(NAME layer_order COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/layer_order_test.sh ${CMAKE_SOURCE_DIR})
# Every GoogleTest suite has its device label (tests/test_labels.cmake, tests/test_labels_test.sh).
add_test(NAME test_labels_complete COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_labels_test.sh ${CMAKE_SOURCE_DIR})
# The generated manual page and bash completion (tests/completion_test.sh).
add_test(NAME manual_and_completion COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh ${CMAKE_BINARY_DIR})
# Every relative link and section anchor in the Markdown files resolves (tests/doc_links_test.py).
add_test(NAME doc_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_test.py ${CMAKE_SOURCE_DIR})

# Golden images of the scene gallery and the stress scenes (texfilter check against tests/golden/<scene>/<mode>.png
# within tests/golden/<scene>/tolerance.json; `texfilter check ... --update` approves changes), one test per scene
# (golden.<scene>) so that a failure names its scene, and the same comparisons by OpenImageIO's idiff
# (golden_idiff.<scene>), which must agree with ours. Each writes its own folder build/golden-check/<scene> (check
# owns its output folder: a run clears what the last one wrote there), with its index.html, and a JUnit file beside it.
file(GLOB GOLDEN_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/gallery/*.json ${CMAKE_SOURCE_DIR}/scenes/examples/*.json
     ${CMAKE_SOURCE_DIR}/scenes/stress/*.json)
set(GOLDEN_OUT ${CMAKE_BINARY_DIR}/golden-check)
foreach(scene_file ${GOLDEN_SCENES})
  get_filename_component(scene ${scene_file} NAME_WLE)
  add_test(NAME golden.${scene}
           COMMAND texfilter check ${scene_file} --golden ${CMAKE_CURRENT_SOURCE_DIR}/golden -o ${GOLDEN_OUT}/${scene}
                   --write-actual --json ${GOLDEN_OUT}/${scene}.json --junit ${GOLDEN_OUT}/${scene}.xml)
  set_tests_properties(golden.${scene} PROPERTIES ENVIRONMENT "TEXFILTER_VALIDATE=1;LP_NUM_THREADS=2"
                       FIXTURES_SETUP golden_actual.${scene} TIMEOUT 300 LABELS "vulkan;lavapipe;slow;golden")
  add_test(NAME golden_idiff.${scene}
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/golden_idiff.py ${GOLDEN_OUT}/${scene}.json
                   ${GOLDEN_OUT}/${scene})
  # slow with its fixture: `ctest -LE slow` would run the golden.<scene> it needs.
  set_tests_properties(golden_idiff.${scene} PROPERTIES FIXTURES_REQUIRED golden_actual.${scene} LABELS "slow;golden")
  # SwiftShader's own goldens (tests/golden-swiftshader, the same size and tolerances): its images
  # differ from lavapipe's beyond any tolerance that would still catch a visible bug
  # (docs/measurements.md, "A second driver"); the sat mode is skipped there.
  if(TEXFILTER_SWIFTSHADER_ICD AND NOT TEXFILTER_SANITIZE)
    add_test(NAME golden.swiftshader.${scene}
             COMMAND texfilter check ${scene_file} --golden ${CMAKE_CURRENT_SOURCE_DIR}/golden-swiftshader
                     -o ${GOLDEN_OUT}-swiftshader/${scene} --json ${GOLDEN_OUT}-swiftshader/${scene}.json
                     --junit ${GOLDEN_OUT}-swiftshader/${scene}.xml)
    set_tests_properties(golden.swiftshader.${scene} PROPERTIES
                         ENVIRONMENT "TEXFILTER_VALIDATE=1;VK_ICD_FILENAMES=${TEXFILTER_SWIFTSHADER_ICD}"
                         TIMEOUT 300 LABELS "vulkan;swiftshader;slow;golden")
  endif()
endforeach()

# The installed program, moved to another prefix, run from an unrelated folder (tests/install_test.sh).
if(NOT TEXFILTER_SANITIZE)
  add_test(NAME install_relocated COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(install_relocated PROPERTIES ENVIRONMENT "TEXFILTER_VALIDATE=1;LP_NUM_THREADS=2" TIMEOUT 300
                       LABELS "vulkan;lavapipe;slow")
endif()
