#!/usr/bin/env python3
"""Writes the textures of scenes/interior.sc into scenes/textures/ (standard library only).

planks.png  256x256 wooden floor boards: eight boards with staggered joints, grain and dark gaps.
notice.png  256x192 a printed notice: a heading and lines of small made-up glyphs on paper,
            1-pixel strokes, so it aliases when minified (the fine texture of the scene).

Both are deterministic (fixed seeds), so rerunning the script gives the same bytes.
"""
import math
import random
import struct
import zlib
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "scenes" / "textures"


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def write_png(path: Path, pixels) -> None:
    """pixels: list of rows, each a list of (r, g, b) tuples of ints 0..255."""
    height, width = len(pixels), len(pixels[0])
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in pixels)
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    path.write_bytes(png)


def clamp(v: float) -> int:
    return max(0, min(255, int(round(v))))


def planks(size: int = 256, boards: int = 8) -> list:
    rng = random.Random(1907)
    width = size // boards
    base = [(rng.uniform(0.8, 1.15), rng.uniform(0, 6.28), rng.randrange(size)) for _ in range(boards)]
    # Each board is cut into two lengths at a joint, staggered from board to board.
    tones = [[rng.uniform(0.85, 1.12) for _ in range(2)] for _ in range(boards)]
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            b, u = divmod(x, width)
            tone, phase, joint = base[b]
            piece = 0 if (y - joint) % size < size // 2 else 1
            t = tone * tones[b][piece]
            grain = 0.5 + 0.5 * math.sin(0.9 * u + 2.5 * math.sin(y / 23.0 + phase) + phase)
            streak = 0.5 + 0.5 * math.sin(0.31 * u * (1 + 0.1 * piece) + y / 57.0 + 3 * phase)
            shade = t * (0.82 + 0.1 * grain + 0.08 * streak)
            r, g, bl = 150 * shade, 98 * shade, 58 * shade
            if u == 0 or (y - joint) % size in (0, size // 2):
                r, g, bl = r * 0.45, g * 0.45, bl * 0.45
            row.append((clamp(r), clamp(g), clamp(bl)))
        rows.append(row)
    return rows


def glyph_font(count: int, rng: random.Random, w: int, h: int) -> list:
    """Made-up glyphs: each a w x h bit pattern built from strokes, so it reads as lettering."""
    glyphs = []
    for _ in range(count):
        bits = [[0] * w for _ in range(h)]
        for _ in range(rng.randint(2, 3)):
            kind = rng.choice("vhd")
            if kind == "v":
                x = rng.randrange(w)
                y0, y1 = sorted((rng.randrange(h), rng.randrange(h)))
                for y in range(y0, max(y1, y0 + 2) + 1):
                    bits[min(y, h - 1)][x] = 1
            elif kind == "h":
                y = rng.randrange(h)
                for x in range(w):
                    bits[y][x] = 1
            else:
                for i in range(min(w, h)):
                    bits[i if rng.random() < 0.5 else h - 1 - i][i] = 1
        glyphs.append(bits)
    return glyphs


def notice(width: int = 256, height: int = 192) -> list:
    rng = random.Random(2024)
    paper, ink, red = (236, 228, 206), (34, 30, 28), (150, 32, 28)
    img = [[paper for _ in range(width)] for _ in range(height)]
    # A faint paper tint so the page is not flat.
    for y in range(height):
        for x in range(width):
            v = 4 * math.sin(x / 17.0 + y / 29.0)
            img[y][x] = tuple(clamp(c + v) for c in paper)
    small = glyph_font(30, rng, 3, 5)
    big = glyph_font(12, rng, 5, 7)

    def text_line(y: int, font: list, scale: int, colour, left: int, right: int) -> None:
        x = left
        gw = len(font[0][0]) * scale
        while x + gw < right:
            for _ in range(rng.randint(2, 7)):
                if x + gw >= right:
                    break
                g = rng.choice(font)
                for gy, bits in enumerate(g):
                    for gx, bit in enumerate(bits):
                        if bit:
                            for sy in range(scale):
                                for sx in range(scale):
                                    img[y + gy * scale + sy][x + gx * scale + sx] = colour
                x += gw + scale
            x += 2 * gw
    # Heading, a red rule, two columns of body text, and a footer line.
    text_line(10, big, 2, red, 16, width - 16)
    for x in range(16, width - 16):
        img[30][x] = red
        img[31][x] = red
    for col_left, col_right in ((16, width // 2 - 6), (width // 2 + 6, width - 16)):
        y = 38
        while y < height - 26:
            right = col_right if rng.random() > 0.15 else col_left + (col_right - col_left) // 2
            text_line(y, small, 1, ink, col_left, right)
            y += 7
    text_line(height - 16, big, 1, ink, 16, width // 2)
    return img


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    write_png(OUT / "planks.png", planks())
    write_png(OUT / "notice.png", notice())
