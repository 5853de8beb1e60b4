#!/usr/bin/python3
"""The closed-loop study's real pairs (issue 37 part 6): the truth is the
Copernicus 1/12-degree daily mean at the surface (a steady, single-depth
truth), the forecast that field made wrong the way coarser products are
(degraded_forecast.py: box means of 0.5 and 1 degree, a 20 km Gaussian, a
displacement of 20-40 km), over 12 missions of 170-240 km in the file's
regimes. Each mission is flown with two of the four forecasts, so each
degradation is met six times.

For every mission this writes WORK/real_NAME.toml (the mission),
WORK/real_NAME.tile (the truth, 2 km) and one forecast tile per
degradation, and appends the [[closed_loop]] pairs to WORK/study.toml.

RECORDED_D_DAYS is each pair's (d) (the truth's own plan flown in the truth)
as recorded when the cases were committed, before the replanner's method
work on them: the study judges (c) against these, not against the (d) of the
run, so that a change to the host planner cannot move the ratio.

Usage: real_pairs.py WORK_DIR COPERNICUS_FILE GLIDEPATH
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# name, regime, start (lat, lon), goal (lat, lon)
MISSIONS = [
    ("labrador_north", "Labrador shelf, across the inshore branch", (53.0, -55.0), (54.5, -53.0)),
    ("labrador_south", "Labrador shelf, against the current", (52.3, -54.5), (53.3, -52.3)),
    ("labrador_slope", "Labrador slope, with the current", (56.8, -58.8), (55.5, -57.0)),
    ("flemish_pass", "Grand Banks to Flemish Cap (the issue's pair)", (47.6, -51.5), (49.3, -49.6)),
    ("grand_banks_east", "eastern Grand Banks slope", (44.5, -49.5), (46.2, -48.2)),
    ("grand_banks_tail", "the Tail of the Banks", (43.3, -51.5), (44.3, -49.5)),
    ("scotian_shelf", "Scotian shelf, along the shelf", (43.6, -63.5), (44.5, -61.0)),
    ("slope_sea", "the Slope Sea, north of the Gulf Stream", (40.0, -67.5), (41.0, -65.5)),
    ("gulf_stream_rings", "across the Gulf Stream's rings", (38.0, -63.0), (39.5, -61.5)),
    ("open_subtropical", "open ocean, the subtropical gyre", (35.5, -55.0), (36.5, -53.0)),
    ("open_north_atlantic", "open ocean, the North Atlantic Current", (50.0, -43.0), (51.5, -41.5)),
    ("sargasso", "open ocean, the Sargasso Sea", (32.0, -60.0), (33.5, -58.5)),
]

# Four degradations, two per mission in turn: (tag, kind, parameter).
BOX_HALF = ("box05", "box", "0.5")
BOX_ONE = ("box1", "box", "1")
SMOOTH = ("smooth20", "smooth", "20")
DISPLACEMENTS = ["25,-10", "-15,30", "30,20", "-20,-25", "10,35", "-35,5"]  # km east, north


def degradations(index):
    """The two forecasts of mission `index`: box means alternate 0.5 / 1
    degree; the second is a Gaussian or a displacement, alternating."""
    first = BOX_HALF if index % 2 == 0 else BOX_ONE
    if (index // 2) % 2 == 0:  # missions 0, 1, 4, 5, 8, 9: a displacement each
        dx_dy = DISPLACEMENTS[(index // 4) * 2 + index % 2]
        second = ("displaced" + dx_dy.replace(",", "_").replace("-", "m"), "displace", dx_dy)
    else:
        second = SMOOTH
    return [first, second]


# (d) in days per mission (the truth's plan flown in the truth does not
# depend on the forecast), recorded at commit 0816318's host planner with
# this script's first run (2026-12-25), before any method work on these cases.
RECORDED_D_DAYS = {
    "labrador_north": 14.697,
    "labrador_south": 17.844,
    "labrador_slope": 3.570,
    "flemish_pass": 17.093,
    "grand_banks_east": 13.444,
    "grand_banks_tail": 8.808,
    "scotian_shelf": 8.483,
    "slope_sea": 13.891,
    "gulf_stream_rings": 4.909,
    "open_subtropical": 16.519,
    "open_north_atlantic": 7.726,
    "sargasso": 8.808,
}


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"real_pairs: {' '.join(command)}: {result.stderr.strip()}")


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: real_pairs.py WORK_DIR COPERNICUS_FILE GLIDEPATH")
    work, source, glidepath = sys.argv[1:]
    blocks = ["\n# The real pairs (bench/closed_loop/real_pairs.py): truth the Copernicus 1/12-degree field,"
              "\n# forecast a degraded copy of it.\n"]
    for index, (name, regime, start, goal) in enumerate(MISSIONS):
        # The tiles: the start-goal box with 0.8 degrees of latitude and 1.2 of longitude round it.
        region = (min(start[0], goal[0]) - 0.8, min(start[1], goal[1]) - 1.2,
                  max(start[0], goal[0]) + 0.8, max(start[1], goal[1]) + 1.2)
        region_text = ",".join(f"{x:.2f}" for x in region)
        wider = ",".join(f"{x:.2f}" for x in (region[0] - 0.5, region[1] - 0.7, region[2] + 0.5, region[3] + 0.7))
        mission = f"real_{name}.toml"
        with open(os.path.join(work, mission), "w") as f:
            f.write(f"# Closed-loop study real pair mission: {regime} (bench/closed_loop/real_pairs.py).\n"
                    f"[mission]\nstart = [{start[0]}, {start[1]}]\ngoal = [{goal[0]}, {goal[1]}]\n"
                    "depart = \"2024-01-01T00:00:00Z\"\n[glider]\nspeed_m_s = 0.3\n[dive]\nmax_depth_m = 200.0\n")
        truth = f"real_{name}.tile"
        run([glidepath, "tiles", source, "--region", region_text, "--spacing", "2000", "--depth", "0,200", "--quiet",
             "--out", os.path.join(work, truth)])
        for tag, kind, parameter in degradations(index):
            # Degraded over a wider box than the tile, so that box means and
            # the Gaussian at the tile's edge see the water beyond it.
            degraded = os.path.join(work, f"real_{name}_{tag}.nc")
            run(["/usr/bin/python3", os.path.join(HERE, "degraded_forecast.py"), source, degraded, kind, parameter,
                 "--region", wider])
            forecast = f"real_{name}_{tag}.tile"
            run([glidepath, "tiles", degraded, "--region", region_text, "--spacing", "2000", "--depth", "0,200",
                 "--quiet", "--out", os.path.join(work, forecast)])
            recorded = RECORDED_D_DAYS.get(name)
            blocks.append(f"\n[[closed_loop]]\nname = \"real {name}: {tag}\"\ntruth = \"{truth}\"\n"
                          f"forecast = \"{forecast}\"\nmission = \"{mission}\"\n" +
                          (f"recorded_d_days = {recorded}\n" if recorded else ""))
    with open(os.path.join(work, "study.toml"), "a") as f:
        f.write("".join(blocks))


main()
