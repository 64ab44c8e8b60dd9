"""What the desktop tests read from a screenshot of the PolyVox window, by colour alone: the status
bar (its exact background along the bottom, light text on it), error boxes (their exact
background), paint of the brush's orange hue in a part of the view, and how much of the view the
test ball's blue covers. UI colours are the app's contract, drawn as given, so they are exact; the
painting is shaded, so it is told apart by hue. (Counting pixels unlike the background would not
do: the floor grid under the ball fills much of the view and is no flat colour.)"""

STATUS_BAR = (38, 38, 46)
ERROR_BOX = (140, 20, 20)
# Where the painting view shows and no panel is (the contract's layout): side panels cover x < ~200
# and x > ~980, a menu bar the top, the status bar the bottom.
VIEW = (210, 40, 970, 680)


def status_bar(image, rows=40):
    """(bar rows, share of the width the bar colour covers, light text pixels on the bar)."""
    bottom = range(image.height - rows, image.height)
    bar_rows = [y for y in bottom if image.row(y).count(STATUS_BAR) >= 0.5 * image.width]
    covered = set()
    for y in bar_rows:
        covered.update(x for x, p in enumerate(image.row(y)) if p == STATUS_BAR)
    light = 0
    if bar_rows:
        for y in range(min(bar_rows), max(bar_rows) + 1):
            light += sum(1 for p in image.row(y) if min(p) >= 150)
    return bar_rows, len(covered) / image.width, light


def count_colour(image, colour):
    return sum(image.row(y).count(colour) for y in range(image.height))


def is_brush_hue(p):
    """The default brush's orange (230, 140, 51: green 0.61 and blue 0.22 of red) under any
    shading (the renderer scales all three channels alike); not the ball's blue, the grey sky and
    floor, white UI, nor the yellow (255, 199, 64: green 0.78 of red) the selected layer's box is
    drawn in."""
    r, g, b = p
    return r >= 40 and 0.45 * r <= g <= 0.72 * r and b <= 0.45 * r


def count_brush_hue(image, box):
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    return sum(1 for _, _, p in image.pixels(x0, y0, x1, y1) if is_brush_hue(p))


def is_ball_hue(p):
    """The test ball's blue (51, 102, 204) under any shading, even its dark rim; the near-black
    sky, the grey floor grid and its lines (blue exceeds red by at most ~18 there) are not."""
    r, g, b = p
    return b >= r + 25 and b >= g + 15


def count_ball_hue(image, box=VIEW):
    x0, y0, x1, y1 = box
    return sum(1 for _, _, p in image.pixels(x0, y0, x1, y1) if is_ball_hue(p))
