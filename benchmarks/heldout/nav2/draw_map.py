"""Draws office_floor.pgm (+ office_floor.yaml, the map_server metadata): an indoor office floor built
blind for the Nav2 import.  Map frame: the building's inner south-west corner is (0, 0); the interior is
20 x 12 m; a 1.5-2.5 m unknown margin surrounds it.  Corridor y in [5, 7] along the whole floor; four
rooms north of it (office 101, office 102, meeting room, kitchen), four south (lab, server room, restroom,
reception).  Doors 0.9 m wide; one connecting door between the two offices.  Obstacles: desks, a
meeting table, lab benches, server racks, a kitchen counter, a sofa, a restroom stall wall, a corridor pillar."""
import numpy as np, pathlib

HERE = pathlib.Path(__file__).parent
RES = 0.05
OX, OY = -2.5, -1.5
W_M, H_M = 24.0, 15.0            # map extent in metres
W, H = int(round(W_M / RES)), int(round(H_M / RES))
FREE, OCC, UNKNOWN = 254, 0, 205

img = np.full((H, W), UNKNOWN, np.uint8)


def rect(x0, y0, x1, y1, v):
    c0, c1 = int(round((x0 - OX) / RES)), int(round((x1 - OX) / RES))
    r_top = H - int(round((y1 - OY) / RES))
    r_bot = H - int(round((y0 - OY) / RES))
    img[max(r_top, 0):min(r_bot, H), max(c0, 0):min(c1, W)] = v


T = 0.15                          # interior wall thickness
rect(-0.2, -0.2, 20.2, 12.2, OCC)  # outer wall ...
rect(0, 0, 20, 12, FREE)           # ... around the free interior
# corridor walls (south wall y 4.85-5.0, north wall y 7.0-7.15)
rect(0, 5.0 - T, 20, 5.0, OCC)
rect(0, 7.0, 20, 7.0 + T, OCC)
# partitions between rooms
for x in (5, 10, 15):              # north side
    rect(x - T / 2, 7.0, x + T / 2, 12, OCC)
for x in (7, 10, 13):              # south side
    rect(x - T / 2, 0, x + T / 2, 5.0, OCC)
# doors, 0.9 m, centred on each room
for cx in (2.5, 7.5, 12.5, 17.5):
    rect(cx - 0.45, 7.0 - 0.01, cx + 0.45, 7.0 + T + 0.01, FREE)
for cx in (3.5, 8.5, 11.5, 16.5):
    rect(cx - 0.45, 5.0 - T - 0.01, cx + 0.45, 5.0 + 0.01, FREE)
rect(5 - T / 2 - 0.01, 9.0, 5 + T / 2 + 0.01, 9.9, FREE)      # office 101 <-> office 102
# furniture and fixed obstacles
rect(0.5, 10.5, 2.0, 11.5, OCC)      # desk, office 101
rect(8.0, 10.5, 9.5, 11.5, OCC)      # desk, office 102
rect(11.2, 8.8, 13.8, 10.4, OCC)     # meeting table
rect(18.8, 8.0, 20.0, 11.5, OCC)     # kitchen counter
rect(0.5, 3.6, 2.8, 4.2, OCC)        # lab bench 1
rect(0.5, 1.0, 4.0, 1.6, OCC)        # lab bench 2
rect(7.5, 1.0, 9.5, 1.6, OCC)        # server rack row 1
rect(7.5, 2.6, 9.5, 3.2, OCC)        # server rack row 2
rect(10.0, 2.2, 11.2, 2.35, OCC)     # restroom stall wall
rect(15.0, 0.5, 17.5, 1.3, OCC)      # reception sofa
rect(9.0, 5.85, 9.3, 6.15, OCC)      # corridor pillar

with open(HERE / "office_floor.pgm", "wb") as fh:
    fh.write(f"P5\n# CREATOR: blind test data, numpy\n{W} {H}\n255\n".encode())
    fh.write(img.tobytes())
(HERE / "office_floor.yaml").write_text(
    "image: office_floor.pgm\n"
    "mode: trinary\n"
    f"resolution: {RES}\n"
    f"origin: [{OX}, {OY}, 0.0]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.196\n")
print(W, "x", H, "pixels;", (img == FREE).sum(), "free,", (img == OCC).sum(), "occupied,", (img == UNKNOWN).sum(), "unknown")

# a PNG preview, for people
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 6))
    ax.imshow(img, cmap="gray", vmin=0, vmax=255, extent=[OX, OX + W * RES, OY, OY + H * RES])
    ax.set_title("office_floor.pgm (map frame, metres)")
    fig.savefig(HERE / "office_floor_preview.png", dpi=80)
except Exception as e:  # preview only
    print("no preview:", e)
