#include "ingest/cf_units.hpp"

#include <udunits2.h>

#include <mutex>

namespace glidepath {

namespace {

std::mutex g_udunits_mutex;

// The system's unit database, read on first use (null if it cannot be read).
ut_system* unit_system() {
    static ut_system* const system = [] {
        ut_set_error_message_handler(ut_ignore);  // our messages name the file and variable
        return ut_read_xml(nullptr);
    }();
    return system;
}

// A parsed unit, freed when it goes out of scope.
struct Unit {
    ut_unit* unit = nullptr;
    explicit Unit(ut_unit* u) : unit(u) {}
    Unit(const Unit&) = delete;
    Unit& operator=(const Unit&) = delete;
    ~Unit() { ut_free(unit); }
};

struct Converter {
    cv_converter* converter = nullptr;
    explicit Converter(cv_converter* c) : converter(c) {}
    Converter(const Converter&) = delete;
    Converter& operator=(const Converter&) = delete;
    ~Converter() { cv_free(converter); }
};

// Converter from `units` to `target` under the lock; nullopt with `problem`.
std::optional<UnitConversion> conversion_locked(const std::string& units, const std::string& target, std::string& problem) {
    ut_system* system = unit_system();
    if (system == nullptr) {
        problem = "the UDUNITS-2 unit database (udunits2.xml) cannot be read";
        return std::nullopt;
    }
    const Unit from(ut_parse(system, units.c_str(), UT_UTF8));
    if (from.unit == nullptr) {
        problem = "UDUNITS-2 cannot parse '" + units + "'";
        return std::nullopt;
    }
    const Unit to(ut_parse(system, target.c_str(), UT_UTF8));
    if (to.unit == nullptr) {
        problem = "internal: UDUNITS-2 cannot parse the target unit '" + target + "'";
        return std::nullopt;
    }
    if (!ut_are_convertible(from.unit, to.unit)) {
        problem = "'" + units + "' does not convert to " + target;
        return std::nullopt;
    }
    const Converter converter(ut_get_converter(from.unit, to.unit));
    if (converter.converter == nullptr) {
        problem = "'" + units + "' does not convert to " + target;
        return std::nullopt;
    }
    UnitConversion c;
    c.offset = cv_convert_double(converter.converter, 0.0);
    c.factor = cv_convert_double(converter.converter, 1.0) - c.offset;
    return c;
}

}  // namespace

std::optional<UnitConversion> unit_conversion(const std::string& units, const std::string& target, std::string& problem) {
    const std::lock_guard<std::mutex> lock(g_udunits_mutex);
    return conversion_locked(units, target, problem);
}

std::optional<UdunitsTimeAxis> udunits_time_axis(const std::string& units, std::string& problem) {
    const std::lock_guard<std::mutex> lock(g_udunits_mutex);
    const std::optional<UnitConversion> c = conversion_locked(units, "seconds since 1970-01-01 00:00:00 UTC", problem);
    if (!c) return std::nullopt;
    return UdunitsTimeAxis{c->factor, c->offset};
}

}  // namespace glidepath
