// The viewer's frame loop, input, window title and the text drawn into the image.
#include "view/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/errors.h"
#include "core/output_error.h"
#include "core/stop_request.h"
#include "eval/image_writer.h"
#include "reload/reload_controller.h"
#include "render/device_fit.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"
#include "view/compositor.h"
#include "view/swapchain.h"
#include "view/window.h"
#include "view_types.h"
#include "vk/descriptor_arena.h"
#include "vk/image_readback.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

constexpr float kLodBiasStep = 0.25f;
constexpr uint32_t kBorder = 4;  // pixels around the image, red while something fails to load
const VkClearColorValue kBorderOk{{0.02f, 0.02f, 0.02f, 1.0f}};
const VkClearColorValue kBorderError{{0.7f, 0.0f, 0.0f, 1.0f}};

struct KeyName {
  const char* name;
  int key;
};
const KeyName kKeyNames[] = {{"right", GLFW_KEY_RIGHT},  {"left", GLFW_KEY_LEFT}, {"t", GLFW_KEY_T},
                             {"s", GLFW_KEY_S},          {"d", GLFW_KEY_D},       {"p", GLFW_KEY_P},
                             {"+", GLFW_KEY_EQUAL},      {"-", GLFW_KEY_MINUS},   {"r", GLFW_KEY_R},
                             {"c", GLFW_KEY_C},          {"h", GLFW_KEY_H},       {"q", GLFW_KEY_Q},
                             {"escape", GLFW_KEY_ESCAPE}};

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

std::string viewerKeyHelp() {
  return "Keys:\n"
         "  Right / Left   next / previous filter mode (the scene's, then every other available one)\n"
         "  T              toggle between a custom mode and its hardware twin (trilinear <-> hw-trilinear)\n"
         "  S              split screen: the custom mode left, its hardware twin right\n"
         "  D              amplified difference |custom - hardware| x --diff-gain\n"
         "  P              perspective-correct / affine texture coordinates\n"
         "  + / -          LOD bias up / down by 0.25\n"
         "  mouse drag     orbit the camera around its target; mouse wheel: dolly in / out\n"
         "  R              reset camera, LOD bias and interpolation to the scene's\n"
         "  C              screenshot of the view as PNG into --screenshot-dir\n"
         "  H              print these keys\n"
         "  Q / Escape     quit\n"
         "Shaders (--shader-dir) and the scene file are watched: a saved change is recompiled and shown; "
         "on an error the last good state stays, the border turns red, and the title and a box in the image name the "
         "error.";
}

int viewerKeyByName(const std::string& name) {
  for (const auto& k : kKeyNames)
    if (name == k.name) return k.key;
  std::string names;
  for (const auto& k : kKeyNames) names += std::string(names.empty() ? "" : ", ") + k.name;
  throw InputError("--keys: unknown key '" + name + "'; expected one of " + names);
}

Viewer::Viewer(ViewerOptions options, DeviceOptions device_options, const fs::path& shader_dir)
    : options_(std::move(options)) {
  // A bad scene is reported before a window opens.
  SceneDesc first = options_.load_scene(options_.scene_file);
  uint32_t width = std::clamp<uint32_t>(first.width + 2 * kBorder, 160, 1600);
  uint32_t height = std::clamp<uint32_t>(first.height + 2 * kBorder, 120, 1200);
  window_ = std::make_unique<Window>(width, height, "texfilter view: " + first.name);
  device_options.instance_extensions = Window::requiredInstanceExtensions();
  device_options.swapchain = true;
  device_ = std::make_unique<Device>(device_options);
  swapchain_ = std::make_unique<Swapchain>(*device_, window_->createSurface(device_->instance()));
  shaders_ = std::make_unique<ShaderLibrary>(shader_dir);
  compositor_ = std::make_unique<Compositor>(*device_, *shaders_);
  if (!compositor_->textMissing().empty())
    std::cerr << "texfilter: warning: view: " << compositor_->textMissing() << "\n";

  ReloadOptions reload;
  reload.scene_file = options_.scene_file;
  reload.load_scene = options_.load_scene;
  reload.rebuild_mips = options_.rebuild_mips;
  reload.modes_for = [this](const SceneDesc& scene) { return modesFor(scene); };
  reload.caller_shaders = {Compositor::kShader};
  controller_ = std::make_unique<ReloadController>(*device_, *shaders_, reload);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = device_->queueFamily();
  VK_CHECK(vkCreateCommandPool(device_->device(), &pool_info, nullptr, &pool_));
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device_->device(), &alloc, &cmd_));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VK_CHECK(vkCreateFence(device_->device(), &fence_info, nullptr, &fence_));
  VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VK_CHECK(vkCreateSemaphore(device_->device(), &semaphore_info, nullptr, &acquired_));
  resetToScene();
}

