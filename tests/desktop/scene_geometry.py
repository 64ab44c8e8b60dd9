"""The desktop tests' oracle, written from the app's printed contract and not from its code: the
camera line polyvox prints (eye, target, up, vertical field of view, viewport) as a GL pinhole
(view = lookAt, projection = perspective), cursor pixels as world rays, their first hit on the
analytic ball of the test scene, and the --voxels CSV with each layer's placement, so painted and
removed voxels can be compared with where the cursor's rays met the ball."""
import math
import re

NUMBER = r"(-?[0-9.]+(?:e[-+]?[0-9]+)?)"
CAMERA_LINE = re.compile(r"polyvox: camera eye " + r"\s+".join([NUMBER] * 3) + r"\s+target\s+" +
                         r"\s+".join([NUMBER] * 3) + r"\s+up\s+" + r"\s+".join([NUMBER] * 3) +
                         r"\s+fov_y\s+" + NUMBER + r"\s+viewport\s+(\d+)\s+(\d+)")
# "layer N position X Y Z orientation W X Y Z voxel_size S", wherever it is written (the CSV's
# header lines, or the log's "polyvox: layer ..." lines after --voxels).
SEP = r"[\s:=,\[\](){}\"]+"  # between a name and its numbers: not "-", which starts a number
LAYER_PLACEMENT = re.compile(r"layer" + SEP + r"(\d+)\b.*?position" + SEP + SEP.join([NUMBER] * 3) +
                             r".*?orientation" + SEP + SEP.join([NUMBER] * 4) + r".*?voxel_size" + SEP + NUMBER)


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalise(a):
    return scale(a, 1.0 / math.sqrt(dot(a, a)))


def rotate(q_wxyz, v):
    """v turned by the unit quaternion [w, x, y, z] (scalar first, as the scripts write it)."""
    w, u = q_wxyz[0], q_wxyz[1:]
    t = scale(cross(u, v), 2.0)
    return add(add(v, scale(t, w)), cross(u, t))


class Camera:
    """A GL pinhole: pixel (px, py) of the viewport, origin top-left, as a world ray."""

    def __init__(self, eye, target, up, fov_y_deg, width, height):
        self.eye, self.target, self.up = eye, target, up
        self.fov_y_deg, self.width, self.height = fov_y_deg, width, height
        self.forward = normalise(sub(target, eye))
        self.right = normalise(cross(self.forward, up))
        self.true_up = cross(self.right, self.forward)
        self.tan_half = math.tan(math.radians(fov_y_deg) / 2)

    @staticmethod
    def parse(line):
        m = CAMERA_LINE.search(line)
        if not m:
            return None
        v = [float(x) for x in m.groups()]
        return Camera(tuple(v[0:3]), tuple(v[3:6]), tuple(v[6:9]), v[9], int(v[10]), int(v[11]))

    def ray(self, px, py):
        """The direction through the centre of pixel (px, py)."""
        ndc_x = 2.0 * (px + 0.5) / self.width - 1.0
        ndc_y = 1.0 - 2.0 * (py + 0.5) / self.height
        aspect = self.width / self.height
        d = add(self.forward, add(scale(self.right, ndc_x * self.tan_half * aspect),
                                  scale(self.true_up, ndc_y * self.tan_half)))
        return normalise(d)

    def project(self, p):
        """The viewport pixel (x, y) where world point p appears, or None behind the eye."""
        d = sub(p, self.eye)
        z = dot(d, self.forward)
        if z <= 0:
            return None
        ndc_x = dot(d, self.right) / (z * self.tan_half * self.width / self.height)
        ndc_y = dot(d, self.true_up) / (z * self.tan_half)
        return ((ndc_x + 1.0) * self.width / 2 - 0.5, (1.0 - ndc_y) * self.height / 2 - 0.5)

    def __str__(self):
        f = lambda v: "(" + ", ".join(f"{c:.3f}" for c in v) + ")"  # noqa: E731
        return (f"eye {f(self.eye)} target {f(self.target)} up {f(self.up)} fov_y {self.fov_y_deg:g} "
                f"viewport {self.width}x{self.height}")


