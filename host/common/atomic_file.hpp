// Writes a whole file or nothing: data goes to a temporary file in the same
// folder, is flushed to disk, then renamed over the destination. An earlier
// file of that name survives any failure.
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