Viewer::~Viewer() {
  if (device_ && device_->device()) {
    vkDeviceWaitIdle(device_->device());
    if (acquired_) vkDestroySemaphore(device_->device(), acquired_, nullptr);
    if (fence_) vkDestroyFence(device_->device(), fence_, nullptr);
    if (pool_) vkDestroyCommandPool(device_->device(), pool_, nullptr);
  }
}

std::vector<FilterMode> Viewer::modesFor(const SceneDesc& scene) const {
  bool all_2d = std::all_of(scene.objects.begin(), scene.objects.end(),
                            [&](const ObjectDesc& o) { return scene.textures.at(o.texture).dimension == 2; });
  std::vector<FilterMode> modes;
  auto offer = [&](const FilterMode& mode, bool from_scene) {
    if (!from_scene && !all_2d && mode.twoDimensionalOnly()) return;
    // A mode the device cannot run is not offered; the scene's own ones say so.
    if (std::string lacks = featureModeLacks(mode, device_->capabilities()); !lacks.empty()) {
      if (from_scene)
        std::cerr << "texfilter: warning: " << scene.file.string() << ": " << device_->name() << " lacks " << lacks
                  << ", which filter mode '" << mode.name << "' needs; it is not offered\n";
      return;
    }
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) modes.push_back(mode);
  };
  // The scene's own modes first, then the registry's in its viewer order (each custom mode next
  // to its hardware partner, then the hardware-tap versions).
  for (const auto& mode : scene.filters) offer(mode, true);
  for (const auto& mode : viewerOfferedModes()) offer(mode, false);
  return modes;
}