def first_hit(origin, direction, centre, radius):
    """The nearest point in front of origin where the ray meets the sphere, or None."""
    oc = sub(origin, centre)
    b = dot(oc, direction)
    c = dot(oc, oc) - radius * radius
    disc = b * b - c
    if disc < 0:
        return None
    t = -b - math.sqrt(disc)
    if t < 0:
        t = -b + math.sqrt(disc)
    if t < 0:
        return None
    return add(origin, scale(direction, t))


def distance_to_segment(p, a, b):
    ab, ap = sub(b, a), sub(p, a)
    denom = dot(ab, ab)
    t = 0.0 if denom == 0 else max(0.0, min(1.0, dot(ap, ab) / denom))
    return math.dist(p, add(a, scale(ab, t)))


class Path:
    """A polyline, measured against many points (hundreds of thousands of voxels): each segment's
    numbers are worked out once, and a segment whose bounding sphere is farther than the best so
    far is skipped."""

    def __init__(self, points):
        self.segments = []
        pairs = zip(points, points[1:]) if len(points) > 1 else [(points[0], points[0])]
        for a, b in pairs:
            d = sub(b, a)
            length2 = dot(d, d)
            mid = scale(add(a, b), 0.5)
            self.segments.append((a[0], a[1], a[2], d[0], d[1], d[2], 1.0 / length2 if length2 > 0 else 0.0,
                                  mid[0], mid[1], mid[2], math.sqrt(length2) / 2))

    def distance(self, p):
        px, py, pz = p
        best = math.inf
        for ax, ay, az, dx, dy, dz, inv, mx, my, mz, half in self.segments:
            if math.sqrt((px - mx) ** 2 + (py - my) ** 2 + (pz - mz) ** 2) - half >= best:
                continue
            t = ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) * inv
            t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
            d = math.sqrt((px - ax - t * dx) ** 2 + (py - ay - t * dy) ** 2 + (pz - az - t * dz) ** 2)
            if d < best:
                best = d
        return best


def distance_to_path(p, points):
    """The distance from p to the polyline through points (one point: to that point)."""
    return Path(points).distance(p)


class LayerPlacement:
    def __init__(self, position, orientation, voxel_size):
        self.position, self.orientation, self.voxel_size = position, orientation, voxel_size

    def centre(self, i, j, k):
        """The world centre of leaf voxel (i, j, k)."""
        s = self.voxel_size
        return add(self.position, rotate(self.orientation, ((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s)))

    def grid_coordinates(self, p):
        """World point p in the layer's grid, in voxels (voxel (i, j, k) spans [i, i+1] x ...)."""
        w, x, y, z = self.orientation
        return scale(rotate((w, -x, -y, -z), sub(p, self.position)), 1.0 / self.voxel_size)

    def __str__(self):
        return (f"position {tuple(round(c, 4) for c in self.position)} orientation "
                f"{tuple(round(c, 4) for c in self.orientation)} voxel_size {self.voxel_size:g}")


def layer_placements(lines):
    """{layer number: LayerPlacement} from every line that says where a layer is."""
    out = {}
    for line in lines:
        m = LAYER_PLACEMENT.search(line)
        if m:
            v = [float(x) for x in m.groups()[1:]]
            out[int(m.group(1))] = LayerPlacement(tuple(v[0:3]), tuple(v[3:7]), v[7])
    return out


def read_voxels(path):
    """({(layer, i, j, k): (r, g, b, a)}, [the lines that are not voxels: the header]) of a CSV."""
    voxels, header = {}, []
    with open(path) as f:
        for line in f:
            fields = line.strip().split(",")
            if len(fields) == 8 and all(x.strip().isdigit() for x in fields):
                v = [int(x) for x in fields]
                voxels[tuple(v[:4])] = tuple(v[4:])
            elif line.strip():
                header.append(line.rstrip("\n"))
    return voxels, header


def colour_bytes(rgba):
    """A linear 0..1 colour as the CSV writes it: each channel rounded to 0..255."""
    return tuple(int(math.floor(min(max(c, 0.0), 1.0) * 255.0 + 0.5)) for c in rgba)


def close_colour(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))
