// Writes small synthetic netCDF files for bad-input tests: dimensions,
// variables with data and text/number attributes, in a few lines each.
#pragma once

#include <netcdf.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace glidepath::test {

class NetcdfBuilder {
public:
    explicit NetcdfBuilder(const std::string& path) : path_(path) {
        check(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &ncid_));
    }
    ~NetcdfBuilder() { close(); }

    NetcdfBuilder& dim(const std::string& name, std::size_t length) {
        int id;
        check(nc_def_dim(ncid_, name.c_str(), length, &id));
        dims_[name] = id;
        return *this;
    }
    // Defines a variable; data must have the product of the dims' lengths.
    NetcdfBuilder& var(const std::string& name, nc_type type, const std::vector<std::string>& dims,
                       const std::vector<double>& data,
                       const std::map<std::string, std::string>& text_attributes = {},
                       const std::map<std::string, double>& number_attributes = {}) {
        std::vector<int> ids;
        for (const std::string& d : dims) ids.push_back(dims_.at(d));
        int id;
        check(nc_def_var(ncid_, name.c_str(), type, static_cast<int>(ids.size()), ids.data(), &id));
        for (const auto& [key, value] : text_attributes) check(nc_put_att_text(ncid_, id, key.c_str(), value.size(), value.c_str()));
        for (const auto& [key, value] : number_attributes) {
            if (key == "_FillValue") {
                if (type == NC_FLOAT) {
                    const float f = static_cast<float>(value);
                    check(nc_def_var_fill(ncid_, id, 0, &f));
                } else if (type == NC_SHORT) {
                    const short s = static_cast<short>(value);
                    check(nc_def_var_fill(ncid_, id, 0, &s));
                } else {
                    check(nc_def_var_fill(ncid_, id, 0, &value));
                }
            } else {
                check(nc_put_att_double(ncid_, id, key.c_str(), type == NC_SHORT ? NC_DOUBLE : type, 1, &value));
            }
        }
        pending_.push_back({id, data});
        return *this;
    }
    void close() {
        if (ncid_ < 0) return;
        check(nc_enddef(ncid_));
        for (const auto& [id, data] : pending_) {
            if (!data.empty()) check(nc_put_var_double(ncid_, id, data.data()));
        }
        check(nc_close(ncid_));
        ncid_ = -1;
    }

private:
    void check(int code) {
        if (code != NC_NOERR && code != NC_ERANGE) throw std::runtime_error(path_ + ": " + nc_strerror(code));
    }
    std::string path_;
    int ncid_ = -1;
    std::map<std::string, int> dims_;
    std::vector<std::pair<int, std::vector<double>>> pending_;
};

// A fresh, empty temporary folder removed at the end of the test.
class TemporaryFolder {
public:
    TemporaryFolder();
    ~TemporaryFolder();
    std::string path(const std::string& name) const { return path_ + "/" + name; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

}  // namespace glidepath::test
