# CTest labels of the GoogleTest suites, read by CTest after the discovered tests (TEST_INCLUDE_FILES
# in tests/CMakeLists.txt), so a label follows its suite into every test discovered from it:
#   vulkan  touches the device (a Vulkan fixture, or runs a texfilter command that renders)
#   input   parsers, bad input, hardening and the fuzzers' findings
#   slow    the long ones (benchmarks, watch, the reference renderer; golden.* and install_relocated
#           are labelled where they are added)
#   lavapipe, swiftshader  the driver a device test runs on: every Vulkan test runs on lavapipe
#           (labelled lavapipe); the suites of TEXFILTER_SWIFTSHADER_SUITES run again on SwiftShader
#           as swiftshader:<test> (tests/CMakeLists.txt), less the tests of
#           TEXFILTER_SWIFTSHADER_EXCLUDED, each with the reason it cannot hold there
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
  PrebuiltSpirvTest ReactionDiffusionTest ReferenceTest RenderTest ReportJson MarkupTextCli SatCommand SatTest ShaderContainmentCli UserFilterCli
  UserFilterScene ViewerTest ViewerWithoutDisplay WatchTest DeclaredFilterModuleCli)
set(TEXFILTER_HOST_SUITES
  SharedHelpers FolderPath ImageMetrics DeviceFeaturesTest FragmentContract NearestName TexelFormatTable SpirvReflectTest PassPushTest SpirvReflectCompiledTest BenchSummary DifferencePictureTest FileWatcher FilterRegistry FuzzRegression Gallery GoldenCheckTest GoldenGate ToleranceFileTest CheckOutputFolder
  HardwareTapModes HardwareTapProbes ImageDecoderTest ImageDecoderLimits JpegStructureTest MarkupText Mesh MipReference OrbitCamera PrebuiltSpirv PrintableText
  ReactionDiffusionScene ReactionDiffusionTwin SamplerToleranceTest SanitizeTexels SatEncodingChoice SatFilterTest
  SceneParser SceneSchema SceneSchemaTest SchemaCommand ShaderContainment ShaderLibraryReload)
set(TEXFILTER_INPUT_SUITES
  CliBadInputTest DataSafety FuzzRegression HardeningTest HostileInputTest ImageDecoderTest ImageDecoderLimits JpegStructureTest
  MessagesAndValuesTest
  PrintableText SanitizeTexels SceneParser SceneSchema SceneSchemaTest ShaderContainment ShaderContainmentCli
  MarkupText MarkupTextCli UserFilterScene DeclaredFilterModuleCli)
set(TEXFILTER_SLOW_SUITES
  BenchCli BenchPictures BenchPicturesCli BenchPlot BenchTest ReferenceTest WatchTest)
set(TEXFILTER_SANITIZE_SUITES
  CheckTest CliBadInputTest CliTest ContactSheetTest FuzzRegression Gallery HardeningTest ImageDecoderTest ImageDecoderLimits
  InterpolationTest JpegStructureTest Mesh ProceduralTextureTest ReactionDiffusionScene ReactionDiffusionTest ReactionDiffusionTwin
  RenderTest SanitizeTexels SceneParser)
# The device suites that run on SwiftShader too: every Vulkan suite but the slow ones (they stay
# on lavapipe to keep a CI run short) and those that build summed-area tables (their encodings and
# the SAT builder need shaderFloat64 and shaderInt64, which SwiftShader lacks).
set(TEXFILTER_SWIFTSHADER_SUITES
  DescriptorSetsTest DeviceMemoryCountTest DebugNamesTest PipelineCacheTest BenchSceneField CheckTest
  CliBadInputTest CliTest CompareCommandTest CompareTest CompositorTest ContactSheetTest CustomFilterTwinTest
  DataSafety DeviceLimitsTest FilterRegistryTest HardeningTest HardwareTapTest HardwareTapTwinTest
  HostileInputTest InterpolationTest MessagesAndValuesTest MipChainTest MipCommandTest MipFileTest
  MipLevelSelectionTest ProceduralTextureTest PrebuiltSpirvTest ReactionDiffusionTest RenderTest ReportJson
  UserFilterCli UserFilterScene ViewerTest ViewerWithoutDisplay)
# Tests of those suites that do not run on SwiftShader (GoogleTest filter patterns), each with why.
set(TEXFILTER_SWIFTSHADER_EXCLUDED
  # compares the descriptor-set path with push descriptors, which SwiftShader lacks (every test
  # that runs there takes the set path)
  DescriptorSetsTest.EveryModeDrawsTheSameImageAsWithPushDescriptors
  # bench draws its ground truth on a device with shaderFloat64 and shaderInt64, and the loader
  # sees SwiftShader only (bench --truth-device on a machine with both is in docs/measurements.md)
  UserFilterCli.CompareBenchAndCheckTakeTheExamples UserFilterCli.PixelsOutsideZeroOneAndNanAreCountedByBench
  DataSafety.BenchStoppedBySigintOrSigtermLeavesNoScratchFile
  # texfilter sat, and the sat mode's image, need shaderFloat64 and shaderInt64
  CliTest.SatWithoutAnOutputSaysItWroteNothing
  HostileInputTest.UvScaleAndOffsetBeyondTheirBoundsAreRejectedAndTheBoundsStayFinite
  # its premise is lavapipe's maxStorageBufferRange (128 MiB, less than a 4099x2051 rgba32f
  # level); SwiftShader's is 1 GiB
  MipChainTest.LevelsLargerThanOneBufferBindingAreBuiltInBands
  # its premise is lavapipe's hw-aniso-16, 28 dB from the texel-fetch aniso-16; SwiftShader's is
  # 52.4 dB from it, closer than the hardware-probe hwtap-aniso-16 (47.7 dB): how a driver takes
  # anisotropic samples is its own choice
  HardwareTapTest.AnisoIsCloseToTheTexelFetchAniso16
  # SwiftShader's sin and cos are less precise than lavapipe's, within what Vulkan allows (2^-11
  # absolute): the zone plate is off by 8.1e-5 in fp32 (bound 1e-5), and 8-bit texels round to the
  # next step by 0.511 of a step (bound 0.501)
  ProceduralTextureTest.EightBitPatternsRoundToTheNearestStep ProceduralTextureTest.FloatPatternsMatchToSinglePrecision)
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
  list(FIND labels vulkan vulkan_index)
  if(NOT vulkan_index EQUAL -1)
    list(APPEND labels lavapipe)
  endif()
  # Validation on in every test (a message fails it); lavapipe's threads as on a 2-core CI machine.
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}" ENVIRONMENT "TEXFILTER_VALIDATE=1;LP_NUM_THREADS=2")
endforeach()

foreach(test ${texfilter_swiftshader_TESTS})
  string(REGEX REPLACE "^swiftshader:([^/.]*/)?([A-Za-z0-9_]+)\\..*$" "\\2" suite "${test}")
  set(labels vulkan swiftshader)
  list(FIND TEXFILTER_INPUT_SUITES "${suite}" found)
  if(NOT found EQUAL -1)
    list(APPEND labels input)
  endif()
  # The loader sees SwiftShader's manifest only: every device, and every texfilter process the
  # test starts, is SwiftShader's.
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}"
                       ENVIRONMENT "TEXFILTER_VALIDATE=1;VK_ICD_FILENAMES=${TEXFILTER_SWIFTSHADER_ICD}")
endforeach()
