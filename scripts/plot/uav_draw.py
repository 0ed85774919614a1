"""Drawing pieces shared by the UAV pictures (plot_uav.py for mcoa_plan --plot, plot_paper_uav.py
for paper_uav): the terrain, the threats and paths in a 3-D view and in a top view.

`world` is UavScenario::describe() as JSON: bounds, terrain {x, y, height} (a grid resampled
for plots), threats [{x, y, radius[, zmin][, zmax]}], start and goal (absolute z), altitude
{min, max} above the terrain, drone_radius, danger_margin. A path is an (n, 3) array of x, y
and absolute z."""
import matplotlib
import numpy as np
from matplotlib.colors import LinearSegmentedColormap
from matplotlib.patches import Circle

# Colour-blind-safe path colours (Okabe-Ito), none of them the threats' red or the terrain's.
PATH_COLORS = ["#0072B2", "#E69F00", "#CC79A7", "#000000", "#56B4E9", "#009E73", "#D55E00", "#F0E442"]
THREAT_COLOR = "#C00000"
# Matplotlib's "terrain" without its blue (sea) end: the lowest ground is green, not water.
TERRAIN = LinearSegmentedColormap.from_list("land", matplotlib.colormaps["terrain"](np.linspace(0.25, 1.0, 256)))


def terrain(world):
    t = world["terrain"]
    return np.array(t["x"], float), np.array(t["y"], float), np.array(t["height"], float)


def top_of_view(world, paths=()):
    """Height up to which the 3-D view (and the infinite threat cylinders) reach."""
    _, _, H = terrain(world)
    top = float(H.max()) + float(world.get("altitude", {}).get("max", 0.0))
    for p in paths:
        if len(p):
            top = max(top, float(np.max(p[:, 2])))
    return 1.05 * top


def draw_top(ax, fig, world, paths, labels=None, colorbar=True, numbers=True):
    """Top view: terrain contours (with a colour bar), threats (radius filled; dashed: the
    danger band; hatched: a finite z range), the paths, start and goal."""
    xs, ys, H = terrain(world)
    cf = ax.contourf(xs, ys, H, levels=20, cmap=TERRAIN)
    ax.contour(xs, ys, H, levels=20, colors="k", linewidths=0.3, alpha=0.5)
    if colorbar:
        fig.colorbar(cf, ax=ax, shrink=0.85, label="terrain height")
    band = world.get("drone_radius", 0) + world.get("danger_margin", 0)
    threats = world.get("threats", [])
    for i, c in enumerate(threats):
        finite = "zmin" in c or "zmax" in c
        ax.add_patch(Circle((c["x"], c["y"]), c["radius"] + band, fill=False, ls="--", ec=THREAT_COLOR, lw=0.8))
        ax.add_patch(Circle((c["x"], c["y"]), c["radius"], fc="orange" if finite else THREAT_COLOR, ec=THREAT_COLOR,
                            alpha=0.8, hatch="//" if finite else None))
        if numbers and len(threats) <= 30:
            label = str(i + 1)
            if finite:
                label += "\nz %g..%g" % (c.get("zmin", float("-inf")), c.get("zmax", float("inf")))
            ax.annotate(label, (c["x"], c["y"]), ha="center", va="center", fontsize=8,
                        color="black" if finite else "white", fontweight="bold")
    for k, p in enumerate(paths):
        if len(p):
            ax.plot(p[:, 0], p[:, 1], "-o", color=PATH_COLORS[k % len(PATH_COLORS)], ms=3, lw=1.6,
                    label=labels[k] if labels else None)
    ax.plot(*world["start"][:2], "^", color="#00A000", mec="k", ms=11, label="start", zorder=5)
    ax.plot(*world["goal"][:2], "*", color="#FF00FF", mec="k", ms=15, label="goal", zorder=5)
    ax.set_xlim(world["bounds"]["x"])
    ax.set_ylim(world["bounds"]["y"])
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")


def _cylinder(ax, x, y, r, z0, z1, color):
    a = np.linspace(0, 2 * np.pi, 40)
    z = np.array([z0, z1])
    A, Z = np.meshgrid(a, z)
    ax.plot_surface(x + r * np.cos(A), y + r * np.sin(A), Z, color=color, alpha=0.35, linewidth=0,
                    shade=False, zorder=2)
    ax.plot(x + r * np.cos(a), y + r * np.sin(a), np.full_like(a, z1), color=color, lw=0.8, zorder=2)


def draw_3d(ax, world, paths, labels=None, elev=38, azim=-125):
    """3-D view: the terrain surface, the threat cylinders (infinite ones up to the top of the
    view; a finite one over its z range), the paths at their absolute altitude, start and goal.
    ax must be made with computed_zorder=False (new_3d_axes): mplot3d's own depth sort hides a
    path behind the terrain surface it flies over; drawn in order, the paths stay on top."""
    xs, ys, H = terrain(world)
    X, Y = np.meshgrid(xs, ys)
    top = top_of_view(world, paths)
    ax.plot_surface(X, Y, H, cmap=TERRAIN, rcount=70, ccount=70, linewidth=0, antialiased=False, alpha=0.9,
                    zorder=1)
    bottom = float(H.min())
    # Without mplot3d's depth sort, the cylinders farthest from the viewer are drawn first.
    view = np.array([np.cos(np.radians(azim)), np.sin(np.radians(azim))])
    for c in sorted(world.get("threats", []), key=lambda c: float(np.dot(view, [c["x"], c["y"]]))):
        z0 = max(bottom, c.get("zmin", bottom))
        z1 = min(top, c.get("zmax", top))
        if z1 > z0:
            _cylinder(ax, c["x"], c["y"], c["radius"], z0, z1, THREAT_COLOR)
    for k, p in enumerate(paths):
        if len(p):
            # Drawn last and on top (zorder is only a hint for mplot3d, but it helps here).
            ax.plot(p[:, 0], p[:, 1], p[:, 2], "-o", color=PATH_COLORS[k % len(PATH_COLORS)], ms=2.5, lw=2.0,
                    label=labels[k] if labels else None, zorder=10)
    s, g = world["start"], world["goal"]
    ax.scatter([s[0]], [s[1]], [s[2]], marker="^", s=90, color="#00A000", edgecolor="k", depthshade=False,
               label="start", zorder=11)
    ax.scatter([g[0]], [g[1]], [g[2]], marker="*", s=160, color="#FF00FF", edgecolor="k", depthshade=False,
               label="goal", zorder=11)
    ax.set_xlim(world["bounds"]["x"])
    ax.set_ylim(world["bounds"]["y"])
    ax.set_zlim(bottom, top)
    span = max(world["bounds"]["x"][1] - world["bounds"]["x"][0], world["bounds"]["y"][1] - world["bounds"]["y"][0])
    ax.set_box_aspect((1, (world["bounds"]["y"][1] - world["bounds"]["y"][0]) / span,
                       max(0.25, min(0.6, (top - bottom) / span))), zoom=1.05)
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x", labelpad=2)
    ax.set_ylabel("y", labelpad=2)
    ax.set_zlabel("altitude", labelpad=2)
    ax.tick_params(labelsize=8, pad=0)


def new_3d_axes(fig, spec):
    """A 3-D axes that draws in zorder (see draw_3d)."""
    return fig.add_subplot(spec, projection="3d", computed_zorder=False)
