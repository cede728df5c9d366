# CTest labels of the GoogleTest suites, read by CTest after the discovered tests (TEST_INCLUDE_FILES
# in tests/CMakeLists.txt), so a label follows its suite into every test discovered from it:
#   vulkan  touches the device (a Vulkan fixture, or runs a texfilter command that renders)
#   input   parsers, bad input, hardening and the fuzzers' findings
#   slow    the long ones (benchmarks, watch, the reference renderer; golden.* and install_relocated
#           are labelled where they are added)
#   sanitize  the suites the AddressSanitizer/UndefinedBehaviorSanitizer build compiles and runs
#           (tools/test_sanitize.sh; tests/CMakeLists.txt picks their files): everything that reads
#           untrusted input (scene parser, image files and the bad-input cases, the fuzzers' findings,
#           golden PNGs), the command line, and render paths that move host memory into and out of
#           buffers (procedural and reaction-diffusion textures, basic renders)
# `ctest -L vulkan`, `ctest -LE slow`. Every suite is either in the Vulkan list or in the host list
# (no device, so the sanitizer pass can leak-check it): CTest's test_labels_complete
# (tests/test_labels_test.sh) fails on a suite in neither. A test's name is
# Suite.Case or Prefix/Suite.Case/N; its suite picks the labels.
set(TEXFILTER_VULKAN_SUITES
  DescriptorSetsTest DeviceMemoryCountTest DebugNamesTest PipelineCacheTest BenchCli BenchPictures BenchPicturesCli BenchPlot BenchSceneField BenchTest CheckTest CliBadInputTest CliTest
  CompareCommandTest CompareTest CompositorTest ContactSheetTest CustomFilterTwinTest DataSafety DeviceLimitsTest
  FilterRegistryTest HardeningTest HardwareTapTest HardwareTapTwinTest HostileInputTest InterpolationTest
  MessagesAndValuesTest MipChainTest MipCommandTest MipFileTest MipLevelSelectionTest ProceduralTextureTest
  PrebuiltSpirvTest ReactionDiffusionTest ReferenceTest RenderTest ReportJson SatCommand SatTest UserFilterCli
  UserFilterScene ViewerTest ViewerWithoutDisplay WatchTest)
set(TEXFILTER_HOST_SUITES
  SharedHelpers FragmentContract TexelFormatTable SpirvReflectTest PassPushTest SpirvReflectCompiledTest BenchSummary DifferencePictureTest FileWatcher FilterRegistry FuzzRegression Gallery GoldenCheckTest
  HardwareTapModes HardwareTapProbes ImageDecoderTest Mesh MipReference OrbitCamera PrebuiltSpirv PrintableText
  ReactionDiffusionScene ReactionDiffusionTwin SamplerToleranceTest SanitizeTexels SatEncodingChoice SatFilterTest
  SceneParser SceneSchema SceneSchemaTest SchemaCommand ShaderLibraryReload)
set(TEXFILTER_INPUT_SUITES
  CliBadInputTest DataSafety FuzzRegression HardeningTest HostileInputTest ImageDecoderTest MessagesAndValuesTest
  PrintableText SanitizeTexels SceneParser SceneSchema SceneSchemaTest UserFilterScene)
set(TEXFILTER_SLOW_SUITES
  BenchCli BenchPictures BenchPicturesCli BenchPlot BenchTest ReferenceTest WatchTest)
set(TEXFILTER_SANITIZE_SUITES
  CheckTest CliBadInputTest CliTest ContactSheetTest FuzzRegression Gallery HardeningTest ImageDecoderTest
  InterpolationTest Mesh ProceduralTextureTest ReactionDiffusionScene ReactionDiffusionTest ReactionDiffusionTwin
  RenderTest SanitizeTexels SceneParser)
# Single slow tests of quicker suites: the 4096^2 mip chain and summed-area tables.
set(TEXFILTER_SLOW_TEST_REGEX "4096")

foreach(test ${texfilter_tests_TESTS})
  string(REGEX REPLACE "^([^/.]*/)?([A-Za-z0-9_]+)\\..*$" "\\2" suite "${test}")
  set(labels)
  foreach(label vulkan input slow sanitize)
    string(TOUPPER ${label} upper)
    list(FIND TEXFILTER_${upper}_SUITES "${suite}" found)
    if(NOT found EQUAL -1)
      list(APPEND labels ${label})
    endif()
  endforeach()
  list(FIND labels slow slow_index)
  if(test MATCHES "${TEXFILTER_SLOW_TEST_REGEX}" AND slow_index EQUAL -1)
    list(APPEND labels slow)
  endif()
  if(labels)
    set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
  endif()
endforeach()
