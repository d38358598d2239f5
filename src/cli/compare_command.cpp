#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "io/compare.hpp"
#include "render/png_module_abi.hpp"

namespace hlpm::cli {

namespace fs = std::filesystem;

namespace {

// libpng is reached through libhlpm_png.so, beside the executable, so that hlpm itself links
// no libpng (a run without frames maps none; a test checks it).
render::PngModuleEntry load_png_module() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("HLPM_PNG_MODULE"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / render::kPngModuleFile);
    candidates.push_back(exe.parent_path().parent_path() / "lib" / "hlpm" / render::kPngModuleFile);
  }
  std::string where;
  for (const fs::path& p : candidates) {
    where += (where.empty() ? "" : ", ") + p.string();
    if (!fs::is_regular_file(p, ec)) continue;
    void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error("loading " + p.string() + " failed: " + dlerror());
    auto entry = reinterpret_cast<render::PngModuleEntry>(dlsym(handle, render::kPngModuleEntry));
    if (!entry) throw std::runtime_error(p.string() + " has no " + render::kPngModuleEntry);
    return entry;
  }
  throw std::runtime_error("the PNG module " + std::string(render::kPngModuleFile) + " was not found (looked in " +
                           where + "); build the hlpm_png_module target or set HLPM_PNG_MODULE");
}

}  // namespace

int compare_command(const CompareOptions& options) {
  io::PngCodec png;
  render::PngModuleEntry entry = nullptr;
  auto module = [&entry]() {
    if (!entry) entry = load_png_module();
    return entry;
  };
  png.read = [&module](const fs::path& p) {
    render::Image image;
    std::string error;
    render::PngRequest request{false, p.string(), &image, &error};
    if (!module()(&request)) throw std::runtime_error(error);
    return io::RgbImage{image.width, image.height, std::move(image.rgb)};
  };
  png.write = [&module](const fs::path& p, const io::RgbImage& img) {
    render::Image image{img.width, img.height, img.rgb};
    std::string error;
    render::PngRequest request{true, p.string(), &image, &error};
    if (!module()(&request)) throw std::runtime_error(error);
  };
  try {
    const io::CompareTolerances tol = io::load_tolerances(options.tolerances);
    const fs::path report = options.report.empty() ? fs::path(options.run) / "compare" : fs::path(options.report);
    const io::CompareResult r = io::compare_runs(options.run, options.reference, tol, report, png);
    for (const auto& f : r.failures) std::cout << "out of tolerance: " << f << "\n";
    std::cout << "hlpm compare: " << (r.within_tolerance ? "within tolerance" : "OUT OF TOLERANCE") << " ("
              << r.failures.size() << " out of tolerance); report in " << report.string() << "\n";
    return r.within_tolerance ? kExitOk : kExitSimulationFailed;
  } catch (const std::exception& e) {
    std::cerr << "hlpm compare: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace hlpm::cli
