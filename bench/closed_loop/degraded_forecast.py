#!/usr/bin/python3
"""A forecast made wrong the way coarser products are, from a fine CF netCDF
surface current file (the Copernicus 1/12-degree daily mean): the forecasts
of the closed-loop study's real pairs (issue 37 part 6), whose truth is the
fine file itself.

Usage: degraded_forecast.py SOURCE.nc OUT.nc KIND PARAMETER --region LAT0,LON0,LAT1,LON1
  KIND box       PARAMETER degrees: the mean of the water points in each
                 PARAMETER x PARAMETER degree box (boxes aligned to whole
                 multiples of PARAMETER), interpolated bilinearly from the
                 box centres back onto the fine grid (a 0.5 or 1 degree
                 product as a planner reads it)
  KIND smooth    PARAMETER km: a Gaussian of that standard deviation over
                 the water (a product that resolves no feature narrower)
  KIND displace  PARAMETER "DX_KM,DY_KM": every feature DX_KM east and
                 DY_KM north of where the truth has it (a misplaced front
                 or ring), in whole grid cells
The output keeps the source's grid, land mask, time and depth over the
region, so only the currents differ. It reads with ncdump and writes with
ncgen (netCDF's own tools; no Python netCDF module is needed) to a
temporary name, then renames.
"""
import os
import subprocess
import sys

import numpy as np

KM_PER_DEG_LAT = 111.32


def fail(message):
    sys.exit(f"degraded_forecast: {message}")


def read_variable(path, name):
    """One variable's values, missing as NaN, from ncdump's text."""
    run = subprocess.run(["ncdump", "-v", name, path], capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"{path}: ncdump -v {name}: {run.stderr.strip()}")
    try:
        body = run.stdout.split("\ndata:", 1)[1].split(f"\n {name} =", 1)[1].split(";", 1)[0]
    except IndexError:
        fail(f"{path}: no data for variable '{name}'")
    return np.array([np.nan if t.strip() in ("_", "NaNf", "NaN", "nan") else float(t)
                     for t in body.replace("\n", " ").split(",")])


def filled(values, water):
    """Values everywhere: land takes the mean of its filled neighbours, grown
    outward from the water (so a shift or a box near the coast reads water)."""
    out = np.where(water, values, np.nan)
    known = water.copy()
    while not known.all():
        total = np.zeros_like(out)
        count = np.zeros_like(out)
        for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            shifted = np.roll(np.where(known, out, 0.0), (dy, dx), axis=(0, 1))
            shifted_known = np.roll(known, (dy, dx), axis=(0, 1))
            # np.roll wraps around: the edge rows and columns read nothing across.
            if dy == 1: shifted_known[0, :] = False
            if dy == -1: shifted_known[-1, :] = False
            if dx == 1: shifted_known[:, 0] = False
            if dx == -1: shifted_known[:, -1] = False
            total += np.where(shifted_known, shifted, 0.0)
            count += shifted_known
        grow = ~known & (count > 0)
        if not grow.any():
            fail("the region has no water")
        out[grow] = total[grow] / count[grow]
        known |= grow
    return out


def box_mean(values, water, lat, lon, box_deg):
    """Each box's water mean, bilinear from the box centres at every point."""
    lat_box = np.floor(lat / box_deg + 1e-9).astype(int)
    lon_box = np.floor(lon / box_deg + 1e-9).astype(int)
    rows, cols = np.unique(lat_box), np.unique(lon_box)
    means = np.full((len(rows), len(cols)), np.nan)
    for i, r in enumerate(rows):
        in_row = lat_box == r
        for j, c in enumerate(cols):
            cell = values[np.ix_(in_row, lon_box == c)]
            cell_water = water[np.ix_(in_row, lon_box == c)]
            if cell_water.any():
                means[i, j] = cell[cell_water].mean()
    means = filled(means, np.isfinite(means))
    centre_lat = (rows + 0.5) * box_deg
    centre_lon = (cols + 0.5) * box_deg
    along_lon = np.array([np.interp(lon, centre_lon, means[i]) for i in range(len(rows))])
    return np.array([np.interp(lat, centre_lat, along_lon[:, j]) for j in range(len(lon))]).T


def gaussian(values, water, lat, sigma_km):
    """A Gaussian of sigma_km over the water only (normalized convolution)."""
    cell_lat_km = KM_PER_DEG_LAT * abs(lat[1] - lat[0])
    cell_lon_km = cell_lat_km * np.cos(np.radians(lat.mean()))

    def along(a, axis, cell_km):
        half = int(np.ceil(3 * sigma_km / cell_km))
        k = np.exp(-0.5 * (np.arange(-half, half + 1) * cell_km / sigma_km) ** 2)
        return np.apply_along_axis(lambda x: np.convolve(x, k, mode="same"), axis, a)

    weights = water.astype(float)
    total = along(along(np.where(water, values, 0.0), 0, cell_lat_km), 1, cell_lon_km)
    count = along(along(weights, 0, cell_lat_km), 1, cell_lon_km)
    return np.where(count > 1e-6, total / np.maximum(count, 1e-6), 0.0)


