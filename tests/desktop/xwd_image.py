"""A reader for the screenshots `xwd -silent` writes (X Window Dump, file version 7), so the desktop
tests can look at the PolyVox window's pixels with the standard library alone.
Layout (X11's XWDFile.h): a header of 25 big-endian CARD32 fields, the window name (the rest of
header_size), ncolors colormap entries of 12 bytes, then height rows of bytes_per_line bytes.
Only what an Xvfb -screen 0 WxHx24 gives is read: a TrueColor/DirectColor ZPixmap with 24 or 32
bits a pixel; anything else is refused with its header values, not guessed at."""
import struct

HEADER_FIELDS = (
    "header_size", "file_version", "pixmap_format", "pixmap_depth", "pixmap_width", "pixmap_height",
    "xoffset", "byte_order", "bitmap_unit", "bitmap_bit_order", "bitmap_pad", "bits_per_pixel",
    "bytes_per_line", "visual_class", "red_mask", "green_mask", "blue_mask", "bits_per_rgb",
    "colormap_entries", "ncolors", "window_width", "window_height", "window_x", "window_y",
    "window_bdrwidth")
Z_PIXMAP = 2
TRUE_COLOR, DIRECT_COLOR = 4, 5
LSB_FIRST = 0


class XwdError(ValueError):
    pass


class Image:
    """An RGB image: three bytes objects, one a channel, row-major from the top-left pixel."""

    def __init__(self, width, height, red, green, blue, name=""):
        self.width, self.height, self.name = width, height, name
        self.red, self.green, self.blue = red, green, blue

    def pixel(self, x, y):
        i = y * self.width + x
        return (self.red[i], self.green[i], self.blue[i])

    def row(self, y):
        """The pixels of row y as a list of (r, g, b)."""
        s = y * self.width
        e = s + self.width
        return list(zip(self.red[s:e], self.green[s:e], self.blue[s:e]))

    def pixels(self, x0=0, y0=0, x1=None, y1=None):
        """Every (x, y, (r, g, b)) in the rectangle [x0, x1) x [y0, y1), clipped to the image."""
        x1 = self.width if x1 is None else min(x1, self.width)
        y1 = self.height if y1 is None else min(y1, self.height)
        x0, y0 = max(0, x0), max(0, y0)
        for y in range(y0, y1):
            s = y * self.width
            for x in range(x0, x1):
                yield x, y, (self.red[s + x], self.green[s + x], self.blue[s + x])


def _mask_shift_bits(mask):
    if mask == 0:
        raise XwdError("a colour mask is zero")
    shift = (mask & -mask).bit_length() - 1
    bits = (mask >> shift).bit_length()
    if (mask >> shift) != (1 << bits) - 1:
        raise XwdError(f"colour mask {mask:#x} is not one run of bits")
    return shift, bits


def read_xwd(data):
    """Decodes the bytes of an XWD file into an Image; raises XwdError saying what is unsupported."""
    if len(data) < 100:
        raise XwdError(f"{len(data)} bytes is too short for an XWD header (100 bytes)")
    h = dict(zip(HEADER_FIELDS, struct.unpack(">25I", data[:100])))
    if h["file_version"] != 7:
        raise XwdError(f"XWD file version {h['file_version']}, not 7 (or not an XWD file)")
    if h["pixmap_format"] != Z_PIXMAP:
        raise XwdError(f"pixmap format {h['pixmap_format']}, not ZPixmap (2)")
    if h["visual_class"] not in (TRUE_COLOR, DIRECT_COLOR):
        raise XwdError(f"visual class {h['visual_class']}, not TrueColor (4) or DirectColor (5)")
    bpp = h["bits_per_pixel"]
    if bpp not in (24, 32):
        raise XwdError(f"{bpp} bits per pixel; only 24 and 32 are read")
    w, ht, stride = h["pixmap_width"], h["pixmap_height"], h["bytes_per_line"]
    if stride < w * bpp // 8:
        raise XwdError(f"bytes_per_line {stride} is less than {w} pixels of {bpp} bits")
    name_end = h["header_size"]
    name = data[100:name_end].split(b"\0", 1)[0].decode("latin-1")
    pixels_at = name_end + 12 * h["ncolors"]
    if len(data) < pixels_at + stride * ht:
        raise XwdError(f"{len(data)} bytes; the header promises {pixels_at + stride * ht}")
    pixel_bytes = bpp // 8
    channels = []
    for mask_name in ("red_mask", "green_mask", "blue_mask"):
        shift, bits = _mask_shift_bits(h[mask_name])
        channels.append((shift, bits))
    rows = [data[pixels_at + y * stride:pixels_at + y * stride + w * pixel_bytes] for y in range(ht)]
    packed = b"".join(rows)
    out = []
    for shift, bits in channels:
        if bits == 8 and shift % 8 == 0:
            # The channel is one whole byte of each pixel: slice it out (the fast path).
            byte_in_value = shift // 8
            offset = byte_in_value if h["byte_order"] == LSB_FIRST else pixel_bytes - 1 - byte_in_value
            out.append(bytes(packed[offset::pixel_bytes]))
        else:
            order = "little" if h["byte_order"] == LSB_FIRST else "big"
            top = (1 << bits) - 1
            values = bytearray(w * ht)
            for n in range(w * ht):
                v = int.from_bytes(packed[n * pixel_bytes:(n + 1) * pixel_bytes], order)
                values[n] = (((v >> shift) & top) * 255 + top // 2) // top
            out.append(bytes(values))
    return Image(w, ht, out[0], out[1], out[2], name)


def read_xwd_file(path):
    with open(path, "rb") as f:
        return read_xwd(f.read())
