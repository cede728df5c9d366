# libFuzzer targets for the scene parser and image loading, built with clang on their own
# (cmake --preset fuzz, the same as cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++;
# tools/fuzz.sh does it). They link the layers they exercise, built with AddressSanitizer and
# UndefinedBehaviorSanitizer.
cmake_minimum_required(VERSION 3.25)
project(texfilter_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Vulkan REQUIRED)  # headers only (texel_format.h names VkFormat)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# The layers the fuzzers exercise (core, scene and texture's file decoders), built from
# src/CMakeLists.txt with the fuzzers' sanitizers; the rest of the program needs a device and
# is left out.
find_package(Threads REQUIRED)
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(TEXFILTER_FILE_LAYERS_ONLY ON)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src ${CMAKE_CURRENT_BINARY_DIR}/layers)
# The fuzzers at the top of the build folder, whether this is the top project or a subfolder of
# the main one (TEXFILTER_FUZZ=ON, the "fuzz" preset): tools/fuzz.sh runs them from there.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

function(add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

add_fuzzer(fuzz_scene_parser scene_parser_fuzzer.cpp texfilter_scene)
add_fuzzer(fuzz_image_file image_file_fuzzer.cpp texfilter_texture_decode)
