#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets from the project's test data (README "Fuzzing").

    tests/fuzz/make_corpus.py OUT    ->  OUT/font/*  OUT/shaping/*  OUT/svg/*

font/: small subsets (hb-subset, a few glyphs each) of the fonts the tests use, one of each
kind the loader meets: TrueType glyf with composites, CFF, CID-keyed CFF from a collection,
a variable font (gvar), Arabic (GSUB/GPOS), and a two-face .ttc packed here from two subsets.
Subsets keep each input a few KB, so libFuzzer mutates tables rather than copying 700 KB.
shaping/: the strings of the shaping, layout and text-system tests, valid and invalid UTF-8,
each behind the options byte fuzz_shaping reads first.
svg/: the SVG files of the vector-art tests (tests/svg), the malformed one included.
Deterministic: the same fonts give the same files.
"""
import os
import shutil
import struct
import subprocess
import sys

FONTS = "/usr/share/fonts"
SUBSETS = [  # (output name, font file, face index, text kept)
    ("dejavu-sans.ttf", "truetype/dejavu/DejaVuSans.ttf", 0, "AgOffice \u00e9\u00c5\u0151 fi"),
    ("liberation-serif.ttf", "truetype/liberation/LiberationSerif-Regular.ttf", 0, "Hamburg &%"),
    ("source-sans3.otf", "opentype/sourcesans3/SourceSans3-Regular.otf", 0, "AgOffice \u00e9 fi"),
    ("inter-variable.ttf", "truetype/inter-vf/Inter.var.ttf", 0, "Ag\u00e9W"),
    ("noto-arabic.ttf", "truetype/noto/NotoSansArabic-Regular.ttf", 0, "\u0645\u0631\u062d\u0628\u0627 \u0628\u0650\u0633\u0652"),
    ("noto-cjk-face0.otf", "opentype/noto/NotoSansCJK-Regular.ttc", 0, "\u65e5\u672c\u8a9e\u306e\u30c6A"),
]
TTC_FROM = ["dejavu-sans.ttf", "liberation-serif.ttf"]

# Strings of tests/test_shaping.cpp, test_text_system.cpp and the README, and invalid UTF-8.
STRINGS = [
    b"Hello, world!\nAVAWAY office",
    b"Score: 42",
    "مرحبا بالعالم".encode(),
    "नमस्ते दुनिया".encode(),
    "日本語のテキスト".encode(),
    "abc שלום def".encode(),
    "Label 7 漢字 \u2588\u2588\u2588".encode(),
    "e\u0301 \u00e9 ffi fl (a [b] c) \u200f\u202b x \u202c".encode(),
    b"h\xC3\xA9llo \xE6\x97\xA5\xF0\x9F\x98\x80",
    b"ab\xFF" b"cd\n\xC3",
    b"\xC0\xAF x\xED\xA0\x80 \xF4\x90\x80\x80",
    b"a\xFF" b"b\t\tc   \n\n",
]


def subset(out_dir, name, font, face, text):
    path = os.path.join(out_dir, name)
    subprocess.run(["hb-subset", f"--font-file={os.path.join(FONTS, font)}", f"--face-index={face}",
                    f"--text={text}", f"--output-file={path}"], check=True)
    return path


def pack_ttc(paths, out):
    """A TrueType collection (OpenType spec, "Font Collections"): the header, then each font's
    table directory with offsets from the start of the file, then the tables (4-byte aligned)."""
    fonts = []
    for p in paths:
        data = open(p, "rb").read()
        num = struct.unpack(">H", data[4:6])[0]
        records = [struct.unpack(">4sIII", data[12 + 16 * i:28 + 16 * i]) for i in range(num)]
        fonts.append((data[:4], records, data))
    header = 12 + 4 * len(fonts)
    dirs = [12 + 16 * len(f[1]) for f in fonts]
    offset = header + sum(dirs)
    font_offsets, body, tables = [], b"", b""
    cursor = header
    for version, records, data in fonts:
        font_offsets.append(cursor)
        cursor += 12 + 16 * len(records)
        num = len(records)
        directory = version + struct.pack(">HHHH", num, 0, 0, 0)
        for tag, checksum, table_offset, length in records:
            directory += struct.pack(">4sIII", tag, checksum, offset + len(tables), length)
            tables += data[table_offset:table_offset + length]
            tables += b"\0" * (-len(tables) % 4)
        body += directory
    head = b"ttcf" + struct.pack(">HHI", 1, 0, len(fonts)) + b"".join(struct.pack(">I", o) for o in font_offsets)
    open(out, "wb").write(head + body + tables)


def main():
    out = sys.argv[1]
    font_dir, shaping_dir = os.path.join(out, "font"), os.path.join(out, "shaping")
    os.makedirs(font_dir, exist_ok=True)
    os.makedirs(shaping_dir, exist_ok=True)
    svg_dir = os.path.join(out, "svg")
    os.makedirs(svg_dir, exist_ok=True)
    tests_svg = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "svg")
    for name in sorted(os.listdir(tests_svg)):
        shutil.copy(os.path.join(tests_svg, name), svg_dir)
    for name, font, face, text in SUBSETS:
        subset(font_dir, name, font, face, text)
    pack_ttc([os.path.join(font_dir, n) for n in TTC_FROM], os.path.join(font_dir, "two-faces.ttc"))
    for i, s in enumerate(STRINGS):
        # Options byte: alternate alignments, and every other string wrapped at 4 em.
        options = (i % 3) | ((8 if i % 2 else 0) << 2)
        open(os.path.join(shaping_dir, f"text-{i:02d}"), "wb").write(bytes([options]) + s)


if __name__ == "__main__":
    main()
