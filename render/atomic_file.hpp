#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace hlpm::render {

// Writes a file whole or not at all: the bytes go to PATH.partial, which is renamed to PATH once
// closed without error and removed on failure. Throws RenderError "PATH: writing WHAT failed:"
// and the system's message.
void write_file_atomically(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size,
                           const char* what = "PNG");

}  // namespace hlpm::render
