#!/usr/bin/env python3
"""Writes the image_read target's hand-made seeds (fuzz/seeds/image_read/): small PNGs of every
colour type and bit depth libpng reads (palette with tRNS, grey below 8 bits, 16-bit, Adam7
interlacing, gAMA/sRGB/iCCP-free and with) and binary PNMs (P5, P6; maxval 255, 65535 and
others; comments). The files are committed; this is how they were made (standard library only):
    python3 fuzz/make_image_seeds.py fuzz/seeds/image_read
"""
import os
import struct
import sys
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def png(width, height, bit_depth, colour_type, rows, extra=b"", interlace=0):
    header = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace)
    raw = b"".join(b"\x00" + row for row in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main(directory):
    os.makedirs(directory, exist_ok=True)
    files = {
        "grey8.png": png(3, 2, 8, 0, [bytes([0, 128, 255]), bytes([1, 2, 3])]),
        "grey1.png": png(9, 2, 1, 0, [bytes([0b10101010, 0b10000000])] * 2),
        "grey4_gama.png": png(2, 2, 4, 0, [bytes([0x0F])] * 2, chunk(b"gAMA", struct.pack(">I", 100000))),
        "grey_alpha8.png": png(2, 1, 8, 4, [bytes([10, 255, 20, 0])]),
        "rgb8.png": png(2, 2, 8, 2, [bytes([255, 0, 0, 0, 255, 0]), bytes([0, 0, 255, 9, 9, 9])]),
        "rgb16.png": png(1, 2, 16, 2, [bytes([0xFF, 0xFF, 0, 0, 0x80, 0x01])] * 2),
        "rgba16.png": png(1, 1, 16, 6, [bytes([1, 2, 3, 4, 5, 6, 7, 8])]),
        "rgba8_srgb.png": png(2, 1, 8, 6, [bytes([1, 2, 3, 4, 5, 6, 7, 8])], chunk(b"sRGB", b"\x00")),
        "palette_trns.png": png(4, 1, 2, 3, [bytes([0b00011011])],
                                chunk(b"PLTE", bytes([0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255])) +
                                chunk(b"tRNS", bytes([0, 128]))),
        "grey_trns.png": png(2, 1, 8, 0, [bytes([5, 6])], chunk(b"tRNS", struct.pack(">H", 5))),
        "interlaced.png": png(5, 5, 8, 2, [bytes(range(15))] * 5, interlace=1),
        "p5.pgm": b"P5\n3 2\n255\n" + bytes([0, 128, 255, 1, 2, 3]),
        "p5_comment.pgm": b"P5\n# a comment\n2 1 # another\n15\n" + bytes([0, 15]),
        "p6.ppm": b"P6\n2 1\n255\n" + bytes([255, 0, 0, 0, 255, 0]),
        "p6_16.ppm": b"P6 1 1 65535\n" + bytes([0xFF, 0xFF, 0x80, 0x00, 0x00, 0x01]),
        "p6_1000.ppm": b"P6\n1 1\n1000\n" + bytes([0x03, 0xE8, 0x01, 0xF4, 0x00, 0x00]),
    }
    for name, data in files.items():
        with open(os.path.join(directory, name), "wb") as out:
            out.write(data)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "fuzz/seeds/image_read")
