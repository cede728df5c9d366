# libFuzzer targets for the scene parser and image loading, built with clang on their own
# (cmake --preset fuzz, the same as cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++;
# tools/fuzz.sh does it). They compile
# just the sources they exercise, with AddressSanitizer and UndefinedBehaviorSanitizer.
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

set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
# The fuzzers at the top of the build folder, whether this is the top project or a subfolder of
# the main one (TEXFILTER_FUZZ=ON, the "fuzz" preset): tools/fuzz.sh runs them from there.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

function(add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${SRC} ${CMAKE_CURRENT_SOURCE_DIR}/../shaders/include)
  target_compile_definitions(${name} PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
  target_compile_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE Vulkan::Headers glm::glm nlohmann_json::nlohmann_json PkgConfig::OIIO)
endfunction()

add_fuzzer(fuzz_scene_parser scene_parser_fuzzer.cpp ${SRC}/scene/scene_parser.cpp ${SRC}/scene/scene_keys.cpp
           ${SRC}/core/printable_text.cpp ${SRC}/core/regular_file.cpp
           ${SRC}/scene/filter_registry.cpp)
add_fuzzer(fuzz_image_file image_file_fuzzer.cpp ${SRC}/texture/image_decode.cpp ${SRC}/texture/image_formats.cpp
           ${SRC}/texture/header_size_guard.cpp
           ${SRC}/texture/texel_format.cpp ${SRC}/core/printable_text.cpp ${SRC}/core/regular_file.cpp)
