#!/usr/bin/env python3
"""Writes checker.png: a 16x16 two-colour checker (4x4-pixel squares), the lass test texture."""
import struct
import zlib
from pathlib import Path

SIZE, SQUARE = 16, 4
LIGHT, DARK = (235, 225, 200), (40, 70, 140)


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


rows = b""
for y in range(SIZE):
    rows += b"\x00" + b"".join(bytes(LIGHT if (x // SQUARE + y // SQUARE) % 2 == 0 else DARK) for x in range(SIZE))
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0))
       + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))
Path(__file__).with_name("checker.png").write_bytes(png)
