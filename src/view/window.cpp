// GLFW window, surface and input callbacks.
#include "view/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>

#include "core/errors.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

std::string g_glfw_error;
void onGlfwError(int code, const char* description) {
  g_glfw_error =
      std::string(description ? description : "unknown error") + " (GLFW error " + std::to_string(code) + ")";
}

std::string noDisplayHint() {
  const char* display = std::getenv("DISPLAY");
  return std::string(display && *display ? "DISPLAY is '" + std::string(display) + "'" : "DISPLAY is not set") +
         "; run under an X server (xvfb-run -a texfilter view ...) or use 'texfilter watch' without a window";
}

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) : title_(title) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) throw DeviceError("cannot open a window: " + g_glfw_error + "; " + noDisplayHint());
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw DeviceError("cannot open a window: GLFW finds no Vulkan loader or surface support: " + g_glfw_error);
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw DeviceError("cannot open a window: " + g_glfw_error + "; " + noDisplayHint());
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetFramebufferSizeCallback(window_, onFramebufferSize);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> Window::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw DeviceError("cannot open a window: GLFW knows no Vulkan surface extension: " + g_glfw_error);
  return std::vector<const char*>(names, names + count);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS)
    throw DeviceError(std::string("cannot create a Vulkan surface for the window (") + vkResultName(result) +
                      "): " + g_glfw_error);
  return surface;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::waitEvents(double timeout_seconds) { glfwWaitEventsTimeout(timeout_seconds); }

void Window::setTitle(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  glfwSetWindowTitle(window_, title.c_str());
}

void Window::setSize(uint32_t width, uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }

VkExtent2D Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

bool Window::takeResized() {
  bool resized = resized_;
  resized_ = false;
  return resized;
}

void Window::onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  self->events_.push_back({InputEvent::Type::Key, key, mods, 0, 0});
}

void Window::onCursor(GLFWwindow* window, double x, double y) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  if (self->dragging_) self->events_.push_back({InputEvent::Type::Drag, 0, 0, x - self->last_x_, y - self->last_y_});
  self->last_x_ = x;
  self->last_y_ = y;
}

void Window::onButton(GLFWwindow* window, int button, int action, int) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  self->dragging_ = action == GLFW_PRESS;
  glfwGetCursorPos(window, &self->last_x_, &self->last_y_);
}

void Window::onScroll(GLFWwindow* window, double, double dy) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  self->events_.push_back({InputEvent::Type::Scroll, 0, 0, 0, dy});
}

void Window::onFramebufferSize(GLFWwindow* window, int, int) {
  static_cast<Window*>(glfwGetWindowUserPointer(window))->resized_ = true;
}

}  // namespace tf
