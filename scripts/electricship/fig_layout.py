"""Labels that do not cover each other, the arrows they name or the points they mark, in the
figures of electricship.figures and electricship.trial_plots; and the checks the tests run on a drawn
figure (tests/python/test_figures.py).

Everything here works on the laid-out figure (after tight_layout and one draw, so that the axes'
positions and an equal aspect are final), in display coordinates (pixels), through matplotlib's
get_window_extent. Plain matplotlib (Agg).
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)


def renderer(fig):
    """The figure's renderer after one draw (positions and aspect final)."""
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def box(artist, r):
    """The artist's extent in pixels (a text's at its present position; its bbox patch, where it
    has one, adds its pad)."""
    b = artist.get_window_extent(r)
    patch = artist.get_bbox_patch() if hasattr(artist, "get_bbox_patch") else None
    if patch is not None:
        pad = patch.get_boxstyle().pad * artist.get_fontsize() * r.points_to_pixels(1.0)
        b = b.expanded(1.0, 1.0).padded(pad)
    return b


def point_box(ax, x, y, r, half=4.0):
    """A square of 2 half pixels around the data point (x, y): a marker as an obstacle."""
    from matplotlib.transforms import Bbox

    px, py = ax.transData.transform((x, y))
    return Bbox.from_extents(px - half, py - half, px + half, py + half)


def overlap(a, b, pad=0.0) -> bool:
    """True where the two pixel boxes share more than `pad` pixels each way."""
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > pad) and (min(a.y1, b.y1) - max(a.y0, b.y0) > pad)


def inside(a, b) -> bool:
    """True where box a lies inside box b."""
    return a.x0 >= b.x0 - 0.5 and a.x1 <= b.x1 + 0.5 and a.y0 >= b.y0 - 0.5 and a.y1 <= b.y1 + 0.5


def spiral(x, y, step, rings=12, spokes=16):
    """Positions around (x, y) on rings `step` apart (data units): a search for a free place."""
    import math

    return [(x + k * step * math.cos(2 * math.pi * j / spokes), y + k * step * math.sin(2 * math.pi * j / spokes))
            for k in range(1, rings + 1) for j in range(spokes)]


def place(ax, text, candidates, obstacles, r, step=None):
    """Moves `text` (a Text on `ax`) to the first of `candidates` ((x, y) or (x, y, ha) in data
    coordinates) where it lies inside the axes and overlaps none of `obstacles` (pixel boxes), and
    adds its box to them; with `step` (data units), where no candidate fits, the nearest free place
    on rings around the first. Where none fits it stays at the first candidate (the tests then fail
    and name it). Returns the index of the candidate taken (-1: none fitted)."""
    frame = ax.get_window_extent(r)
    if step:
        candidates = list(candidates) + spiral(*candidates[0][:2], step)

    def put(c):
        text.set_position(c[:2])
        if len(c) > 2:
            text.set_horizontalalignment(c[2])
        return box(text, r)

    for k, c in enumerate(candidates):
        b = put(c)
        if inside(b, frame) and not any(overlap(b, o) for o in obstacles):
            obstacles.append(b)
            return k
    obstacles.append(put(candidates[0]))
    return -1


def arrow_boxes(ax, r):
    """The pixel boxes of the axes' annotation arrows (the dimension lines)."""
    return [a.arrow_patch.get_window_extent(r) for a in ax.texts
            if getattr(a, "arrow_patch", None) is not None]


def labels(ax):
    """The axes' visible, non-empty texts (annotation texts included)."""
    return [t for t in ax.texts if t.get_visible() and t.get_text().strip()]


def clashes(fig, markers=()) -> list[str]:
    """What a reader would see as a clash on a drawn figure, one line each: two labels covering
    each other, a label on a dimension arrow it does not name (an arrow is its own annotation's),
    a label over one of `markers` ((ax, x, y, name) in data coordinates), a label outside its axes."""
    r = renderer(fig)
    out = []
    for ax in fig.axes:
        frame = ax.get_window_extent(r)
        texts = labels(ax)
        boxes = [box(t, r) for t in texts]
        for i, (t, b) in enumerate(zip(texts, boxes)):
            name = t.get_text().replace("\n", " ")
            if not inside(b, frame):
                out.append(f"{ax.get_title()!r}: {name!r} outside the axes")
            for t2, b2 in zip(texts[i + 1:], boxes[i + 1:]):
                if overlap(b, b2, pad=1.0):
                    out.append(f"{ax.get_title()!r}: {name!r} over {t2.get_text()!r}".replace("\n", " "))
            for a in ax.texts:
                if a is t or getattr(a, "arrow_patch", None) is None or (a.get_gid() and a.get_gid() == t.get_gid()):
                    continue
                if overlap(b, a.arrow_patch.get_window_extent(r), pad=1.0):
                    out.append(f"{ax.get_title()!r}: {name!r} on the arrow {a.get_gid() or a.get_text()!r}"
                               .replace("\n", " "))
            for m_ax, x, y, m_name in markers:
                if m_ax is ax and overlap(b, point_box(ax, x, y, r)):
                    out.append(f"{ax.get_title()!r}: {name!r} over {m_name}")
    return out


UNITS = ("A", "V", "Hz", "kN·m", "N·m", "rpm", "m/s", "rad/s", "kW", "MW", "m", "s", "ms", "µs", "deg", "°", "L", "%", "kN")


def data_lines(ax):
    """The axes' curves of data (more than two points: not a limit line drawn by axhline)."""
    return [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 2 and ln.get_visible()]


