// The interactive viewer behind `texfilter view`: a window showing the scene with one filter
// mode, its hardware twin, both side by side or their amplified difference, driven by keys and
// the mouse, with hot reload of shaders and scene (ReloadController) between frames.
//
// One frame is in flight at a time (the renderer has one colour target): each frame waits for
// the last, applies reloads and input, redraws the scene only when something changed, and blits
// the scene image into the swapchain image at 1:1 or an integer zoom (pixels stay pixels; a
// window smaller than the image shrinks it with a linear blit). The border around it turns red
// while a shader or the scene fails to load, and the title says why.
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/filter_registry.h"
#include "scene/scene.h"
#include "view/compositor.h"
#include "view/orbit_camera.h"
#include "vk/device.h"

namespace tf {

class Image;
class ReloadController;
class ShaderLibrary;
class Swapchain;
class Window;
struct ReloadReport;

struct ViewerOptions {
  std::filesystem::path scene_file;
  std::function<SceneDesc(const std::filesystem::path&)> load_scene;  // with the command's overrides
  bool rebuild_mips = false;
  uint64_t frames = 0;       // stop after this many presented frames (0: when closed)
  bool resize_test = false;  // resize the window every few frames
  std::vector<int> keys;     // GLFW key codes pressed one per frame from the start
  std::filesystem::path screenshot_dir = ".";
  float diff_gain = 8.0f;
};

// The key list printed by `texfilter view --help` and the H key.
std::string viewerKeyHelp();
// The key codes for `--keys` names (right, left, t, s, d, p, +, -, r, c, h, q, escape).
int viewerKeyByName(const std::string& name);

class Viewer {
 public:
  // Opens the window (DeviceError without a display), creates the device with surface support
  // and loads the scene (InputError for a bad one).
  Viewer(ViewerOptions options, DeviceOptions device_options, const std::filesystem::path& shader_dir);
  ~Viewer();

  // The frame loop; returns when the window is closed, Q is pressed, the frame count is reached
  // or SIGINT/SIGTERM arrives.
  void run();
  const Device& device() const { return *device_; }

 private:
  enum class Layout { Single, Split, Difference };
  struct ViewState {
    size_t mode = 0;
    Layout layout = Layout::Single;
  };

  void resetToScene();
  std::vector<FilterMode> modesFor(const SceneDesc& scene) const;
  std::optional<size_t> findMode(const std::string& name) const;
  // The (custom, hardware) pair of the current mode, if both exist.
  std::optional<std::pair<size_t, size_t>> twinPair(size_t mode) const;
  bool tryShow(ViewState state);  // prepares what `state` draws; on failure keeps the old state
  void handleKey(int key, int mods);
  void handleInput();
  void applyReload(const ReloadReport& report);
  bool drawFrame();
  void recordScene(VkCommandBuffer cmd);
  std::vector<TextBox> textBoxes() const;  // the mode names and the error, drawn into the image
  const Image& sourceImage() const;
  void recordBlit(VkCommandBuffer cmd, uint32_t image_index);
  void saveScreenshot();
  std::string describeView() const;
  void updateTitle();

  ViewerOptions options_;
  std::unique_ptr<Window> window_;
  std::unique_ptr<Device> device_;
  std::unique_ptr<ShaderLibrary> shaders_;
  std::unique_ptr<Swapchain> swapchain_;
  std::unique_ptr<ReloadController> controller_;
  std::unique_ptr<Compositor> compositor_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;

  std::vector<FilterMode> modes_;
  ViewState state_;
  std::optional<OrbitCamera> camera_;
  Interpolation interpolation_ = Interpolation::Perspective;
  float lod_bias_ = 0.0f;
  bool dirty_ = true;             // the scene image must be redrawn
  std::string drawn_error_;       // the error text in the image drawn last
  bool drew_last_frame_ = false;  // for the frame time, measured when its fence signals
  std::chrono::steady_clock::time_point frame_start_{};
  double frame_ms_ = 0;
  bool screenshot_requested_ = false;
  bool recreate_swapchain_ = true;
  uint64_t generation_ = 0;
  uint64_t reloads_ = 0;
  uint64_t frames_presented_ = 0;
  uint64_t frames_drawn_ = 0;
  uint64_t screenshots_ = 0;
};

}  // namespace tf
