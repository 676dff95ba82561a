"""Labels that do not cover each other, the arrows they name or the points they mark, in the
figures of scripts/figures.py and scripts/trial_plots.py; and the checks the tests run on a drawn
figure (tests/python/test_figures.py).

Everything here works on the laid-out figure (after tight_layout and one draw, so that the axes'
positions and an equal aspect are final), in display coordinates (pixels), through matplotlib's
get_window_extent. Plain matplotlib (Agg).
"""
from __future__ import annotations

if __name__ == "__main__":
    import venv_python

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


def place(ax, text, candidates, obstacles, r):
    """Moves `text` (a Text on `ax`) to the first of `candidates` ((x, y) or (x, y, ha) in data
    coordinates) where it lies inside the axes and overlaps none of `obstacles` (pixel boxes), and
    adds its box to them. Where none fits it stays at the first candidate (the tests then fail and
    name it). Returns the index of the candidate taken (-1: none fitted)."""
    frame = ax.get_window_extent(r)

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
