// One forecast delivered as several files, each holding u and v for some
// times, aggregated along time. Part of forecast discovery
// (forecast_source.hpp), which it calls back to establish each file's pair.
#pragma once

#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"

namespace glidepath {

// The velocity pair in `files`, its axes and orientation, into `source`
// (forecast_source.cpp).
void establish_pair(ForecastSource& source, const std::vector<const NetcdfFile*>& files, const ForecastOpenOptions& options);

// `source.files`, each a part of one forecast, aggregated in time order.
// Where files overlap, the one with the later forecast reference time wins
// (else the later first time), ties going to the file given later; grids,
// levels and variables must agree; gaps are noted.
void aggregate_in_time(ForecastSource& source, const ForecastOpenOptions& options);

}  // namespace glidepath
