import json, math, os, sys
outdir = sys.argv[1]
scenes = {}
ALL = ["Gamma", "gradGamma", "p", "gradp:std,B,S,full,C,D", "divu:raw,full,B,S,C,D"]
NO_CD = ["Gamma", "gradGamma", "p", "gradp:std,B,S,full", "divu:raw,full,B,S,D"]
P = "-y*(1 + x + y)"
U = ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"]
def gauss(h, b=3): return {"type": "gaussian", "h": h, "b": b}
def add(name, desc, kernel, surface, points, quantities=ALL, p=P, u=U):
    scenes[name] = {"description": desc, "kernel": kernel, "surface": surface,
                    "points": [[float(f"{c:.15g}") for c in pt] for pt in points], "p": p, "u": u, "quantities": quantities}
def support(k): return k.get("b", 3) * k["h"] if k["type"] == "gaussian" else 2 * k["h"]

# rectangular tanks 10 h to 1e5 h long, the free surface every side, points at the corners and sides
for n, origin in [(10, (0, 0)), (1000, (0, 0)), (100000, (5e3, -2e3))]:
    h = 0.01; L = n * h; H = 0.6 * L; x0, y0 = origin
    k = gauss(h); d = support(k)
    pts = [(x0 + 0.5 * h, y0 + H - 0.5 * h), (x0 + 2 * h, y0 + H - 0.25 * h), (x0 + L / 2, y0 + H - 1.5 * h), (x0 + L - 0.3 * d, y0 + 0.7 * d)]
    add(f"tank_{n}h", f"A tank {n} h long ({L:g} x {H:g}, corner at ({x0:g}, {y0:g})), points near its corners and top side", k,
        {"type": "polygon", "vertices": [[x0, y0], [x0 + L, y0], [x0 + L, y0 + H], [x0, y0 + H]]}, pts)

# corners of 5 to 355 degrees: a vertex at the origin between sides at -a/2 and +a/2, the
# polygon closed 100 h away; the C and D forms at the point nearest the vertex (they cost most)
for a in [5, 30, 90, 150, 270, 355]:
    for h in [1e-4, 1e-2, 1.0]:
        k = gauss(h); d = support(k); R = 100 * h; t = math.radians(a / 2)
        v = [[0, 0], [R * math.cos(-t), R * math.sin(-t)]]
        for i in range(1, 8):
            ang = -t + 2 * t * i / 8
            v.append([2 * R * math.cos(ang), 2 * R * math.sin(ang)])
        v.append([R * math.cos(t), R * math.sin(t)])
        scale = min(t, 1.2)
        near = [(0.3 * d, 0.0)]
        far = [(0.05 * d, 0.0), (0.8 * d, 0.1 * d * math.tan(scale))]
        stem = f"corner_{a}deg_h{h:g}"
        add(stem, f"A {a} degree corner (Gaussian h = {h:g}), the C and D forms 0.3 delta from the vertex", k,
            {"type": "polygon", "vertices": v}, near)
        add(stem + "_near", f"The same {a} degree corner, points 0.05 and 0.8 delta from the vertex, every form but C and D", k,
            {"type": "polygon", "vertices": v}, far, NO_CD)

# drops and cavities, R from delta/6 to 1e4 delta, centred far from the origin
for label, Rd in [("1/6", 1 / 6), ("0.5", 0.5), ("1", 1), ("10", 10), ("1e4", 1e4)]:
    for fluid in ["inside", "outside"]:
        h = 0.01; k = gauss(h); d = support(k); R = Rd * d; c = (1e3, -2e3); s = -1 if fluid == "inside" else 1
        if fluid == "inside" and Rd < 1:
            pts = [(c[0] + 0.1 * R, c[1]), (c[0] + (R - 0.1 * d) * math.cos(0.3), c[1] + (R - 0.1 * d) * math.sin(0.3))]
        else:
            pts = [(c[0] + (R + s * 0.3 * d) * math.cos(0.7), c[1] + (R + s * 0.3 * d) * math.sin(0.7)),
                   (c[0] + (R + s * 0.9 * d) * math.cos(2.0), c[1] + (R + s * 0.9 * d) * math.sin(2.0))]
        kind = "drop" if fluid == "inside" else "cavity"
        add(f"{kind}_R{label.replace('/', '_')}delta", f"A {kind} of radius {label} delta centred at (1e3, -2e3)", k,
            {"type": "disc", "center": list(c), "radius": R, "fluid": fluid}, pts)

# waves with 0.01 (a wave 9.5 delta high), 1, 3 and 6 wavelengths across the support's diameter
# (steepness A k = 0.3; 6 is the most the reader allows at b = 3: a wavelength of h)
for wl in [0.01, 1, 3, 6]:
    h = 0.01; k = gauss(h); d = support(k); kw = wl * 2 * math.pi / (2 * d); A = 0.3 / kw; xs = 0.123
    ys = A * math.sin(kw * xs + 0.3)
    add(f"wave_{wl}_wavelengths", f"A wave with {wl} wavelengths across the support (A k = 0.3), the C and D forms 0.2 delta below it", k,
        {"type": "wave", "amplitude": A, "wavenumber": kw, "phase": 0.3}, [(xs, ys - 0.2 * d)])
    add(f"wave_{wl}_wavelengths_deep", f"The same wave, 0.8 delta below it, every form but C and D", k,
        {"type": "wave", "amplitude": A, "wavenumber": kw, "phase": 0.3}, [(xs, ys - 0.8 * d)], NO_CD)

# Gaussian b from 1.5 to 6, Wendland C2 and the cubic spline
for b in [1.5, 2, 4, 6, 8, 10]:
    h = 0.01; k = gauss(h, b); d = support(k)
    add(f"flat_b{b:g}", f"The flat surface, Gaussian b = {b:g}: depths 0.1, 0.5 and 0.98 delta", k, {"type": "flat"},
        [(0.2, -0.1 * d), (0.2, -0.5 * d), (0.2, -0.98 * d)])
    add(f"corner_b{b:g}", f"A square's corner, Gaussian b = {b:g}", k,
        {"type": "polygon", "vertices": [[0, 0], [1, 0], [1, 1], [0, 1]]}, [(0.3 * d, 1 - 0.2 * d)])
for kern in ["wendland_c2", "cubic_spline"]:
    h = 0.01; k = {"type": kern, "h": h}; d = support(k)
    add(f"flat_{kern}", f"The flat surface, {kern}", k, {"type": "flat"}, [(0.2, -0.05 * d), (0.2, -0.95 * d)])
    add(f"corner_{kern}", f"A square's corner, {kern}", k, {"type": "polygon", "vertices": [[0, 0], [1, 0], [1, 1], [0, 1]]},
        [(0.3 * d, 1 - 0.2 * d)])
    add(f"drop_{kern}", f"A drop of radius 0.5 centred at (5, 5), {kern}", k,
        {"type": "disc", "center": [5, 5], "radius": 0.5, "fluid": "inside"}, [(5.5 - 0.15 * d, 5)])

for name, s in scenes.items():
    with open(os.path.join(outdir, name + ".json"), "w") as f:
        json.dump(s, f, indent=1)
        f.write("\n")
print(len(scenes), "scenes")