std::optional<size_t> Viewer::findMode(const std::string& name) const {
  for (size_t i = 0; i < modes_.size(); ++i)
    if (modes_[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::pair<size_t, size_t>> Viewer::twinPair(size_t index) const {
  const FilterMode& mode = modes_[index];
  const auto& declared = controller_->scene().declared_filter_modes;
  if (!mode.isHardware()) {
    auto twin = hardwarePartner(mode, declared);
    auto hw = twin ? findMode(twin->name) : std::nullopt;
    if (hw) return std::make_pair(index, *hw);
    return std::nullopt;
  }
  for (size_t i = 0; i < modes_.size(); ++i)
    if (!modes_[i].isHardware() && hardwarePartner(modes_[i], declared) == mode) return std::make_pair(i, index);
  return std::nullopt;
}

void Viewer::resetToScene() {
  const SceneDesc& scene = controller_->scene();
  std::string current = modes_.empty() ? "" : modes_[state_.mode].name;
  modes_ = modesFor(scene);
  if (modes_.empty()) throw InputError(scene.file.string() + ": filters: no filter mode of this scene is available");
  state_.mode = findMode(current).value_or(0);
  if (state_.layout != Layout::Single && !twinPair(state_.mode)) state_.layout = Layout::Single;
  camera_.emplace(scene.camera);
  interpolation_ = scene.interpolation;
  lod_bias_ = scene.sampler.lod_bias;
  compositor_->resize(scene.width, scene.height);
  generation_ = controller_->rendererGeneration();
  if (!tryShow(state_)) tryShow({0, Layout::Single});
  dirty_ = true;
}

bool Viewer::tryShow(ViewState state) {
  try {
    SceneRenderer& renderer = controller_->renderer();
    if (state.layout == Layout::Single) {
      renderer.prepare(modes_[state.mode]);
      try {
        compositor_->prepare();  // for the label; without it the mode is shown unlabelled
      } catch (const InputError& e) {
        std::cout << "view: no label: " << e.what() << std::endl;
      }
    } else {
      auto pair = twinPair(state.mode);
      if (!pair) {
        std::cout << "view: " << modes_[state.mode].name << " has no custom/hardware twin in this view; "
                  << (state.layout == Layout::Split ? "split screen" : "the difference") << " needs both" << std::endl;
        return false;
      }
      renderer.prepare(modes_[pair->first]);
      renderer.prepare(modes_[pair->second]);
      compositor_->prepare();
    }
  } catch (const InputError& e) {
    std::cout << "view: cannot show " << modes_[state.mode].name << ": " << e.what() << std::endl;
    return false;
  }
  state_ = state;
  dirty_ = true;
  return true;
}

void Viewer::handleKey(int key, int mods) {
  SceneRenderer& renderer = controller_->renderer();
  ViewState next = state_;
  switch (key) {
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_LEFT: {
      size_t n = modes_.size();
      // In split/difference views only modes with a twin can be shown: skip the others.
      for (size_t step = 1; step <= n; ++step) {
        next.mode = (state_.mode + (key == GLFW_KEY_RIGHT ? step : n * step - step)) % n;
        if (state_.layout == Layout::Single || twinPair(next.mode)) break;
      }
      tryShow(next);
      break;
    }
    case GLFW_KEY_T: {
      auto pair = twinPair(state_.mode);
      if (!pair) {
        std::cout << "view: " << modes_[state_.mode].name << " has no custom/hardware twin" << std::endl;
        break;
      }
      next.mode = pair->first == state_.mode ? pair->second : pair->first;
      tryShow(next);
      break;
    }
    case GLFW_KEY_S:
    case GLFW_KEY_D: {
      Layout wanted = key == GLFW_KEY_S ? Layout::Split : Layout::Difference;
      next.layout = state_.layout == wanted ? Layout::Single : wanted;
      tryShow(next);
      break;
    }
    case GLFW_KEY_P: {
      Interpolation old = interpolation_;
      interpolation_ = old == Interpolation::Affine ? Interpolation::Perspective : Interpolation::Affine;
      renderer.setInterpolation(interpolation_);
      if (!tryShow(state_)) {
        interpolation_ = old;
        renderer.setInterpolation(old);
      }
      break;
    }
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: {
      bool up = key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD;
      lod_bias_ = std::clamp(lod_bias_ + (up ? kLodBiasStep : -kLodBiasStep), -16.0f, 16.0f);
      renderer.setLodBias(lod_bias_);
      dirty_ = true;
      break;
    }
    case GLFW_KEY_R: {
      const SceneDesc& scene = controller_->scene();
      camera_.emplace(scene.camera);
      renderer.setCamera(scene.camera);
      lod_bias_ = scene.sampler.lod_bias;
      renderer.setLodBias(lod_bias_);
      interpolation_ = scene.interpolation;
      renderer.setInterpolation(interpolation_);
      tryShow(state_);
      dirty_ = true;
      break;
    }
    case GLFW_KEY_C: screenshot_requested_ = true; break;
    case GLFW_KEY_H: std::cout << viewerKeyHelp() << std::endl; break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: window_->requestClose(); break;
    default: break;
  }
  (void)mods;
}

void Viewer::handleInput() {
  auto& events = window_->events();
  SceneRenderer& renderer = controller_->renderer();
  while (!events.empty()) {
    InputEvent event = events.front();
    events.pop_front();
    switch (event.type) {
      case InputEvent::Type::Key: handleKey(event.key, event.mods); break;
      case InputEvent::Type::Drag:
        camera_->orbit(event.dx, event.dy);
        renderer.setCamera(camera_->camera());
        dirty_ = true;
        break;
      case InputEvent::Type::Scroll:
        camera_->dolly(event.dy);
        renderer.setCamera(camera_->camera());
        dirty_ = true;
        break;
    }
  }
}

void Viewer::applyReload(const ReloadReport& report) {
  std::cout << formatReloadReport(report, ++reloads_) << std::flush;
  if (controller_->rendererGeneration() != generation_) {
    resetToScene();
    return;
  }
  if (std::find(report.rebuilt_shaders.begin(), report.rebuilt_shaders.end(), Compositor::kShader) !=
      report.rebuilt_shaders.end())
    compositor_->dropPipeline();  // the controller waited for the device to be idle
  if (!report.rebuilt_shaders.empty() && !tryShow(state_)) tryShow({state_.mode, Layout::Single});
  dirty_ = true;
}

const Image& Viewer::sourceImage() const {
  return state_.layout == Layout::Single && !compositor_->ready() ? controller_->renderer().colorTarget()
                                                                  : compositor_->output();
}

// Lines of at most `columns` characters: the text's own lines, the long ones cut into pieces.
static std::vector<std::string> wrapLines(const std::string& text, size_t columns, size_t max_rows) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line) && lines.size() < max_rows;)
    for (size_t at = 0; (at < line.size() || at == 0) && lines.size() < max_rows; at += columns)
      lines.push_back(line.substr(at, columns));
  return lines;
}

