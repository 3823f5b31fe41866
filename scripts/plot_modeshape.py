#!/usr/bin/python3
"""Mode-shape sketch of a flutter mode of an airframe stick model (top, front and side view).

    whirl modes models/aircraft/tuned-wf.yaml --out out/wf
    whirl flutter out/wf/modal-nastran.yaml --out out/wf/flutter
    scripts/plot_modeshape.py out/wf/flutter --geometry out/wf/airframe_geometry.json --point 1 --out shape.png

Reads flutter.json of `whirl flutter` (its "flutter_points"[K-1]."shape": the eigenvector q over the model's
modes, [re, im] per mode) and airframe_geometry.json of the airframe export (nodes, elements, the translations
of each kept mode at the nodes, SI, the airframe file's basic frame; its modes with "model_mode" j are mode j of
the flutter output). Draws the physical motion u = Phi q in three views (top x-y, front y-z, side x-z): the
undeformed stick model thin grey, the deformed shape at the phase of largest amplitude (solid) and 90 deg later
(dashed), the propeller hubs marked. Displacements are scaled for display (the mode has no amplitude); the
scale is written on the plot. Needs matplotlib and numpy (Debian: python3-matplotlib); exits 2 without them,
1 on unreadable or inconsistent input (a flutter output of another model, a point without shape, K out of range).
"""
import argparse
import re

from whirl_plot import fail, pyplot, read_json, save_png

PROG = "plot_modeshape.py"


