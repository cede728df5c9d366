# texfilter: a Vulkan renderer for studying texture filters (see README.md).
cmake_minimum_required(VERSION 3.25)
project(texfilter VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The libFuzzer targets are a build of their own (clang; preset "fuzz", tools/fuzz.sh): with
# TEXFILTER_FUZZ=ON this folder configures only fuzz/, which also builds on its own (cmake -S fuzz).
option(TEXFILTER_FUZZ "Build only the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(TEXFILTER_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

option(TEXFILTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TEXFILTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # glslang is built without RTTI, so UBSan's vptr check cannot link against its classes.
  set_source_files_properties(src/vk/shader_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# --- Shader compilation (glslang), a library of its own: the build runs it (texfilter_spirv) on
# every entry point before the program is linked.
set(TEXFILTER_SHADERC_SOURCES src/vk/shader_compiler.cpp src/vk/prebuilt_spirv.cpp src/core/install_paths.cpp
  src/core/regular_file.cpp src/core/printable_text.cpp)
add_library(texfilter_shaderc STATIC ${TEXFILTER_SHADERC_SOURCES})
target_include_directories(texfilter_shaderc PUBLIC src)
target_compile_options(texfilter_shaderc PRIVATE -Wall -Wextra)
target_link_libraries(texfilter_shaderc PUBLIC glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
add_executable(texfilter_spirv src/prebuild/spirv_main.cpp)
target_link_libraries(texfilter_spirv PRIVATE texfilter_shaderc)

# --- Shaders: every GLSL entry point is compiled at build time, so a broken shader fails the
# build, into spirv/<shader>.spv with a list of what it was compiled from; the program loads
# those when the sources are unchanged and compiles the rest (src/vk/prebuilt_spirv.h), and hot
# reload compiles. spirv/shader-files.txt, the shader folder's file list, is rewritten (when it
# changed) on every build.
set(TEXFILTER_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(TEXFILTER_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(GLOB_RECURSE SHADER_ENTRY_POINTS CONFIGURE_DEPENDS
  ${TEXFILTER_SHADER_DIR}/*.vert ${TEXFILTER_SHADER_DIR}/*.frag ${TEXFILTER_SHADER_DIR}/*.comp)
file(GLOB_RECURSE SHADER_INCLUDES CONFIGURE_DEPENDS
  ${TEXFILTER_SHADER_DIR}/*.glsl ${TEXFILTER_SHADER_DIR}/*.h)
# The sanitizer build's compiler runs here too; glslang keeps some allocations until exit.
set(SPIRV_TOOL ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter_spirv>)
set(SHADER_OUTPUTS)
foreach(shader ${SHADER_ENTRY_POINTS})
  file(RELATIVE_PATH rel ${TEXFILTER_SHADER_DIR} ${shader})
  set(spv ${TEXFILTER_SPIRV_DIR}/${rel}.spv)
  add_custom_command(
    OUTPUT ${spv} ${TEXFILTER_SPIRV_DIR}/${rel}.deps
    COMMAND ${SPIRV_TOOL} ${TEXFILTER_SHADER_DIR} ${TEXFILTER_SPIRV_DIR} ${rel}
    DEPENDS ${shader} ${SHADER_INCLUDES} texfilter_spirv
    COMMENT "glslang ${rel}"
    VERBATIM)
  list(APPEND SHADER_OUTPUTS ${spv})
endforeach()
add_custom_target(shaders ALL
  COMMAND ${SPIRV_TOOL} --list ${TEXFILTER_SHADER_DIR} ${TEXFILTER_SPIRV_DIR}
  DEPENDS ${SHADER_OUTPUTS}
  BYPRODUCTS ${TEXFILTER_SPIRV_DIR}/shader-files.txt
  VERBATIM)

# --- The library: everything but main(), shared by the CLI and the tests.
file(GLOB_RECURSE TEXFILTER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER TEXFILTER_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cpp$|.*/src/prebuild/.*|.*/src/decoder/.*")
foreach(source ${TEXFILTER_SHADERC_SOURCES})
  list(REMOVE_ITEM TEXFILTER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
add_library(texfilter_core STATIC ${TEXFILTER_SOURCES})
add_dependencies(texfilter_core shaders)
target_include_directories(texfilter_core PUBLIC src shaders/include)
target_compile_definitions(texfilter_core PUBLIC
  TEXFILTER_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
# No absolute path is compiled in: the program finds its data from its own location
# (src/core/install_paths.h), the installed layout by this relative path from bin/ to share/.
include(GNUInstallDirs)
set(TEXFILTER_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/texfilter)
file(RELATIVE_PATH TEXFILTER_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/texfilter)
set(TEXFILTER_INSTALL_DECODERDIR ${CMAKE_INSTALL_LIBEXECDIR}/texfilter)
file(RELATIVE_PATH TEXFILTER_DECODER_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBEXECDIR}/texfilter/texfilter-decode)
set_property(SOURCE src/core/install_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TEXFILTER_DATA_FROM_BINDIR="${TEXFILTER_DATA_FROM_BINDIR}"
  TEXFILTER_DECODER_FROM_BINDIR="${TEXFILTER_DECODER_FROM_BINDIR}")
# The git commit reports and image metadata name: written at every build into a header that only
# run_info.cpp includes (and rewritten only when it changed).
set(TEXFILTER_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(git_commit
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TEXFILTER_GENERATED_DIR}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${TEXFILTER_GENERATED_DIR}/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${TEXFILTER_GENERATED_DIR}/git_commit.h
  COMMENT "git describe"
  VERBATIM)
add_dependencies(texfilter_core git_commit)
set_property(SOURCE src/eval/run_info.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${TEXFILTER_GENERATED_DIR})
target_compile_options(texfilter_core PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(texfilter_core PUBLIC
  texfilter_shaderc Vulkan::Vulkan
  glm::glm nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::OIIO Threads::Threads glfw)

add_executable(texfilter src/cli/main.cpp)
target_link_libraries(texfilter PRIVATE texfilter_core)

# The texture decoder program texfilter runs as a child process for every image file (memory
# and time limits; src/texture/decoder_process.h): only the decoding sources and OpenImageIO.
add_executable(texfilter-decode src/decoder/main.cpp src/texture/image_decode.cpp src/texture/image_formats.cpp
  src/texture/header_size_guard.cpp src/texture/texel_format.cpp src/core/printable_text.cpp)
target_include_directories(texfilter-decode PRIVATE src shaders/include)
target_compile_definitions(texfilter-decode PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_compile_options(texfilter-decode PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_link_libraries(texfilter-decode PRIVATE Vulkan::Headers glm::glm nlohmann_json::nlohmann_json PkgConfig::OIIO)
add_dependencies(texfilter texfilter-decode)

# A build tree's executables read the source tree's shaders and scripts: this marker next to them
# says where (an installed copy has none, so it only ever reads its own share/texfilter).
set(TEXFILTER_PATHS_MARKER "# Written by CMake: this is a texfilter build tree (src/core/install_paths.h).
shaders=${TEXFILTER_SHADER_DIR}
spirv=${TEXFILTER_SPIRV_DIR}
tools=${CMAKE_CURRENT_SOURCE_DIR}/tools
decoder=$<TARGET_FILE:texfilter-decode>
")
file(GENERATE OUTPUT $<TARGET_FILE_DIR:texfilter>/texfilter-paths.txt CONTENT "${TEXFILTER_PATHS_MARKER}")

# --- Install: cmake --install build --prefix P gives P/bin/texfilter and P/share/texfilter/
# (shaders and the build's SPIR-V, the plotting scripts, example scenes), the docs in
# P/share/doc/texfilter.
install(TARGETS texfilter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS texfilter-decode RUNTIME DESTINATION ${TEXFILTER_INSTALL_DECODERDIR})
# The scene files' JSON Schema, made by the program from its parser's tables.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter> schema
          -o ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
  DEPENDS texfilter VERBATIM)
add_custom_target(scene_schema ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json DESTINATION ${TEXFILTER_INSTALL_DATADIR})
# The shaders without hidden and editor files, as spirv/shader-files.txt lists them.
install(DIRECTORY shaders/ DESTINATION ${TEXFILTER_INSTALL_DATADIR}/shaders
        PATTERN ".*" EXCLUDE PATTERN "*~" EXCLUDE)
install(DIRECTORY ${TEXFILTER_SPIRV_DIR}/ DESTINATION ${TEXFILTER_INSTALL_DATADIR}/spirv
        PATTERN "*.partial" EXCLUDE)
file(GLOB TEXFILTER_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.py)
install(PROGRAMS ${TEXFILTER_SCRIPTS} DESTINATION ${TEXFILTER_INSTALL_DATADIR}/tools)
# Example scenes with the gallery's photographs when tools/gallery_textures.sh has copied them.
install(DIRECTORY scenes/ DESTINATION ${TEXFILTER_INSTALL_DATADIR}/scenes
        PATTERN "README.md" EXCLUDE PATTERN ".*" EXCLUDE)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES scenes/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/scenes)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs OPTIONAL)

# --- Tests
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
