// libFuzzer target: any bytes as a scene file. The parser must either return a scene or throw
// InputError (exit 2 with a one-line message); any other exception, a crash, a leak or
// undefined behaviour is a bug. File textures resolve against a folder that does not exist.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.h"
#include "scene/scene_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tf::SceneDesc scene = tf::parseSceneText(text, "/nonexistent-texfilter-fuzz/scene.json");
    // A parsed scene keeps the limits the renderer relies on.
    if (scene.objects.empty() || scene.objects.size() > tf::kMaxObjects || scene.textures.empty() ||
        scene.filters.empty() || scene.width == 0 || scene.height == 0)
      __builtin_trap();
  } catch (const tf::InputError& e) {
    const std::string message = e.what();
    if (message.empty() || message.find('\n') != std::string::npos) __builtin_trap();  // one line
  }
  return 0;
}