def load(a):
    data = read_json(PROG, a.json, "flutter_points", "whirl flutter")
    geo = read_json(PROG, a.geometry, "modes", "the airframe export (whirl modes AIRFRAME --out DIR: airframe_geometry.json)")
    for k in ("nodes", "elements", "propellers"):
        if k not in geo:
            fail(PROG, f"{a.geometry}: no '{k}' key: not an airframe_geometry.json of `whirl modes --out`")
    pts = data["flutter_points"]
    if not pts:
        fail(PROG, f"{a.json}: no flutter point: nothing to sketch")
    if not 1 <= a.point <= len(pts):
        fail(PROG, f"--point {a.point}: must be in 1..{len(pts)} (the flutter points of {a.json})")
    p = pts[a.point - 1]
    if "shape" not in p:
        fail(PROG, f"{a.json}: flutter point {a.point} has no 'shape' (written by whirl flutter since the mode sketches)")
    exported = {m["model_mode"]: m for m in geo["modes"] if m.get("model_mode") is not None}
    n = len(p["shape"])
    if sorted(exported) != list(range(1, n + 1)):
        fail(PROG, f"{a.geometry}: {len(exported)} exported modes, but the flutter model of {a.json} has {n}: not the same model")
    # the flutter model's mode names of an airframe export are "modeN" (N the airframe's number): must agree
    for m in data.get("modes", []):
        g = re.fullmatch(r"mode(\d+)", str(m.get("name", "")))
        if g and m["mode"] in exported and int(g.group(1)) != exported[m["mode"]]["mode"]:
            fail(PROG, f'{a.geometry}: flutter mode {m["mode"]} is named {m["name"]} but the geometry file has airframe mode '
                       f'{exported[m["mode"]]["mode"]} there: not the same export')
    return data, geo, p, [exported[j + 1] for j in range(n)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("json", help="flutter.json written by `whirl flutter`, or the --out folder that holds it")
    ap.add_argument("--geometry", required=True, help="airframe_geometry.json of the export (whirl modes AIRFRAME --out DIR; whirl run: RUN/structure/)")
    ap.add_argument("--point", type=int, default=1, help="flutter point K, 1-based in the order of flutter.json (default 1)")
    ap.add_argument("--scale", type=float, default=0.08, help="largest displacement drawn, as a fraction of the model's largest extent (default 0.08)")
    ap.add_argument("--title", help="title (default: model file, method, point, mode, V_F, f_F)")
    ap.add_argument("--out", required=True, help="PNG file to write")
    a = ap.parse_args()
    if not a.scale > 0:
        fail(PROG, f"--scale {a.scale}: must be > 0")
    data, geo, p, modes = load(a)
    plt = pyplot(PROG)
    import numpy as np

    ids = [nd["id"] for nd in geo["nodes"]]
    index = {i: k for k, i in enumerate(ids)}
    x = np.array([nd["x_m"] for nd in geo["nodes"]], dtype=float)
    q = np.array([complex(re_, im_) for re_, im_ in p["shape"]])
    phi = np.array([m["translations_m"] for m in modes], dtype=float)  # (n_modes, n_nodes, 3)
    if phi.shape[1:] != x.shape:
        fail(PROG, f"{a.geometry}: translations are not 3 per node for every mode")
    u = np.tensordot(q, phi, axes=1)  # (n_nodes, 3) complex
    # phase of the largest real amplitude: maximise |Re(u e^-i phase)|^2 (closed form)
    phase = 0.5 * np.angle(np.sum(u * u))
    r0 = np.real(u * np.exp(-1j * phase))
    r90 = np.real(u * np.exp(-1j * (phase + np.pi / 2)))
    extent = float(np.max(np.ptp(x, axis=0)))
    amp = np.sqrt(np.sum(np.abs(u) ** 2, axis=1))  # complex amplitude per node (bounds every phase)
    amax = float(np.max(amp))
    if not amax > 0:
        fail(PROG, f"{a.json}: flutter point {a.point}: the shape has no translation at any node")
    s = a.scale * extent / amax
    lines = []
    for e in geo["elements"]:
        na, nb = e["nodes"]
        if na in index and nb in index:
            lines.append((index[na], index[nb], e.get("kind", "beam")))
    hubs = [(pr["name"], index[pr["node"]]) for pr in geo["propellers"] if pr["node"] in index]

    fig = plt.figure(figsize=(12, 8.5))
    gs = fig.add_gridspec(2, 2, height_ratios=[1.25, 1.0])
    views = [  # (subplot, horizontal axis, vertical axis, title, invert vertical)
        (fig.add_subplot(gs[0, 0]), 1, 0, "top view (x-y; nose up)", True),
        (fig.add_subplot(gs[1, 0]), 1, 2, "front view (y-z; seen from ahead, y to the right)", False),
        (fig.add_subplot(gs[1, 1]), 0, 2, "side view (x-z; nose left)", False),
    ]
    names = "xyz"
    for ax, h, v, title, inv in views:
        for ia, ib, kind in lines:
            ax.plot(x[[ia, ib], h], x[[ia, ib], v], color="0.75", lw=0.8, zorder=1)
        for r, style, col, lab in ((r0, "-", "C0", "phase of largest amplitude"), (r90, "--", "C1", "90 deg later")):
            d = x + s * r
            for k, (ia, ib, kind) in enumerate(lines):
                ax.plot(d[[ia, ib], h], d[[ia, ib], v], style, color=col, lw=1.4 if kind == "beam" else 0.8, zorder=2,
                        label=lab if k == 0 else None)
            for name, i in hubs:
                ax.plot(d[i, h], d[i, v], "o", color=col, ms=6, mfc="white" if style == "--" else col, zorder=4)
        for name, i in hubs:
            ax.plot(x[i, h], x[i, v], "s", color="0.4", ms=5, zorder=3)
            ax.annotate(f"hub {name}", (x[i, h], x[i, v]), textcoords="offset points", xytext=(5, -12), fontsize=7, color="0.3")
        ax.set_aspect("equal", adjustable="datalim")
        if inv:
            ax.invert_yaxis()
        ax.set_xlabel(f"{names[h]} [m]")
        ax.set_ylabel(f"{names[v]} [m]")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    views[0][0].legend(fontsize=8, loc="lower right")
    info = fig.add_subplot(gs[0, 1])
    info.axis("off")
    # the modal participation: the largest |q_j| (j the flutter output's mode; airframe mode in brackets)
    order = np.argsort(-np.abs(q))[:6]
    part = "\n".join(f'  mode {j + 1} ({modes[j]["mode"]}: {modes[j].get("kind", "")}, {modes[j]["frequency_hz"]:.2f} Hz): '
                     f'|q| = {abs(q[j]):.3f}' for j in order)
    hubmove = "\n".join(f"  hub {name}: amplitude {amp[i] / amax:.3f} of the largest node's" for name, i in hubs)
    kind = "onset" if p.get("onset", True) else "recovery"
    text = (f'flutter point {a.point} ({kind}): mode {p["mode"]} "{p.get("name", "")}" (airframe mode {modes[p["mode"] - 1]["mode"]})\n'
            f'V_F = {p["v_m_s"]:.2f} m/s, f_F = {p["f_hz"]:.3f} Hz\n'
            f'whirl: {p.get("whirl", "") or "-"}\n\n'
            f'largest modal coordinates (flutter mode numbers;\nairframe mode, kind, frequency in brackets):\n{part}\n\n'
            f'{hubmove}\n\n'
            f'u = Phi q (translations), basic frame of {geo.get("source", "")},\n'
            f'drawn at {s:.3g} x (largest nodal amplitude = {100 * a.scale:.0f} % of the\n'
            f'model extent {extent:.2f} m); grey: undeformed; squares: hub nodes')
    info.text(0.0, 1.0, text, va="top", ha="left", fontsize=8, family="monospace", transform=info.transAxes)
    fig.suptitle(a.title or f'{data.get("file", "")} ({data.get("method", "")}): flutter mode sketch, point {a.point}, '
                 f'V_F = {p["v_m_s"]:.1f} m/s', fontsize=10)
    fig.tight_layout()
    save_png(PROG, fig, a.out)


if __name__ == "__main__":
    main()
