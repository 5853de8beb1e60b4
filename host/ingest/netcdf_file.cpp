#include "ingest/netcdf_file.hpp"

#include <netcdf.h>

#include "common/input_error.hpp"

namespace glidepath {

namespace {

std::string nc_message(int code) { return nc_strerror(code); }

}  // namespace

NetcdfFile::NetcdfFile(const std::string& path) : path_(path) {
    const int code = nc_open(path.c_str(), NC_NOWRITE, &ncid_);
    if (code != NC_NOERR) {
        ncid_ = -1;
        throw InputError(path + ": cannot open as netCDF: " + nc_message(code));
    }
}

NetcdfFile::~NetcdfFile() {
    if (ncid_ >= 0) nc_close(ncid_);
}

int NetcdfFile::variable_id(const std::string& variable) const {
    if (variable.empty()) return NC_GLOBAL;
    int varid = -1;
    const int code = nc_inq_varid(ncid_, variable.c_str(), &varid);
    if (code != NC_NOERR) throw InputError(path_ + ": variable '" + variable + "' not found");
    return varid;
}

std::vector<std::string> NetcdfFile::variable_names() const {
    int count = 0;
    if (nc_inq_nvars(ncid_, &count) != NC_NOERR) throw InputError(path_ + ": cannot list variables");
    std::vector<std::string> names;
    for (int varid = 0; varid < count; ++varid) {
        char name[NC_MAX_NAME + 1] = {};
        if (nc_inq_varname(ncid_, varid, name) == NC_NOERR) names.emplace_back(name);
    }
    return names;
}

bool NetcdfFile::has_variable(const std::string& name) const {
    int varid = -1;
    return nc_inq_varid(ncid_, name.c_str(), &varid) == NC_NOERR;
}

std::vector<NetcdfDimension> NetcdfFile::dimensions(const std::string& variable) const {
    const int varid = variable_id(variable);
    int ndims = 0;
    if (nc_inq_varndims(ncid_, varid, &ndims) != NC_NOERR) throw InputError(path_ + ": " + variable + ": no dimensions");
    std::vector<int> dimids(static_cast<std::size_t>(ndims));
    if (ndims > 0 && nc_inq_vardimid(ncid_, varid, dimids.data()) != NC_NOERR) {
        throw InputError(path_ + ": " + variable + ": cannot read dimensions");
    }
    std::vector<NetcdfDimension> dims;
    for (int dimid : dimids) {
        char name[NC_MAX_NAME + 1] = {};
        std::size_t length = 0;
        if (nc_inq_dim(ncid_, dimid, name, &length) != NC_NOERR) throw InputError(path_ + ": " + variable + ": bad dimension");
        dims.push_back(NetcdfDimension{name, length});
    }
    return dims;
}

std::optional<std::string> NetcdfFile::text_attribute(const std::string& variable, const std::string& attribute) const {
    const int varid = variable_id(variable);
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(ncid_, varid, attribute.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
    if (type == NC_CHAR) {
        std::string text(length, '\0');
        if (length > 0 && nc_get_att_text(ncid_, varid, attribute.c_str(), text.data()) != NC_NOERR) return std::nullopt;
        while (!text.empty() && text.back() == '\0') text.pop_back();
        return text;
    }
    if (type == NC_STRING && length == 1) {
        char* value = nullptr;
        if (nc_get_att_string(ncid_, varid, attribute.c_str(), &value) != NC_NOERR) return std::nullopt;
        std::string text = value ? value : "";
        nc_free_string(1, &value);
        return text;
    }
    return std::nullopt;
}

std::optional<std::vector<double>> NetcdfFile::numeric_attribute(const std::string& variable,
                                                                 const std::string& attribute) const {
    const int varid = variable_id(variable);
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(ncid_, varid, attribute.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
    if (type == NC_CHAR || type == NC_STRING || length == 0) return std::nullopt;
    std::vector<double> values(length);
    if (nc_get_att_double(ncid_, varid, attribute.c_str(), values.data()) != NC_NOERR) {
        throw InputError(path_ + ": " + variable + ": attribute '" + attribute + "' is not numeric");
    }
    return values;
}

bool NetcdfFile::is_floating_point(const std::string& variable) const {
    nc_type type = NC_NAT;
    if (nc_inq_vartype(ncid_, variable_id(variable), &type) != NC_NOERR) return false;
    return type == NC_FLOAT || type == NC_DOUBLE;
}

std::vector<double> NetcdfFile::read(const std::string& variable, const std::vector<std::size_t>& start,
                                     const std::vector<std::size_t>& count) const {
    const int varid = variable_id(variable);
    std::size_t total = 1;
    for (std::size_t n : count) total *= n;
    std::vector<double> values(total);
    if (total == 0) return values;
    const int code = nc_get_vara_double(ncid_, varid, start.data(), count.data(), values.data());
    // NC_ERANGE: some raw values did not fit a double conversion; they are kept
    // as converted and then rejected by the caller's validity checks.
    if (code != NC_NOERR && code != NC_ERANGE) {
        throw InputError(path_ + ": " + variable + ": cannot read data: " + nc_message(code));
    }
    return values;
}

std::vector<double> NetcdfFile::read_all(const std::string& variable) const {
    const std::vector<NetcdfDimension> dims = dimensions(variable);
    std::vector<std::size_t> start(dims.size(), 0), count;
    for (const NetcdfDimension& dim : dims) count.push_back(dim.length);
    if (dims.empty()) {
        double value = 0.0;
        const int code = nc_get_var_double(ncid_, variable_id(variable), &value);
        if (code != NC_NOERR) throw InputError(path_ + ": " + variable + ": cannot read: " + nc_message(code));
        return {value};
    }
    return read(variable, start, count);
}

}  // namespace glidepath