std::vector<TextBox> Viewer::textBoxes() const {
  const SceneDesc& scene = controller_->scene();
  const int width = int(scene.width), height = int(scene.height);
  constexpr int kInset = 3;  // the box's padding (2) and a pixel of the image around it
  std::vector<TextBox> boxes;
  auto pair = twinPair(state_.mode);
  if (state_.layout == Layout::Single || !pair) {
    boxes.push_back({kInset, kInset, 0, width, {modes_[state_.mode].name}, COMPOSE_TEXT_LABEL});
  } else if (state_.layout == Layout::Split) {
    const int split = width / 2;  // the compositor's divider
    boxes.push_back({kInset, kInset, 0, split, {modes_[pair->first].name}, COMPOSE_TEXT_LABEL});
    boxes.push_back({split + 1 + kInset, kInset, split + 1, width, {modes_[pair->second].name}, COMPOSE_TEXT_LABEL});
  } else {
    std::ostringstream label;
    label << "|" << modes_[pair->first].name << " - " << modes_[pair->second].name << "| x" << options_.diff_gain;
    boxes.push_back({kInset, kInset, 0, width, {label.str()}, COMPOSE_TEXT_LABEL});
  }
  const std::string& error = controller_->errorState();
  if (!error.empty()) {
    // At the bottom, under the label, as many lines as fit (at least one).
    const size_t columns = size_t(std::max(1, (width - 2 * kInset) / COMPOSE_GLYPH_WIDTH));
    const size_t rows = size_t(std::max(1, (height - 2 * kInset - COMPOSE_GLYPH_HEIGHT - 4) / COMPOSE_GLYPH_HEIGHT));
    std::vector<std::string> lines = wrapLines(error, columns, rows);
    const int y = std::max(0, height - kInset - int(lines.size()) * COMPOSE_GLYPH_HEIGHT);
    boxes.push_back({kInset, y, 0, width, std::move(lines), COMPOSE_TEXT_ERROR});
  }
  return boxes;
}

void Viewer::recordScene(VkCommandBuffer cmd) {
  SceneRenderer& renderer = controller_->renderer();
  if (compositor_->ready()) compositor_->setText(textBoxes());  // the previous frame is done (fence)
  if (state_.layout == Layout::Single) {
    renderer.recordDraw(cmd, modes_[state_.mode]);
    if (!compositor_->ready()) return;
    compositor_->recordCapture(cmd, renderer.colorTarget(), false);
    compositor_->recordCapture(cmd, renderer.colorTarget(), true);  // bound, not read: its layout must be valid
    compositor_->recordCompose(cmd, COMPOSE_SINGLE, options_.diff_gain);
    return;
  }
  auto pair = twinPair(state_.mode);
  renderer.recordDraw(cmd, modes_[pair->first]);
  compositor_->recordCapture(cmd, renderer.colorTarget(), false);
  renderer.recordDraw(cmd, modes_[pair->second]);
  compositor_->recordCapture(cmd, renderer.colorTarget(), true);
  compositor_->recordCompose(cmd, state_.layout == Layout::Split ? COMPOSE_SPLIT : COMPOSE_DIFFERENCE,
                             options_.diff_gain);
}

