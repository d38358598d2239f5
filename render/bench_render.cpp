// Milliseconds per frame for a lattice of a given size: render (GL draw and read-back) and
// PNG writing timed apart. Usage: hlpm_render_bench [NX NY] [WxH] [frames] [outdir]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_renderer.hpp"
#include "render/png_io.hpp"

int main(int argc, char** argv) {
  using namespace hlpm::render;
  const int nx = argc > 2 ? std::atoi(argv[1]) : 321, ny = argc > 2 ? std::atoi(argv[2]) : 21;
  int w = 1920, h = 1080;
  if (argc > 3) std::sscanf(argv[3], "%dx%d", &w, &h);
  const int frames = argc > 4 ? std::atoi(argv[4]) : 10;
  const std::filesystem::path out = argc > 5 ? argv[5] : std::filesystem::temp_directory_path();
  const double r0 = 0.2, pitch = r0 * std::sqrt(3.0) / 2;
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::vector<double> x(n), y(n), f(n);
  std::vector<std::int16_t> m(n, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
      x[k] = r0 * (i + ((j & 1) ? 0.5 : 0.0));
      y[k] = pitch * j;
      // A crack-like band of damage across the middle rows, the rest intact.
      f[k] = std::abs(j - ny / 2) <= 1 ? static_cast<double>((i * 7 + j) % 7) / 6.0 : 0.0;
    }
  RenderSettings s;
  s.width = w;
  s.height = h;
  auto renderer = create_frame_renderer(s);
  FrameInput in;
  in.count = n;
  in.x = x.data();
  in.y = y.data();
  in.fracture_density = f.data();
  in.material = m.data();
  in.particle_radius = r0 / 2;
  in.title = "bench";
  in.tip = std::array<double, 2>{0.5 * nx * r0, 0.5 * ny * pitch};
  double render_s = 0, png_s = 0;
  std::uintmax_t bytes = 0;
  for (int k = 0; k <= frames; ++k) {
    in.time = k * 1e-5;
    const auto t0 = std::chrono::steady_clock::now();
    const Image& img = renderer->render(in);
    const auto t1 = std::chrono::steady_clock::now();
    const auto file = out / "hlpm_render_bench.png";
    write_png(file, img, s.png_compression);
    const auto t2 = std::chrono::steady_clock::now();
    if (k == 0) continue;  // the first frame compiles shaders and plans the layout
    render_s += std::chrono::duration<double>(t1 - t0).count();
    png_s += std::chrono::duration<double>(t2 - t1).count();
    bytes = std::filesystem::file_size(file);
  }
  std::printf("%zu particles, %dx%d: render %.1f ms, png %.1f ms, total %.1f ms per frame, %.0f KiB\n", n, w, h,
              1e3 * render_s / frames, 1e3 * png_s / frames, 1e3 * (render_s + png_s) / frames, static_cast<double>(bytes) / 1024.0);
  return 0;
}
