#pragma once
#include <stdexcept>
#include <string>

namespace hlpm {

// A scene that cannot run. what() reads "FILE:LINE: key: value: allowed range".
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, long line, const std::string& key, const std::string& value,
             const std::string& allowed)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + key + ": " + value + ": " + allowed) {}
};

}  // namespace hlpm
