#pragma once
#include <string>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

namespace hlpm {

// Reads and validates a scene file. Every key is checked before anything runs: an unknown
// key, a wrong type or a value out of range throws SceneError ("FILE:LINE: key: value: allowed").
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path);

}  // namespace hlpm
