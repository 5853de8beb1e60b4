// Reading TOML tables with messages that name the file and the key: the
// mission file's reader, shared with the study file's. Each accessor leaves
// its output unchanged when the key is absent and throws InputError naming
// "FILE: 'table.key'" when the value is of the wrong type or range.
#pragma once

#include <cmath>
#include <optional>
#include <set>
#include <string>

#include <toml++/toml.h>

#include "common/geo_types.hpp"
#include "common/input_error.hpp"

namespace glidepath {

class TableReader {
public:
    TableReader(const toml::table& table, std::string path, std::string where)
        : table_(table), path_(std::move(path)), where_(std::move(where)) {}

    // Fails on any key not in `known`.
    void only(const std::set<std::string>& known) const {
        for (const auto& [key, node] : table_) {
            (void)node;
            if (!known.count(std::string(key.str()))) {
                std::string list;
                for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
                throw InputError(path_ + ": unknown key '" + where_ + std::string(key.str()) + "' (known in this table: " +
                                 list + ")");
            }
        }
    }
    std::string name(const std::string& key) const { return path_ + ": '" + where_ + key + "'"; }
    const toml::node* get(const std::string& key) const { return table_.get(key); }

    void number(const std::string& key, double& out) const {
        if (const toml::node* node = get(key)) {
            if (auto f = node->as_floating_point()) out = f->get();
            else if (auto i = node->as_integer()) out = static_cast<double>(i->get());
            else throw InputError(name(key) + " must be a number");
            if (!std::isfinite(out)) throw InputError(name(key) + " must be finite");
        }
    }
    void optional_number(const std::string& key, std::optional<double>& out) const {
        if (get(key)) {
            double value = 0;
            number(key, value);
            out = value;
        }
    }
    void integer(const std::string& key, int& out, int lo, int hi) const {
        if (const toml::node* node = get(key)) {
            const auto i = node->as_integer();
            if (!i) throw InputError(name(key) + " must be an integer");
            if (i->get() < lo || i->get() > hi) {
                throw InputError(name(key) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
            }
            out = static_cast<int>(i->get());
        }
    }
    std::optional<std::string> text(const std::string& key) const {
        if (const toml::node* node = get(key)) {
            const auto s = node->as_string();
            if (!s) throw InputError(name(key) + " must be a string");
            return s->get();
        }
        return std::nullopt;
    }
    std::optional<GeoPosition> position(const std::string& key) const {
        const toml::node* node = get(key);
        if (!node) return std::nullopt;
        const toml::array* array = node->as_array();
        if (!array || array->size() != 2) throw InputError(name(key) + " must be [latitude, longitude] in degrees");
        return to_position(*array, name(key));
    }
    static GeoPosition to_position(const toml::array& array, const std::string& what) {
        double v[2];
        for (int k = 0; k < 2; ++k) {
            const toml::node& n = *array.get(k);
            if (auto f = n.as_floating_point()) v[k] = f->get();
            else if (auto i = n.as_integer()) v[k] = static_cast<double>(i->get());
            else throw InputError(what + " must hold numbers [latitude, longitude]");
        }
        if (!std::isfinite(v[0]) || !std::isfinite(v[1])) throw InputError(what + ": latitude and longitude must be finite");
        if (std::fabs(v[0]) > 90.0) throw InputError(what + ": latitude " + std::to_string(v[0]) + " beyond 90 degrees");
        return GeoPosition{v[0], v[1]};
    }

private:
    const toml::table& table_;
    std::string path_, where_;
};

// The table under `key` of `root` (an empty one when absent); throws when
// `key` holds something else.
inline const toml::table& subtable(const toml::table& root, const std::string& key, const std::string& path) {
    static const toml::table empty;
    const toml::node* node = root.get(key);
    if (!node) return empty;
    const toml::table* table = node->as_table();
    if (!table) throw InputError(path + ": '" + key + "' must be a table ([" + key + "])");
    return *table;
}

}  // namespace glidepath
