#include "render/module_abi.hpp"

extern "C" __attribute__((visibility("default"))) bool hlpm_render_create_v2(hlpm::render::ModuleRequest* r) {
  using hlpm::render::ModuleRequest;
  const ModuleRequest expected;
  if (r->input_size != expected.input_size || r->settings_size != expected.settings_size ||
      r->geometry_size != expected.geometry_size) {
    *r->error = "the render module was built from other sources than this hlpm (rebuild both)";
    return false;
  }
  try {
    *r->renderer = hlpm::render::create_frame_renderer(*r->settings);
    return true;
  } catch (const std::exception& e) {
    *r->error = e.what();
    return false;
  }
}