void Viewer::recordBlit(VkCommandBuffer cmd, uint32_t image_index) {
  VkImage target = swapchain_->image(image_index);
  VkExtent2D window = swapchain_->extent();
  const SceneDesc& scene = controller_->scene();
  imageBarrier(
      cmd, {target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  const VkClearColorValue& border = controller_->errorState().empty() ? kBorderOk : kBorderError;
  vkCmdClearColorImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &border, 1, &range);
  imageBarrier(cmd, {target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT});

  // 1:1 or an integer zoom with nearest (pixels stay pixels); smaller windows shrink linearly.
  uint32_t margin = window.width > 4 * kBorder && window.height > 4 * kBorder ? kBorder : 0;
  double avail_w = double(window.width - 2 * margin), avail_h = double(window.height - 2 * margin);
  double scale = std::min(avail_w / scene.width, avail_h / scene.height);
  if (scale >= 1.0) scale = std::floor(scale);
  int32_t w = std::max(1, int32_t(std::lround(scene.width * scale)));
  int32_t h = std::max(1, int32_t(std::lround(scene.height * scale)));
  int32_t x = (int32_t(window.width) - w) / 2, y = (int32_t(window.height) - h) / 2;
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(scene.width), int32_t(scene.height), 1};
  blit.dstSubresource = blit.srcSubresource;
  blit.dstOffsets[0] = {x, y, 0};
  blit.dstOffsets[1] = {x + w, y + h, 1};
  bool linear = scale < 1.0 && device_->formatSupports(VK_FORMAT_R32G32B32A32_SFLOAT,
                                                       VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  vkCmdBlitImage(cmd, sourceImage().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
  imageBarrier(cmd, {target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0});
}

bool Viewer::drawFrame() {
  if (recreate_swapchain_ || window_->takeResized() || !swapchain_->valid() || swapchain_->surfaceSizeChanged()) {
    if (!swapchain_->recreate(window_->framebufferSize())) return false;  // no area (minimised)
    recreate_swapchain_ = false;
  }
  uint32_t index = 0;
  Swapchain::Status status = swapchain_->acquire(acquired_, &index);
  if (status == Swapchain::Status::OutOfDate) {
    recreate_swapchain_ = true;
    return false;
  }
  if (controller_->errorState() != drawn_error_) dirty_ = true;  // the error is drawn into the image
  bool draw = dirty_;
  if (draw) drawn_error_ = controller_->errorState();
  frame_start_ = std::chrono::steady_clock::now();
  // cmd_ is not pending (reset requires it), so the descriptor sets it used last frame may go.
  device_->descriptorArena().releaseSets(cmd_);
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  if (draw) recordScene(cmd_);
  recordBlit(cmd_, index);
  VK_CHECK(vkEndCommandBuffer(cmd_));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = acquired_;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain_->renderFinished(index);
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkResetFences(device_->device(), 1, &fence_));
  VK_CHECK(vkQueueSubmit2(device_->queue(), 1, &submit, fence_));
  Swapchain::Status presented = swapchain_->present(index);
  if (status == Swapchain::Status::Suboptimal || presented != Swapchain::Status::Ok) recreate_swapchain_ = true;
  drew_last_frame_ = draw;
  if (draw) ++frames_drawn_;
  dirty_ = false;
  ++frames_presented_;
  if (screenshot_requested_) saveScreenshot();
  return true;
}

void Viewer::saveScreenshot() {
  screenshot_requested_ = false;
  VK_CHECK(vkWaitForFences(device_->device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  const SceneDesc& scene = controller_->scene();
  std::vector<uint8_t> bytes = readImageLevel(*device_, sourceImage(), 0, 16, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  std::vector<float> rgba(bytes.size() / sizeof(float));
  std::memcpy(rgba.data(), bytes.data(), bytes.size());
  std::string view = modes_[state_.mode].name;
  if (state_.layout == Layout::Split) view = "split-" + view;
  if (state_.layout == Layout::Difference) view = "diff-" + view;
  fs::path path;
  do {
    path = options_.screenshot_dir / (scene.name + "-" + view + "-" + std::to_string(++screenshots_) + ".png");
  } while (fs::exists(path));
  try {
    ensureWritableDirectory(options_.screenshot_dir);
    writePngSrgb(path, scene.width, scene.height, rgba);
    std::cout << "view: screenshot " << path.string() << std::endl;
  } catch (const InputError& e) {
    std::cout << "view: screenshot failed: " << e.what() << std::endl;
  } catch (const OutputError& e) {  // a full disk: the window keeps running
    std::cout << "view: screenshot failed: " << e.what() << std::endl;
  }
}

std::string Viewer::describeView() const {
  const std::string& name = modes_[state_.mode].name;
  auto pair = twinPair(state_.mode);
  std::ostringstream out;
  if (state_.layout == Layout::Single || !pair) {
    out << name;
  } else if (state_.layout == Layout::Split) {
    out << "split: " << modes_[pair->first].name << " | " << modes_[pair->second].name;
  } else {
    out << "difference x" << options_.diff_gain << ": " << modes_[pair->first].name << " - "
        << modes_[pair->second].name;
  }
  if (interpolation_ == Interpolation::Affine) out << " | affine";
  if (lod_bias_ != 0.0f) out << " | LOD bias " << std::showpos << lod_bias_ << std::noshowpos;
  return out.str();
}

void Viewer::updateTitle() {
  std::ostringstream title;
  title << "texfilter view: " << controller_->scene().name << " | " << describeView() << " | " << std::fixed
        << std::setprecision(1) << frame_ms_ << " ms";
  std::string error = controller_->errorState();
  if (!error.empty()) title << " | ERROR " << firstLine(error).substr(0, 160);
  window_->setTitle(title.str());
}

void Viewer::run() {
  const VkExtent2D initial = window_->framebufferSize();
  const VkExtent2D resize_sizes[] = {{initial.width / 2 + 1, initial.height / 2 + 1},
                                     {initial.width * 3 / 2, initial.height},
                                     {97, 61},
                                     {initial.width, initial.height * 3 / 2},
                                     initial};
  uint64_t loops = 0, resizes = 0;
  while (!window_->shouldClose() && !stopRequested()) {
    if (options_.frames && frames_presented_ >= options_.frames) break;
    // The previous frame must be done before its resources are touched again.
    VK_CHECK(vkWaitForFences(device_->device(), 1, &fence_, VK_TRUE, UINT64_MAX));
    if (drew_last_frame_) {
      frame_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start_).count();
      drew_last_frame_ = false;
    }
    bool scripted = loops < options_.keys.size();
    if (scripted) window_->events().push_back({InputEvent::Type::Key, options_.keys[loops], 0, 0, 0});
    if (options_.resize_test && loops % 4 == 2) {
      VkExtent2D size = resize_sizes[resizes++ % std::size(resize_sizes)];
      window_->setSize(size.width, size.height);
    }
    ++loops;
    bool idle = !dirty_ && !scripted && !options_.frames && window_->events().empty();
    if (idle)
      window_->waitEvents(0.05);  // an idle viewer sleeps, but still polls the watcher
    else
      window_->pollEvents();

    if (auto report = controller_->poll(std::chrono::milliseconds(0))) applyReload(*report);
    handleInput();
    if (window_->shouldClose()) break;
    updateTitle();
    if (!drawFrame()) window_->waitEvents(0.01);
  }
  VK_CHECK(vkDeviceWaitIdle(device_->device()));
  std::cout << "view: " << frames_presented_ << " frames presented (" << frames_drawn_ << " drawn), "
            << swapchain_->recreations() << " swapchain creations, last draw " << std::fixed << std::setprecision(1)
            << frame_ms_ << " ms, " << reloads_ << " reloads" << std::endl;
}

}  // namespace tf
