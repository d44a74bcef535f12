#!/usr/bin/env python3
"""Writes the seed corpus of the vb_decoder fuzz target: valid VBs (state,
every attribute set, textured, culled, far-away vertices) and one VB per
error code the decoder can report. Run from anywhere; rewrites
tests/fuzz/corpus/vb_decoder/. Layouts follow hw_regs/emdavid.toml."""
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "vb_decoder")
HDR = 0xEDB0 << 16 | 1 << 8
NOP, STATE, TRIS, END = 0, 1, 2, 3
Q, COLOR, FOG, TEX0, TEX1 = 1, 2, 4, 8, 16


def pkt(op, attrs=0, count=0):
    return op << 28 | attrs << 16 | count


def fx(v):
    return int(round(v * 65536)) & 0xFFFFFFFF


def vertex(attrs, x, y, z=0.5, q=1.0, color=0xFF8040C0, fog=1.0, s=0.0, t=0.0):
    w = [fx(x), fx(y), int(z * 0xFFFFFFFF)]
    if attrs & Q:
        w.append(int(q * 0x80000000) & 0xFFFFFFFF)
    if attrs & COLOR:
        w.append(color)
    if attrs & FOG:
        w.append(int(fog * 0xFFFF))
    for unit in (TEX0, TEX1):
        if attrs & unit:
            w += [fx(s * q), fx(t * q)]
    return w


def tri(attrs, pts, **kw):
    words = [pkt(TRIS, attrs, len(pts))]
    for p in pts:
        words += vertex(attrs, *p, **kw)
    return words


def state(pairs):
    words = [pkt(STATE, 0, len(pairs))]
    for o, v in pairs:
        words += [o, v]
    return words


def write(name, words):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(struct.pack("<%dI" % len(words), *words))


def main():
    os.makedirs(OUT, exist_ok=True)
    small = [(4, 4), (60, 4), (4, 60)]
    write("valid_color_triangle", [HDR] + tri(COLOR, small))
    write("valid_all_attrs", [HDR] + tri(Q | COLOR | FOG | TEX0 | TEX1, small, q=0.5, s=2.0, t=-1.0))
    depth_blend = state([(0x104, 0x1 | 1 << 1 | 1 << 4), (0x114, 0x1 | 6 << 4 | 7 << 8), (0x108, 0x1 | 3 << 1),
                         (0x10C, 0x333), (0x110, 0x1 | 4 << 1 | 0x80 << 8), (0x118, 1), (0x120, 0x1B)])
    write("valid_state_then_triangles", [HDR] + depth_blend + tri(COLOR | FOG, small, fog=0.3) + [pkt(END)])
    textured = state([(0x200, 0x1 | 5 << 8 | 1 << 11 | 5 << 12), (0x204, 4 | 4 << 4), (0x208, 0x20000),
                      (0x20C, 5), (0x240, 0x1 | 1 << 1 | 3 << 8 | 1 << 12), (0x244, 0x33), (0x248, 0x30000)])
    write("valid_textured_two_units", [HDR] + textured + tri(Q | COLOR | TEX0 | TEX1, small, q=0.25, s=10.0, t=3.0))
    write("valid_far_vertices", [HDR] + tri(COLOR, [(-32767, -32767), (32767, -100), (40, 32767)]))
    write("valid_cull_and_nops", [HDR, pkt(NOP)] + state([(0x100, 0x3)]) + tri(0, [(4, 4), (4, 60), (60, 4)]) +
          [pkt(NOP), pkt(END), 0xDEADBEEF])
    write("valid_scissor_sliver", [HDR] + state([(0x124, 1), (0x128, 2 | 3 << 16), (0x12C, 40 | 50 << 16)]) +
          tri(COLOR, [(0.3, 0.2), (63.7, 0.9), (63.9, 1.1)]))
    write("bad_magic", [0x12345678] + tri(COLOR, small))
    write("bad_opcode", [HDR, 0x70000000])
    write("bad_attrs", [HDR, pkt(TRIS, 0x40, 3)])
    write("bad_register", [HDR] + state([(0x100, 1), (0x000, 5)]))
    write("misaligned_register", [HDR] + state([(0x102, 1)]))
    write("truncated_state", [HDR, pkt(STATE, 0, 3), 0x100, 0])
    write("truncated_triangles", [HDR] + tri(COLOR, small)[:-2])
    write("bad_vertex_count", [HDR, pkt(TRIS, 0, 4)] + [0] * 12)
    write("texture_out_of_range", [HDR] + state([(0x200, 0x1 | 1 << 12), (0x204, 0xBB), (0x208, 0xFFFFFF00)]) +
          tri(TEX0, small))
    with open(os.path.join(OUT, "odd_length"), "wb") as f:
        f.write(struct.pack("<2I", HDR, pkt(NOP)) + b"\x01\x02")


if __name__ == "__main__":
    main()
