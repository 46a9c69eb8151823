#!/usr/bin/env python3
"""Writes hirise-like-nodata.asc: a 5 m, 96 x 90 px DEM whose valid data is a tilted strip with
ragged edges and a few interior holes, as a HiRISE stereo DTM ships (the image-pair overlap is
a parallelogram inside the north-up raster; shadows and low-texture patches fail to correlate).
About half the pixels are nodata. make_nodata_dem.sh turns it into the shipped GeoTIFF (UTM 11N,
Float32, nodata -3.4028226550889045e+38 as HiRISE DTMs use). Deterministic: no RNG, only sums
of sines, so the file is reproducible byte for byte.

Terrain: a 1.5 deg regional slope, two long-wavelength undulations and two low mounds, smooth
enough at 5 m cells for an MSH-class footprint (r ~ 1 m) to find slopes under 10 deg.
"""
import math
import sys

W, H = 96, 90            # [px]
CELL = 5.0               # [m]
X0, Y0 = 393000.0, 3782000.0  # lower-left corner, UTM 11N [m]
NODATA = -3.4028226550889045e+38
CX, CY = (W - 1) / 2.0, (H - 1) / 2.0


def elevation(c, r):
    # r grows north here (row 0 = south); x, y metres from the raster centre.
    x = (c - CX) * CELL
    y = (r - CY) * CELL
    z = 350.0 + math.tan(math.radians(1.5)) * (0.8 * x + 0.6 * y)
    z += 2.0 * math.sin(2 * math.pi * x / 210.0) * math.cos(2 * math.pi * y / 170.0)
    z += 1.2 * math.sin(2 * math.pi * (x + y) / 130.0 + 0.7)
    for mx, my, h, s in ((-120.0, 60.0, 6.0, 40.0), (90.0, -110.0, 4.0, 30.0)):
        z += h * math.exp(-((x - mx) ** 2 + (y - my) ** 2) / (2 * s * s))
    return z


def ragged(t, phase):
    # Edge noise in pixels along a boundary parameter t [px].
    return (2.2 * math.sin(t / 4.1 + phase) + 1.3 * math.sin(t / 1.7 + 2 * phase) +
            0.8 * math.sin(t / 0.9 + 3 * phase))


def valid(c, r):
    # The overlap strip: tilted 12 deg from north, about half the raster wide.
    a = math.radians(12.0)
    u = (c - CX) * math.cos(a) - (r - CY) * math.sin(a)   # across-track [px]
    v = (c - CX) * math.sin(a) + (r - CY) * math.cos(a)   # along-track [px]
    if abs(u) > 27.0 + ragged(v, 0.0 if u > 0 else 1.9):
        return False
    if abs(v) > 41.0 + ragged(u, 3.1 if v > 0 else 4.4):
        return False
    # Interior holes (shadowed / featureless patches): noisy discs (centre px, radius px).
    for hc, hr, rad, ph in ((CX + 7.0, CY - 1.0, 3.2, 0.3), (CX - 12.0, CY + 18.0, 4.5, 1.1),
                            (CX + 10.0, CY - 24.0, 3.5, 2.3)):
        d = math.hypot(c - hc, r - hr)
        ang = math.atan2(r - hr, c - hc)
        if d < rad + 0.9 * math.sin(3 * ang + ph) + 0.5 * math.sin(5 * ang + 2 * ph):
            return False
    return True


def main(path):
    n_bad = 0
    with open(path, "w") as f:
        f.write(f"ncols {W}\nnrows {H}\nxllcorner {X0:.1f}\nyllcorner {Y0:.1f}\n")
        f.write(f"cellsize {CELL}\nNODATA_value {NODATA!r}\n")
        for row in range(H):          # file rows run north to south
            r = H - 1 - row
            vals = []
            for c in range(W):
                if valid(c, r):
                    vals.append(f"{elevation(c, r):.3f}")
                else:
                    vals.append(repr(NODATA))
                    n_bad += 1
            f.write(" ".join(vals) + "\n")
    print(f"{path}: {W} x {H} px, nodata {100.0 * n_bad / (W * H):.1f} %")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "hirise-like-nodata.asc")
