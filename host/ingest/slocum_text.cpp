#include "ingest/slocum_text.hpp"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"

namespace glidepath::slocum {

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::string extension_of(const std::string& path) { return lower(std::filesystem::path(path).extension().string()); }

std::vector<std::uint8_t> read_bytes(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the " + what);
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size < 0 ? 0 : size));
    if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
        throw InputError(path + ": cannot read the " + what);
    }
    return bytes;
}

bool next_line(const std::vector<std::uint8_t>& bytes, std::size_t& at, std::string& line) {
    if (at >= bytes.size()) return false;
    const auto* begin = bytes.data() + at;
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(begin, '\n', bytes.size() - at));
    if (end == nullptr) return false;
    line.assign(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(end - begin));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at += static_cast<std::size_t>(end - begin) + 1;
    return true;
}

std::string trim(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t") + 1 - first);
}

}  // namespace glidepath::slocum