def displaced(values, water, lat, dx_km, dy_km):
    """The field moved dx_km east and dy_km north, in whole cells."""
    cell_lat_km = KM_PER_DEG_LAT * abs(lat[1] - lat[0])
    cell_lon_km = cell_lat_km * np.cos(np.radians(lat.mean()))
    rows = int(round(dy_km / cell_lat_km)) * (1 if lat[1] > lat[0] else -1)
    cols = int(round(dx_km / cell_lon_km))
    everywhere = filled(values, water)
    moved = np.roll(everywhere, (rows, cols), axis=(0, 1))
    # What rolled in across an edge is the opposite edge: repeat the edge instead.
    if rows > 0: moved[:rows, :] = moved[rows:rows + 1, :]
    if rows < 0: moved[rows:, :] = moved[rows - 1:rows, :]
    if cols > 0: moved[:, :cols] = moved[:, cols:cols + 1]
    if cols < 0: moved[:, cols:] = moved[:, cols - 1:cols]
    return moved


def cdl_values(a):
    """The values as CDL data, missing as the fill value, 12 to a line."""
    text = np.where(np.isfinite(a), np.char.mod("%.6g", np.nan_to_num(a)), "_").ravel().tolist()
    return ",\n".join(", ".join(text[i:i + 12]) for i in range(0, len(text), 12))


def main():
    args = sys.argv[1:]
    if len(args) != 6 or args[4] != "--region":
        fail("usage: degraded_forecast.py SOURCE.nc OUT.nc box|smooth|displace PARAMETER --region LAT0,LON0,LAT1,LON1")
    source, out, kind, parameter, region = args[0], args[1], args[2], args[3], args[5]
    try:
        lat0, lon0, lat1, lon1 = (float(x) for x in region.split(","))
    except ValueError:
        fail(f"--region '{region}': expected LAT0,LON0,LAT1,LON1 in degrees")
    lat, lon = read_variable(source, "latitude"), read_variable(source, "longitude")
    rows = (lat >= min(lat0, lat1)) & (lat <= max(lat0, lat1))
    cols = (lon >= min(lon0, lon1)) & (lon <= max(lon0, lon1))
    if rows.sum() < 4 or cols.sum() < 4:
        fail(f"--region '{region}' holds fewer than 4 x 4 points of {source}")
    fields = {}
    for name in ("uo", "vo"):
        full = read_variable(source, name)
        if full.size != lat.size * lon.size:
            fail(f"{source}: '{name}' has {full.size} values, not one time and depth of latitude x longitude")
        fields[name] = full.reshape(lat.size, lon.size)[np.ix_(rows, cols)]
    lat, lon = lat[rows], lon[cols]
    water = np.isfinite(fields["uo"]) & np.isfinite(fields["vo"])
    if not water.any():
        fail(f"--region '{region}' is all land in {source}")
    made = {}
    for name, values in fields.items():
        if kind == "box":
            made[name] = box_mean(values, water, lat, lon, float(parameter))
        elif kind == "smooth":
            made[name] = gaussian(values, water, lat, float(parameter))
        elif kind == "displace":
            dx_km, dy_km = (float(x) for x in parameter.split(","))
            made[name] = displaced(values, water, lat, dx_km, dy_km)
        else:
            fail(f"KIND '{kind}': expected box, smooth or displace")
        made[name] = np.where(water, made[name], np.nan)
    time_value = read_variable(source, "time")[0]
    depth_value = read_variable(source, "depth")[0]
    name = os.path.splitext(os.path.basename(out))[0].replace("-", "_").replace(".", "_")
    cdl = f"""netcdf {name} {{
dimensions:
  latitude = {lat.size} ;
  longitude = {lon.size} ;
  time = 1 ;
variables:
  float depth ;
    depth:standard_name = "depth" ; depth:positive = "down" ; depth:units = "m" ; depth:axis = "Z" ;
  float latitude(latitude) ;
    latitude:standard_name = "latitude" ; latitude:units = "degrees_north" ; latitude:axis = "Y" ;
  float longitude(longitude) ;
    longitude:standard_name = "longitude" ; longitude:units = "degrees_east" ; longitude:axis = "X" ;
  double time(time) ;
    time:standard_name = "time" ; time:units = "days since 2024-01-01 00:00:00" ; time:calendar = "proleptic_gregorian" ;
  float uo(time, latitude, longitude) ;
    uo:_FillValue = NaNf ; uo:standard_name = "eastward_sea_water_velocity" ; uo:units = "m s-1" ; uo:coordinates = "depth" ;
  float vo(time, latitude, longitude) ;
    vo:_FillValue = NaNf ; vo:standard_name = "northward_sea_water_velocity" ; vo:units = "m s-1" ; vo:coordinates = "depth" ;
// global attributes:
  :Conventions = "CF-1.8" ;
  :source = "degraded_forecast.py {kind} {parameter} of {os.path.basename(source)}" ;
data:
 depth = {depth_value:.6g} ;
 latitude = {", ".join(f"{x:.6f}" for x in lat)} ;
 longitude = {", ".join(f"{x:.6f}" for x in lon)} ;
 time = {time_value:.6g} ;
 uo = {cdl_values(made["uo"])} ;
 vo = {cdl_values(made["vo"])} ;
}}
"""
    temporary = out + ".partial"
    cdl_path = out + ".cdl.partial"
    with open(cdl_path, "w") as f:
        f.write(cdl)
    run = subprocess.run(["ncgen", "-k", "nc4", "-o", temporary, cdl_path], capture_output=True, text=True)
    os.remove(cdl_path)
    if run.returncode != 0:
        fail(f"ncgen for {out}: {run.stderr.strip()}")
    os.replace(temporary, out)


main()
