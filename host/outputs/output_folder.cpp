#include "outputs/output_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/input_error.hpp"

namespace glidepath {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(const std::string& destination) : destination_(destination) {
    while (destination_.size() > 1 && destination_.back() == '/') destination_.pop_back();
    std::error_code error;
    if (fs::exists(destination_, error) && !fs::is_directory(destination_, error)) {
        throw InputError(destination_ + ": exists and is not a folder");
    }
    std::string pattern = destination_ + ".tmp-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
        throw InputError(destination_ + ": cannot create the output folder there (" + std::strerror(errno) +
                         "); nothing was written");
    }
    temporary_ = pattern;
}

OutputFolder::~OutputFolder() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(temporary_, ignored);
}

void OutputFolder::commit() {
    std::error_code error;
    std::string old;
    if (fs::exists(destination_, error)) {
        std::string pattern = destination_ + ".old-XXXXXX";
        if (mkdtemp(pattern.data()) == nullptr || ::rmdir(pattern.c_str()) != 0 ||
            std::rename(destination_.c_str(), pattern.c_str()) != 0) {
            throw InputError(destination_ + ": cannot move the earlier outputs aside (" + std::strerror(errno) +
                             "); they are unchanged");
        }
        old = pattern;
    }
    if (std::rename(temporary_.c_str(), destination_.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        if (!old.empty()) std::rename(old.c_str(), destination_.c_str());
        throw InputError(destination_ + ": cannot put the new outputs in place (" + reason + "); the earlier ones are unchanged");
    }
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, error);
}

}  // namespace glidepath
