// Writes a whole file or nothing (onboard/base/file_replacement.hpp does it, for host
// and glider alike); here failures become InputError messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glidepath {

// Throws InputError naming `path` if the folder is missing or unwritable or
// the disk is full; the destination is then untouched.
void write_file_atomically(const std::string& path, const std::uint8_t* bytes, std::size_t size_bytes);
void write_file_atomically(const std::string& path, const std::string& text);

// Reads a whole file; throws InputError naming `path`.
std::vector<std::uint8_t> read_file_bytes(const std::string& path);

}  // namespace glidepath
