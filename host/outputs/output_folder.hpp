// An output folder replaced whole or not at all: files are written into a
// fresh temporary folder beside it, which then takes the folder's place; on
// any failure the temporary folder is removed and the old folder stays.
#pragma once

#include <string>

namespace glidepath {

class OutputFolder {
public:
    // Creates the temporary folder next to `destination`; throws InputError
    // if the parent folder is missing or not writable, or destination is a file.
    explicit OutputFolder(const std::string& destination);
    // Removes the temporary folder unless committed.
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    // Where to write the files now.
    const std::string& path() const { return temporary_; }
    // Puts the written folder in place of the destination.
    void commit();

private:
    std::string destination_, temporary_;
    bool committed_ = false;
};

}  // namespace glidepath
