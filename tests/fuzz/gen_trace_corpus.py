#!/usr/bin/env python3
"""Writes the seed corpus of the trace_reader fuzz target: small valid traces
(every record type, EGL and GL calls, several chunks, a Stats chunk) and one
trace per error the reader reports (bad magic, version, header CRC, truncated
chunk, chunk CRC, huge length, unknown record, unknown call name, call id
outside the table, records before the name table, memory with no call).

It encodes the format from docs/TRACE.md on its own, independently of
sve_trace's writer, so the corpus also checks that the specification is
enough to write a trace. Only the names a trace uses are in its CallNames
chunk (the reader maps names, not numbers). Run from anywhere; rewrites
tests/fuzz/corpus/trace_reader/."""
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "trace_reader")
CALL_NAMES, RECORDS, STATS = 1, 2, 3
R_CALL, R_MEMORY, R_OUTPUT, R_SURFACE, R_FRAME = 1, 2, 3, 4, 5


def varint(v):
    out = bytearray()
    while v >= 0x80:
        out.append(v & 0x7F | 0x80)
        v >>= 7
    out.append(v)
    return bytes(out)


def zigzag(v):
    return varint((v << 1) ^ (v >> 63))  # Python's >> keeps the sign: -1 -> 1, 1 -> 2


def f32(v):
    return struct.pack("<f", v)


def header(producer=b"gen_trace_corpus.py", version=1, order=1, magic=b"SVETRACE"):
    h = magic + struct.pack("<HBBH", version, 8, order, len(producer)) + producer
    return h + struct.pack("<I", zlib.crc32(h))


def chunk(ctype, payload, crc=None):
    head = struct.pack("<II", ctype, len(payload))
    return head + payload + struct.pack("<I", zlib.crc32(head + payload) if crc is None else crc)


NAMES = ["glClear", "glClearColor", "glDrawArrays", "glLoadMatrixf", "glGenTextures", "glGetString",
         "eglGetDisplay", "eglChooseConfig", "eglCreateWindowSurface", "eglSwapBuffers", "eglGetProcAddress"]
ID = {n: i for i, n in enumerate(NAMES)}


def names_chunk(names=NAMES):
    return chunk(CALL_NAMES, varint(len(names)) + b"".join(varint(len(n)) + n.encode() for n in names))


def call(name, args=b"", ret=b"", thread=0):
    return bytes([R_CALL]) + varint(ID[name]) + varint(thread) + args + ret


def memory(rtype, address, data):
    return bytes([rtype]) + varint(address) + varint(len(data)) + data


def attrib_list(values):
    return varint(len(values) + 1) + b"".join(zigzag(v) for v in values)


def string(s):
    return varint(len(s) + 1) + s


EGL_NONE, EGL_RED_SIZE = 0x3038, 0x3024
DPY, CFG, SURF = 0x55550000, 0x1, 0x55551000


def frame0():
    """One frame: EGL setup, a cleared and drawn frame, a swap."""
    setup = (call("eglGetDisplay", varint(0), varint(DPY))
             + call("eglChooseConfig", varint(DPY) + attrib_list([EGL_RED_SIZE, 8, EGL_NONE]) + varint(0x7000)
                    + zigzag(1) + varint(0x7010), varint(1))
             + memory(R_OUTPUT, 0x7000, struct.pack("<Q", CFG)) + memory(R_OUTPUT, 0x7010, struct.pack("<i", 1))
             + call("eglCreateWindowSurface", varint(DPY) + varint(CFG) + varint(0) + varint(0), varint(SURF))
             + bytes([R_SURFACE]) + varint(SURF) + varint(64) + varint(32) + varint(2) + zigzag(EGL_RED_SIZE) + zigzag(8)
             + call("eglGetProcAddress", string(b"glDrawTexiOES"), varint(0x7F0012345678)))
    draw = (call("glClearColor", f32(0.25) + f32(0.5) + f32(0.75) + f32(1.0))
            + call("glClear", varint(0x4100))
            + memory(R_MEMORY, 0x8000, struct.pack("<16f", *[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
            + call("glLoadMatrixf", varint(0x8000))
            + call("glGenTextures", zigzag(2) + varint(0x9000), thread=1)
            + memory(R_OUTPUT, 0x9000, struct.pack("<II", 1, 2))
            + call("glGetString", varint(0x1F00), string(b"Mesa"))
            + call("glDrawArrays", varint(4) + zigzag(0) + zigzag(3)))
    swap = call("eglSwapBuffers", varint(DPY) + varint(SURF), varint(1)) + bytes([R_FRAME]) + varint(0)
    return setup, draw, swap


def stats_chunk(counts):
    return chunk(STATS, varint(len(counts)) + b"".join(varint(ID[n]) + varint(c) for n, c in counts))


def main():
    os.makedirs(OUT, exist_ok=True)
    for f in os.listdir(OUT):
        os.remove(os.path.join(OUT, f))
    setup, draw, swap = frame0()
    one_chunk = header() + names_chunk() + chunk(RECORDS, setup + draw + swap)
    counts = [("eglGetDisplay", 1), ("eglChooseConfig", 1), ("eglCreateWindowSurface", 1), ("eglGetProcAddress", 1),
              ("glClearColor", 1), ("glClear", 1), ("glLoadMatrixf", 1), ("glGenTextures", 1), ("glGetString", 1),
              ("glDrawArrays", 1), ("eglSwapBuffers", 1)]
    cases = {
        "valid_one_frame": one_chunk + stats_chunk(counts),
        "valid_three_chunks_no_stats": header() + names_chunk() + chunk(RECORDS, setup) + chunk(RECORDS, draw)
        + chunk(RECORDS, swap),
        "valid_unknown_chunk_skipped": header() + names_chunk() + chunk(99, b"future") + chunk(RECORDS, draw),
        "valid_header_only": header(),
        "bad_magic": header(magic=b"SVETRACX") + names_chunk(),
        "bad_version": header(version=9) + names_chunk(),
        "bad_byte_order": header(order=2) + names_chunk(),
        "bad_header_crc": header()[:-1] + b"\0" + names_chunk(),
        "truncated_chunk": one_chunk[:-10],
        "bad_chunk_crc": header() + names_chunk() + chunk(RECORDS, draw, crc=0x12345678),
        "huge_chunk_length": header() + names_chunk() + struct.pack("<II", RECORDS, 0xFFFFFF00) + draw,
        "unknown_record": header() + names_chunk() + chunk(RECORDS, draw + b"\x63"),
        "unknown_call_name": header() + names_chunk(NAMES + ["glBegin"]) + chunk(RECORDS, draw),
        "call_id_outside_table": header() + names_chunk() + chunk(RECORDS, bytes([R_CALL]) + varint(500) + varint(0)),
        "records_before_names": header() + chunk(RECORDS, draw),
        "memory_without_call": header() + names_chunk() + chunk(RECORDS, memory(R_MEMORY, 0x10, b"abc")),
        "output_without_call": header() + names_chunk() + chunk(RECORDS, memory(R_OUTPUT, 0x10, b"abc")),
        "overlong_varint": header() + names_chunk() + chunk(RECORDS, bytes([R_CALL]) + b"\xff" * 11),
        "string_past_end": header() + names_chunk() + chunk(RECORDS, call("glGetString", varint(0x1F00), varint(1000))),
    }
    for name, data in cases.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
