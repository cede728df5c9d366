# The program's layers: one static library per folder, each linking only the layers it uses, all of
# them to its left in core <- vk <- scene <- texture <- render <- filters <- eval <- reload <- view <- cli.
# An include of a layer that is not linked compiles but fails to link: every layer is also linked on
# its own, whole (texfilter_layer_<name>, TEXFILTER_LAYER_LINK_CHECK), and tests/layer_order_test.sh
# rejects an #include of a layer to the right. The fuzz build (fuzz/CMakeLists.txt) sets
# TEXFILTER_FILE_LAYERS_ONLY and gets just the layers that read files without a device: core, scene
# and texture's decoders.

# A layer: texfilter_<name> from SOURCES, linking DEPENDS publicly; HEAVY_HEADERS, the third-party
# headers its files share, are precompiled and its files compiled in unity batches
# (texfilter_heavy_headers, ../CMakeLists.txt).
function(texfilter_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;DEPENDS;HEAVY_HEADERS" ${ARGN})
  add_library(texfilter_${name} STATIC ${LAYER_SOURCES})
  target_compile_options(texfilter_${name} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  target_link_libraries(texfilter_${name} PUBLIC ${LAYER_DEPENDS})
  if(LAYER_HEAVY_HEADERS)
    texfilter_heavy_headers(texfilter_${name} ${LAYER_HEAVY_HEADERS})
  endif()
endfunction()

function(texfilter_folder_sources out folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# --- core: errors, paths, files, text; no Vulkan. Every layer sees src/ and the shared GLSL/C++
# headers (shaders/include).
texfilter_folder_sources(CORE_SOURCES core)
texfilter_layer(core SOURCES ${CORE_SOURCES} DEPENDS glm::glm Threads::Threads)
target_include_directories(texfilter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../shaders/include)
target_compile_definitions(texfilter_core PUBLIC
  TEXFILTER_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
# No absolute path is compiled in: the program finds its data from its own location
# (core/install_paths.h), the installed layout by this relative path from bin/ to share/.
include(GNUInstallDirs)
file(RELATIVE_PATH TEXFILTER_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/texfilter)
file(RELATIVE_PATH TEXFILTER_DECODER_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBEXECDIR}/texfilter/texfilter-decode)
set_property(SOURCE core/install_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TEXFILTER_DATA_FROM_BINDIR="${TEXFILTER_DATA_FROM_BINDIR}"
  TEXFILTER_DECODER_FROM_BINDIR="${TEXFILTER_DECODER_FROM_BINDIR}")

# --- scene: the scene description, its parser and schema, the filter-mode registry.
texfilter_folder_sources(SCENE_SOURCES scene)
texfilter_layer(scene SOURCES ${SCENE_SOURCES} DEPENDS texfilter_core nlohmann_json::nlohmann_json)

# --- texture's image decoding (formats, header checks, texel formats, OpenImageIO): the part of
# the texture layer that reads untrusted files without a device, a library of its own that the
# decoder program (texfilter-decode) and the image fuzzer link; texture_files adds the parent's
# side, which runs that program as a child process (texture/decoder_process.h).
set(TEXTURE_DECODE_SOURCES texture/image_decode.cpp texture/image_formats.cpp texture/header_size_guard.cpp
  texture/jpeg_structure.cpp texture/texel_format.cpp)
texfilter_layer(texture_decode SOURCES ${TEXTURE_DECODE_SOURCES} DEPENDS texfilter_core Vulkan::Headers PkgConfig::OIIO)
set(TEXTURE_FILE_SOURCES texture/image_file.cpp texture/decoder_process.cpp)
texfilter_layer(texture_files SOURCES ${TEXTURE_FILE_SOURCES} DEPENDS texfilter_texture_decode texfilter_scene)

if(TEXFILTER_FILE_LAYERS_ONLY)
  return()
endif()

# --- vk: the device, resources, readback, pipelines, and shader compilation (glslang). The
# compiler is a library of its own (texfilter_shaderc) that the build runs (texfilter_spirv) on
# every entry point before the program is linked.
set(SHADERC_SOURCES vk/shader_compiler.cpp vk/prebuilt_spirv.cpp)
texfilter_layer(shaderc SOURCES ${SHADERC_SOURCES}
  DEPENDS texfilter_core glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
if(TEXFILTER_SANITIZE)
  # glslang is built without RTTI, so UBSan's vptr check cannot link against its classes.
  set_source_files_properties(vk/shader_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
add_executable(texfilter_spirv prebuild/spirv_main.cpp)
target_link_libraries(texfilter_spirv PRIVATE texfilter_shaderc)

texfilter_folder_sources(VK_SOURCES vk)
list(REMOVE_ITEM VK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vk/shader_compiler.cpp ${CMAKE_CURRENT_SOURCE_DIR}/vk/prebuilt_spirv.cpp)
texfilter_layer(vk SOURCES ${VK_SOURCES} DEPENDS texfilter_shaderc Vulkan::Vulkan)

# --- texture: GPU textures, mip chains, SATs, procedural textures and their CPU references.
texfilter_folder_sources(TEXTURE_SOURCES texture)
foreach(source ${TEXTURE_DECODE_SOURCES} ${TEXTURE_FILE_SOURCES})
  list(REMOVE_ITEM TEXTURE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
texfilter_layer(texture SOURCES ${TEXTURE_SOURCES} DEPENDS texfilter_texture_files texfilter_vk)

# --- render: camera, meshes, samplers, the scene renderer.
texfilter_folder_sources(RENDER_SOURCES render)
texfilter_layer(render SOURCES ${RENDER_SOURCES} DEPENDS texfilter_texture)

# --- filters: the CPU twins of the filter modes.
texfilter_folder_sources(FILTERS_SOURCES filters)
texfilter_layer(filters SOURCES ${FILTERS_SOURCES} DEPENDS texfilter_texture)

# --- eval: metrics, references, golden images, reports, benchmarks. The git commit that reports
# and image metadata name is written at every build into a header only run_info.cpp includes
# (rewritten only when it changed).
texfilter_folder_sources(EVAL_SOURCES eval)
texfilter_layer(eval SOURCES ${EVAL_SOURCES} DEPENDS texfilter_filters texfilter_render
  HEAVY_HEADERS <nlohmann/json.hpp> <OpenImageIO/imageio.h> <vulkan/vulkan.h> <glm/glm.hpp>)
set(TEXFILTER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(git_commit
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TEXFILTER_GENERATED_DIR}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${TEXFILTER_GENERATED_DIR}/git_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${TEXFILTER_GENERATED_DIR}/git_commit.h
  COMMENT "git describe"
  VERBATIM)
add_dependencies(texfilter_eval git_commit)
set_property(SOURCE eval/run_info.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${TEXFILTER_GENERATED_DIR})

# --- reload: file watching and hot reload of shaders and textures.
texfilter_folder_sources(RELOAD_SOURCES reload)
texfilter_layer(reload SOURCES ${RELOAD_SOURCES} DEPENDS texfilter_render)

# --- view: the interactive viewer (GLFW window, swapchain, compositor).
texfilter_folder_sources(VIEW_SOURCES view)
texfilter_layer(view SOURCES ${VIEW_SOURCES} DEPENDS texfilter_eval texfilter_reload glfw)

# --- cli: the commands; main.cpp alone is the program (../CMakeLists.txt).
texfilter_folder_sources(CLI_SOURCES cli)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
texfilter_layer(cli SOURCES ${CLI_SOURCES} DEPENDS texfilter_view CLI11::CLI11
  HEAVY_HEADERS <CLI/CLI.hpp> <nlohmann/json.hpp> <vulkan/vulkan.h> <glm/glm.hpp>)

# Every layer linked whole into an empty program with nothing but the layers it names: a call into
# a layer it does not link (an upward include's function) is an undefined symbol here.
option(TEXFILTER_LAYER_LINK_CHECK "Link every layer on its own to catch calls into layers it does not link" ON)
if(TEXFILTER_LAYER_LINK_CHECK)
  foreach(layer core scene texture_decode texture_files shaderc vk texture render filters eval reload view cli)
    add_executable(texfilter_layer_${layer} ${CMAKE_SOURCE_DIR}/cmake/layer_link_check.cpp)
    target_link_libraries(texfilter_layer_${layer} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,texfilter_${layer}>")
  endforeach()
endif()
