// OpenImageIO TextureSystem lookups from the G-buffer, on a few threads.
#include "eval/oiio_peer.h"

#include <OpenImageIO/texture.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "core/errors.h"
#include "core/temporary_files.h"
#include "eval/mip_chain_writer.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/image_readback.h"

namespace tf {

namespace {

OIIO::TextureOpt::Wrap oiioWrap(WrapMode wrap) {
  switch (wrap) {
    case WrapMode::Repeat: return OIIO::TextureOpt::WrapPeriodic;
    case WrapMode::MirroredRepeat: return OIIO::TextureOpt::WrapMirror;
    case WrapMode::ClampToEdge: return OIIO::TextureOpt::WrapClamp;
    case WrapMode::ClampToBorder: return OIIO::TextureOpt::WrapBlack;  // black: RGB 0 like both black borders
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

std::string fileSafe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return out;
}

}  // namespace

struct OiioPeer::Impl {
  struct TextureFile {
    std::filesystem::path path;
    uint32_t width = 1;
    uint32_t height = 1;
  };
  std::vector<TextureFile> files;  // per object
  std::vector<std::filesystem::path> written;
  // Scratch files of up to ~90 MB: removed by SIGINT/SIGTERM too, not only by the destructor.
  std::vector<std::unique_ptr<TemporaryFileRegistration>> registrations;
  std::array<WrapMode, 3> wrap{};
  OIIO::TextureSystem* system = nullptr;
  uint32_t levels = 1;
};

std::optional<std::string> oiioPeerUnsupported(const SceneDesc& scene) {
  for (const auto& object : scene.objects)
    if (scene.textures.at(object.texture).dimension == 3)
      return "texture '" + object.texture + "' is 3D (the peer filters 1D and 2D textures)";
  return std::nullopt;
}

OiioPeer::OiioPeer(const Device& device, const SceneRenderer& renderer, const std::filesystem::path& work_dir)
    : impl_(std::make_unique<Impl>()) {
  const SceneDesc& scene = renderer.scene();
  if (auto why = oiioPeerUnsupported(scene)) throw InputError(scene.file.string() + ": CPU peer: " + *why);
  impl_->wrap = scene.sampler.wrap;
  std::map<std::string, std::filesystem::path> by_texture;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const GpuTexture& texture = renderer.objectTexture(i);
    auto it = by_texture.find(texture.name);
    if (it == by_texture.end()) {
      std::vector<TexelImage> levels = readBackLevels(device, texture);
      auto path = work_dir / (".oiio-peer-" + std::to_string(::getpid()) + "-" + fileSafe(scene.name) + "-" +
                              fileSafe(texture.name) + ".exr");
      // Registered before it exists: a signal between the write's rename and a later registration
      // would leave the file behind.
      impl_->registrations.push_back(std::make_unique<TemporaryFileRegistration>(path));
      writeMipChainFile(path, levels, texture.color_space, /*uncompressed=*/true);
      impl_->written.push_back(path);
      impl_->levels = texture.levels;
      it = by_texture.emplace(texture.name, path).first;
    }
    impl_->files.push_back({it->second, texture.extent.width, texture.extent.height});
  }
  impl_->system = OIIO::TextureSystem::create(false);
  impl_->system->attribute("max_memory_MB", 2048.0f);
  impl_->system->attribute("automip", 0);  // the file's own levels, never OIIO's
}

OiioPeer::~OiioPeer() {
  if (impl_->system) OIIO::TextureSystem::destroy(impl_->system);
  for (const auto& path : impl_->written) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
}

std::string OiioPeer::describe() const {
  return "OpenImageIO " OIIO_VERSION_STRING
         " TextureSystem on the device-built mip chain written to a tiled, uncompressed OpenEXR file (linear "
         "float) by the `texfilter mips` writer";
}

std::vector<float> OiioPeer::filter(const GBuffer& g, OiioMode mode, int threads, glm::vec4 background,
                                    double* wall_ms) {
  std::vector<float> out(size_t(g.width) * g.height * 4);
  OIIO::TextureSystem* ts = impl_->system;
  auto worker = [&](int first_row) {
    OIIO::TextureSystem::Perthread* thread_info = ts->create_thread_info();
    std::vector<OIIO::TextureSystem::TextureHandle*> handles;
    for (const auto& file : impl_->files)
      handles.push_back(ts->get_texture_handle(OIIO::ustring(file.path.string()), thread_info));
    OIIO::TextureOpt opt;
    opt.swrap = oiioWrap(impl_->wrap[0]);
    opt.twrap = oiioWrap(impl_->wrap[1]);
    opt.interpmode = OIIO::TextureOpt::InterpBilinear;
    opt.mipmode = mode == OiioMode::Aniso16 ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeTrilinear;
    opt.anisotropic = 16;
    for (uint32_t y = uint32_t(first_row); y < g.height; y += uint32_t(threads))
      for (uint32_t x = 0; x < g.width; ++x) {
        float* result = &out[(size_t(y) * g.width + x) * 4];
        int object = g.object(x, y);
        if (object < 0) {
          for (int c = 0; c < 4; ++c) result[c] = background[c];
          continue;
        }
        const auto& file = impl_->files[size_t(object)];
        glm::vec3 c = g.at(g.coord, x, y), dx = g.at(g.dx, x, y), dy = g.at(g.dy, x, y);
        // The G-buffer's derivatives are in texels of level 0; OIIO wants normalized s, t.
        float w = float(file.width), h = float(file.height);
        bool one_d = file.height == 1;
        float t = one_d ? 0.5f : c.y;
        if (!ts->texture(handles[size_t(object)], thread_info, opt, c.x, t, dx.x / w, one_d ? 0.0f : dx.y / h, dy.x / w,
                         one_d ? 0.0f : dy.y / h, 4, result))
          for (int k = 0; k < 4; ++k) result[k] = std::nanf("");  // a failed lookup counts as non-finite
      }
    ts->destroy_thread_info(thread_info);
  };
  auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& thread : pool) thread.join();
  if (wall_ms) *wall_ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tf
