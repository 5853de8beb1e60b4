// A read-only netCDF file with the questions glidepath asks of it: variables,
// dimensions, attributes and hyperslabs, each failure an InputError naming the
// file and variable.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace glidepath {

struct NetcdfDimension {
    std::string name;
    std::size_t length = 0;
};

class NetcdfFile {
public:
    // Opens `path` read-only; throws InputError if it is not a netCDF file.
    explicit NetcdfFile(const std::string& path);
    ~NetcdfFile();
    NetcdfFile(const NetcdfFile&) = delete;
    NetcdfFile& operator=(const NetcdfFile&) = delete;

    const std::string& path() const { return path_; }
    std::vector<std::string> variable_names() const;
    bool has_variable(const std::string& name) const;
    // Dimensions of a variable, outermost first (empty for a scalar).
    std::vector<NetcdfDimension> dimensions(const std::string& variable) const;
    std::optional<std::string> text_attribute(const std::string& variable, const std::string& attribute) const;
    // Numeric attribute values converted to double; nullopt if absent or text.
    std::optional<std::vector<double>> numeric_attribute(const std::string& variable,
                                                         const std::string& attribute) const;
    // Global attribute text (variable "" means global in the two getters too).
    std::optional<std::string> global_text_attribute(const std::string& attribute) const {
        return text_attribute("", attribute);
    }
    // True if the variable's external type is a floating-point type.
    bool is_floating_point(const std::string& variable) const;
    // Raw values (no scale/offset applied) of a hyperslab, converted to double.
    std::vector<double> read(const std::string& variable, const std::vector<std::size_t>& start,
                             const std::vector<std::size_t>& count) const;
    // All values of a variable, converted to double.
    std::vector<double> read_all(const std::string& variable) const;

private:
    int variable_id(const std::string& variable) const;
    std::string path_;
    int ncid_ = -1;
};

}  // namespace glidepath
