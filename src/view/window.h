// A resizable GLFW window for Vulkan (no client API) with its VkSurfaceKHR, and its input as a
// queue of events (keys, mouse drags, wheel steps) the viewer consumes once per frame.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

struct GLFWwindow;

namespace tf {

struct InputEvent {
  enum class Type { Key, Drag, Scroll };
  Type type = Type::Key;
  int key = 0;    // Key: a GLFW_KEY_* code
  int mods = 0;   // Key: GLFW_MOD_* bits
  double dx = 0;  // Drag: cursor motion in pixels with the left button held; Scroll: 0
  double dy = 0;  // Drag: as dx; Scroll: wheel steps (positive away from the user)
};

class Window {
 public:
  // Initialises GLFW and opens the window. Throws DeviceError with a clear message when there is
  // no display (or GLFW cannot use Vulkan).
  Window(uint32_t width, uint32_t height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The instance extensions the surface needs (VK_KHR_surface and the X11 one).
  static std::vector<const char*> requiredInstanceExtensions();

  // Creates a surface for the window; the caller destroys it (before the instance).
  VkSurfaceKHR createSurface(VkInstance instance);

  bool shouldClose() const;
  void requestClose();
  void pollEvents();
  void waitEvents(double timeout_seconds);
  void setTitle(const std::string& title);
  void setSize(uint32_t width, uint32_t height);
  VkExtent2D framebufferSize() const;
  // True once after the framebuffer size changed (the swapchain must be recreated).
  bool takeResized();

  std::deque<InputEvent>& events() { return events_; }

 private:
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onButton(GLFWwindow* window, int button, int action, int mods);
  static void onScroll(GLFWwindow* window, double dx, double dy);
  static void onFramebufferSize(GLFWwindow* window, int width, int height);

  GLFWwindow* window_ = nullptr;
  std::string title_;
  std::deque<InputEvent> events_;
  bool dragging_ = false;
  double last_x_ = 0, last_y_ = 0;
  bool resized_ = false;
};

}  // namespace tf
