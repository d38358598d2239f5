#include "render/module_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/module_abi.hpp"

namespace hlpm::render {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> candidates() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("HLPM_RENDER_MODULE"); env && *env) out.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / kModuleFile);
    out.push_back(exe.parent_path().parent_path() / "lib" / "hlpm" / kModuleFile);
  }
  return out;
}

}  // namespace

fs::path find_render_module() {
  for (const fs::path& p : candidates()) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return {};
}

std::unique_ptr<FrameRenderer> load_frame_renderer(const RenderSettings& settings) {
  const fs::path file = find_render_module();
  if (file.empty()) {
    std::string where;
    for (const fs::path& p : candidates()) where += (where.empty() ? "" : ", ") + p.string();
    throw RenderError("the renderer module " + std::string(kModuleFile) + " was not found (looked in " + where +
                      "); build the hlpm_render_module target or set HLPM_RENDER_MODULE");
  }
  // The module stays loaded for the life of the process: renderers it created may outlive
  // any handle we could close.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw RenderError("loading " + file.string() + " failed: " + dlerror());
  auto entry = reinterpret_cast<ModuleEntry>(dlsym(handle, kModuleEntry));
  if (!entry) throw RenderError(file.string() + " has no " + kModuleEntry + " (not an hlpm render module?)");
  std::unique_ptr<FrameRenderer> renderer;
  std::string error;
  ModuleRequest request;
  request.settings = &settings;
  request.renderer = &renderer;
  request.error = &error;
  if (!entry(&request)) throw RenderError(error);
  return renderer;
}

}  // namespace hlpm::render
