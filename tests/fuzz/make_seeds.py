#!/usr/bin/env python3
"""Converts color tables into the fuzz targets' compact input (fuzz_common.hpp):
the 2 MiB table run-length encoded as (label, run - 1 as u16 LE) groups.

    make_seeds.py col   MAP.col   OUT    # fuzz_col input: u8 0 (default names) + table
    make_seeds.py cpmap MAP.cpmap OUT    # fuzz_cpmap input: header and records + table

The committed seeds in corpus/ were made this way from `chromaplan learn worlds/default.json`.
"""
import struct
import sys


def rle(table):
    out = bytearray()
    i = 0
    while i < len(table):
        j = i
        while j < len(table) and j - i < 65536 and table[j] == table[i]:
            j += 1
        out += struct.pack("<BH", table[i], j - i - 1)
        i = j
    return bytes(out)


def main():
    kind, src, dst = sys.argv[1:4]
    data = open(src, "rb").read()
    if kind == "col":
        out = b"\x00" + rle(data)
    elif kind == "cpmap":
        offset, size = struct.unpack_from("<II", data, 32)
        out = data[:offset] + rle(data[offset:offset + size])
    else:
        sys.exit("kind must be col or cpmap")
    open(dst, "wb").write(out)


if __name__ == "__main__":
    main()
