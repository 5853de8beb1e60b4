// CF unit strings through UDUNITS-2, the CF conventions' own reference for
// units: any spelling UDUNITS parses ("m s-1", "cm.s-1", "knots", "m sec^-1",
// "km", "hours since 2000-01-01 00:00"), converted to SI. The unit database
// is the system's (udunits2.xml), read once; calls are serialised (UDUNITS-2
// is not thread-safe).
#pragma once

#include <optional>
#include <string>

namespace glidepath {

// value_in_target = factor * value_in_units + offset.
struct UnitConversion {
    double factor = 1.0, offset = 0.0;
};

// How `units` converts to `target` (a unit UDUNITS knows: "m/s", "m");
// nullopt with `problem` saying why (cannot be parsed, or not convertible).
std::optional<UnitConversion> unit_conversion(const std::string& units, const std::string& target, std::string& problem);

// "UNITS since DATE" on the standard (mixed Gregorian/Julian) calendar:
// seconds per unit and the epoch in UTC seconds since 1970-01-01; nullopt
// with `problem` when UDUNITS cannot read it as a time since an epoch.
struct UdunitsTimeAxis {
    double seconds_per_unit = 1.0, epoch_utc_s = 0.0;
};
std::optional<UdunitsTimeAxis> udunits_time_axis(const std::string& units, std::string& problem);

}  // namespace glidepath