def units_missing(fig) -> list[str]:
    """The panels (titled axes with curves) whose y label names no unit (a ratio's is "(1)"); and
    those plotting a current (a legend entry with 'current') whose label has no ampere."""
    import re

    out = []
    for ax in fig.axes:
        if not data_lines(ax) or not ax.get_title(loc="left") + ax.get_title():
            continue
        label = ax.get_ylabel()
        words = set(re.findall(r"[^\s,;:()=/0-9.]+", label))
        if not words & set(UNITS) and "(1)" not in label and "(1;" not in label:
            out.append(f"{ax.get_title(loc='left')!r}: y label {label!r} names no unit")
        names = [ln.get_label() for ln in data_lines(ax)]
        if any("current" in n for n in names) and "A" not in words:
            out.append(f"{ax.get_title(loc='left')!r}: plots a current, y label {label!r} without A")
    return out


def _span(lines, x0=None, x1=None):
    import numpy as np

    vals = []
    for ln in lines:
        x, y = np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)
        keep = np.ones(len(x), bool) if x0 is None else (x >= x0) & (x <= x1)
        vals.append(y[keep])
    vals = np.concatenate(vals) if vals else np.array([0.0])
    return float(np.max(vals) - np.min(vals))


def unreadable(fig, flat=0.2, coincide=0.01, zoom_fill=0.5) -> list[str]:
    """Panels a reader cannot read, one line each: curves spanning less than `flat` of the panel's
    y-range with no zoom inset in which they fill at least `zoom_fill` of its height; two curves
    lying within `coincide` of the y-range of each other over 90 % of the run with no inset in
    which they part by more than 5 % of its height, nor a panel of their own."""
    import numpy as np

    out = []
    for ax in fig.axes:
        lines = data_lines(ax)
        if not lines:
            continue
        name = ax.get_title(loc="left") or ax.get_title()
        lo, hi = ax.get_ylim()
        insets = [c for c in ax.child_axes if data_lines(c)]

        def fills(ins):
            a, b = ins.get_xlim()
            ilo, ihi = ins.get_ylim()
            return _span(data_lines(ins), a, b) / (ihi - ilo)

        if _span(lines) / (hi - lo) < flat and not any(fills(c) >= zoom_fill for c in insets):
            out.append(f"{name!r}: the curves span {100 * _span(lines) / (hi - lo):.1f} % of the panel, no zoom")
        for i, a in enumerate(lines):
            for b in lines[i + 1:]:
                ya, yb = np.asarray(a.get_ydata(), float), np.asarray(b.get_ydata(), float)
                if len(ya) != len(yb) or np.mean(np.abs(ya - yb) < coincide * (hi - lo)) < 0.9:
                    continue
                parted = False
                for c in insets:
                    cl = data_lines(c)
                    if len(cl) >= 2:
                        d = np.max(np.abs(np.asarray(cl[0].get_ydata(), float) - np.asarray(cl[1].get_ydata(), float)))
                        parted |= d > 0.05 * (c.get_ylim()[1] - c.get_ylim()[0])
                if not parted:
                    out.append(f"{name!r}: {a.get_label()!r} and {b.get_label()!r} on top of each other")
    return out


def _is_hline(ln) -> bool:
    """A limit line drawn by axhline (x in axes fraction 0 ... 1)."""
    return list(ln.get_xdata()) == [0, 1] and ln.get_transform() is not ln.axes.transData


def legends_over_data(fig) -> list[str]:
    """The legends that cover a data point (of a curve or a marker) of their axes."""
    import numpy as np

    r = renderer(fig)
    out = []
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is None:
            continue
        b = leg.get_window_extent(r)
        for ln in ax.get_lines():
            if _is_hline(ln) or not len(ln.get_xdata()):
                continue
            xy = np.column_stack([np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)])
            px = ln.get_transform().transform(xy)
            if np.any((px[:, 0] > b.x0) & (px[:, 0] < b.x1) & (px[:, 1] > b.y0) & (px[:, 1] < b.y1)):
                out.append(f"{ax.get_title(loc='left') or ax.get_title() or ax.get_ylabel()!r}: the legend covers "
                           f"{ln.get_label()!r}")
    return out


def limits_outside(fig) -> list[str]:
    """The limit lines (axhline) outside their panel's y-range, where no reader sees them."""
    out = []
    for ax in fig.axes:
        lo, hi = ax.get_ylim()
        for ln in ax.get_lines():
            y = float(ln.get_ydata()[0]) if _is_hline(ln) else None
            if y is not None and not lo < y < hi:
                out.append(f"{ax.get_ylabel()!r}: {ln.get_label()!r} at {y:g} outside {lo:g} ... {hi:g}")
    return out


def empty_panels(fig, floor=1e-6) -> list[str]:
    """The panels whose curves do not move (all within `floor` in their own unit): nothing to read."""
    out = []
    for ax in fig.axes:
        lines = data_lines(ax)
        if lines and _span(lines) < floor:
            out.append(f"{ax.get_ylabel()!r}: its curves span {_span(lines):.2g}")
    return out


def frame_fill(ax) -> tuple[float, float]:
    """How much of the axes' x- and y-range the curves fill (0 ... 1 each)."""
    import numpy as np

    lines = [ln for ln in data_lines(ax)]
    xs = np.concatenate([np.asarray(ln.get_xdata(), float) for ln in lines])
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return float(np.ptp(xs) / (x1 - x0)), _span(lines) / (y1 - y0)
