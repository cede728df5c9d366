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

# Compile time: most of a CI run is a cold build on 2 cores. The targets whose files spend it on the
# same third-party headers and their inline code (the cli layer: CLI11, nlohmann/json; eval:
# nlohmann/json, OpenImageIO; src/CMakeLists.txt; the test suite: GoogleTest, tests/CMakeLists.txt)
# precompile those headers (TEXFILTER_PCH) and are unity builds (CMake's UNITY_BUILD, 8 files to a
# batch), which compile that inline code once per batch instead of once per file. So a helper in an
# anonymous namespace needs a name of its own within its target, and every file still includes
# what it uses (-DTEXFILTER_PCH=OFF -DTEXFILTER_UNITY=OFF builds the same program, one file at a time).
option(TEXFILTER_PCH "Precompile the heavy third-party headers of the cli and eval layers and the tests" ON)
option(TEXFILTER_UNITY "Compile the cli and eval layers and the tests as unity builds" ON)
set(TEXFILTER_PCH_STANDARD <algorithm> <cmath> <cstdint> <cstring> <filesystem> <functional> <iostream> <map>
    <memory> <optional> <sstream> <string> <vector>)
# A target whose files share the heavy headers given after its name: those (and the standard ones
# above) precompiled, its files compiled 8 to a unity batch.
function(texfilter_heavy_headers target)
  if(TEXFILTER_PCH)
    target_precompile_headers(${target} PRIVATE ${TEXFILTER_PCH_STANDARD} ${ARGN})
  endif()
  if(TEXFILTER_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# --- The layers, one static library per folder of src/ (src/CMakeLists.txt), and the shader
# compiler the build runs (texfilter_spirv).
add_subdirectory(src)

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

# --- The program: main() on the command layer; the shaders are compiled before it is linked.
include(GNUInstallDirs)
set(TEXFILTER_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/texfilter)
set(TEXFILTER_INSTALL_DECODERDIR ${CMAKE_INSTALL_LIBEXECDIR}/texfilter)
add_executable(texfilter src/cli/main.cpp)
target_link_libraries(texfilter PRIVATE texfilter_cli)
add_dependencies(texfilter shaders)

# The texture decoder program texfilter runs as a child process for every image file (memory
# and time limits; src/texture/decoder_process.h): only the decoding layer (texfilter_texture_decode) and OpenImageIO.
add_executable(texfilter-decode src/decoder/main.cpp)
target_link_libraries(texfilter-decode PRIVATE texfilter_texture_decode)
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
# The JSON Schemas of scene files and of check's tolerance.json, made by the program from its parser's tables.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter> schema
          -o ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
  DEPENDS texfilter VERBATIM)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/tolerance.schema.json
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter> schema --tolerance
          -o ${CMAKE_CURRENT_BINARY_DIR}/tolerance.schema.json
  DEPENDS texfilter VERBATIM)
add_custom_target(scene_schema ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json
                                           ${CMAKE_CURRENT_BINARY_DIR}/tolerance.schema.json)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scene.schema.json ${CMAKE_CURRENT_BINARY_DIR}/tolerance.schema.json
        DESTINATION ${TEXFILTER_INSTALL_DATADIR})
# The manual page and the bash completion, made by the program from its option definitions.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/texfilter.1 ${CMAKE_CURRENT_BINARY_DIR}/texfilter.bash-completion
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter> man-page
          -o ${CMAKE_CURRENT_BINARY_DIR}/texfilter.1
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:texfilter> completion
          -o ${CMAKE_CURRENT_BINARY_DIR}/texfilter.bash-completion
  DEPENDS texfilter VERBATIM)
add_custom_target(manual_page ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/texfilter.1
                                          ${CMAKE_CURRENT_BINARY_DIR}/texfilter.bash-completion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/texfilter.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/texfilter.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME texfilter)
# The shaders without hidden and editor files, as spirv/shader-files.txt lists them.
install(DIRECTORY shaders/ DESTINATION ${TEXFILTER_INSTALL_DATADIR}/shaders
        PATTERN ".*" EXCLUDE PATTERN "*~" EXCLUDE)
install(DIRECTORY ${TEXFILTER_SPIRV_DIR}/ DESTINATION ${TEXFILTER_INSTALL_DATADIR}/spirv
        PATTERN "*.partial" EXCLUDE)
# The scripts the program runs (bench's pictures, src/eval/bench_report.cpp); tools/ also holds
# the maintainers' scripts (tests, format, the reference's studies), which are not installed.
install(PROGRAMS tools/plot_error_vs_time.py tools/plot_error_maps.py DESTINATION ${TEXFILTER_INSTALL_DATADIR}/tools)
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
