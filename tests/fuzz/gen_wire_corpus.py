#!/usr/bin/env python3
"""Writes the seed corpora of the wire fuzz targets:

  corpus/wire_request/  what a host sends: one valid frame of every request
                        type, a whole session (HELLO, then numbered requests,
                        a retransmission), and one input per rejection
                        (magic, version, flags, reserved byte, length above
                        the maximum, truncated, CRC, unknown type, wrong
                        payload length, a batch that is not whole pairs,
                        garbage before a frame).
  corpus/wire_reply/    what a board sends: the replies to the operations
                        wire_reply_fuzz drives, in order (HELLO seq 1, ...),
                        and variants with error replies, busy, stale and
                        duplicated replies, a corrupted and a cut-off reply.

It encodes docs/WIRE.md on its own, independently of wire/'s generated
encoder, so the corpus also checks that the page is enough to speak the
protocol. Run from anywhere; rewrites both directories."""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
MAGIC, VERSION = 0xDA5E, 2
REPLY, ERROR, RETRANSMIT = 1, 2, 4
T = dict(HELLO=1, READ32=2, WRITE32=3, WRITE_BATCH=4, BURST_WRITE=5, BURST_READ=6, WAIT_IRQ=7, RESET=8,
         FLASH_INFO=9, FLASH_ERASE=10, FLASH_WRITE=11, FLASH_READ=12, FLASH_ACTIVATE=13, WAIT_IDLE=14,
         SUBMIT_VB=15, READ_MULTI=16)
IDLE, DEVICE_ERROR, TIMEOUT = 0, 1, 2
BUS_ERROR, BUSY, BAD_CRC = 9, 8, 1


def frame(type_, seq, payload=b"", flags=0, version=VERSION, reserved=0, length=None):
    head = struct.pack("<HBBBBHI", MAGIC, version, type_, flags, reserved,
                       len(payload) if length is None else length, seq)
    body = head + payload
    return body + struct.pack("<I", zlib.crc32(body))


def u32(*v):
    return struct.pack("<" + "I" * len(v), *v)


def error(type_, seq, code, addr=0, detail=0, text=b""):
    return frame(type_, seq, struct.pack("<HHII", code, 0, addr, detail) + text, REPLY | ERROR)


def hello_reply(seq=1):
    p = struct.pack("<BBHIIII", VERSION, 0, 0, 0xB0A20000, 64 << 20, 16384, 1 << 20)
    return frame(T["HELLO"], seq, p + b"EMU-0001".ljust(32, b"\0") + b"gen_wire_corpus".ljust(32, b"\0"), REPLY)


def requests():
    hello = frame(T["HELLO"], 1, struct.pack("<BBHI", VERSION, VERSION, 0, 16384))
    valid = {
        "hello": hello,
        "read32": frame(T["READ32"], 2, u32(0xF00F0000)),
        "write32": frame(T["WRITE32"], 2, u32(0x100, 5)),
        "write_batch": frame(T["WRITE_BATCH"], 2, u32(0xF0000010, 1, 0xF0000014, 2, 0x200, 3)),
        "burst_write": frame(T["BURST_WRITE"], 2, u32(0x1000) + bytes(range(256)) * 4),
        "burst_read": frame(T["BURST_READ"], 2, u32(0x1000, 1024)),
        "wait_irq": frame(T["WAIT_IRQ"], 2, u32(1000)),
        "reset": frame(T["RESET"], 2),
        "flash_info": frame(T["FLASH_INFO"], 2),
        "flash_erase": frame(T["FLASH_ERASE"], 2, u32(4096, 8192)),
        "flash_write": frame(T["FLASH_WRITE"], 2, u32(4096) + b"\x12\x34" * 64),
        "flash_read": frame(T["FLASH_READ"], 2, u32(4096, 128)),
        "flash_activate": frame(T["FLASH_ACTIVATE"], 2, u32(1, 128, 0xCAFEF00D)),
        # COMMAND = CLEAR_COLOR, then wait for CMD_DONE (bit 2), acknowledge the done bits.
        "wait_idle": frame(T["WAIT_IDLE"], 2, u32(4, 7, 2000000, 0xF00F0000 + 0x40, 1)),
        "submit_vb": frame(T["SUBMIT_VB"], 2, u32(0x3FF000, 1, 7, 2000000) + struct.pack("<BBH", 1, 0, 0)
                           + u32(0xE0DA0001, 0x10000000, 0, 0)),
        "read_multi": frame(T["READ_MULTI"], 2, u32(0xF0000100, 0xF0000104, 0xF0000108)),
    }
    out = {f"valid_{k}": (hello + v if k != "hello" else v) for k, v in valid.items()}
    out["session_with_retransmission"] = (hello + frame(T["WRITE_BATCH"], 2, u32(0x100, 1))
                                          + frame(T["WRITE_BATCH"], 2, u32(0x100, 1), RETRANSMIT)
                                          + frame(T["READ32"], 3, u32(0x100)) + frame(T["READ32"], 9, u32(0x100)))
    out["request_before_hello"] = frame(T["READ32"], 5, u32(0))
    bad = bytearray(valid["read32"])
    bad[0] ^= 1
    out["bad_magic"] = hello + bytes(bad)
    out["bad_version"] = hello + frame(T["READ32"], 2, u32(0), version=VERSION + 1)
    out["unknown_flags"] = hello + frame(T["READ32"], 2, u32(0), flags=0x40)
    out["reserved_byte"] = hello + frame(T["READ32"], 2, u32(0), reserved=1)
    out["length_above_maximum"] = hello + frame(T["BURST_WRITE"], 2, u32(0) + bytes(16381))
    out["truncated"] = hello + valid["burst_write"][:100]
    crc = bytearray(valid["read32"])
    crc[13] ^= 0x80
    out["bad_crc"] = hello + bytes(crc) + valid["read32"]
    out["unknown_type"] = hello + frame(99, 2, u32(0))
    out["wrong_payload_length"] = hello + frame(T["READ32"], 2, u32(0, 0))
    out["batch_not_whole_pairs"] = hello + frame(T["WRITE_BATCH"], 2, u32(0x100, 1) + b"\0\0\0\0")
    out["garbage_before_frame"] = b"\x5e\x00\xda\x5e\xda\xff" + hello
    out["old_version_hello"] = frame(T["HELLO"], 1, struct.pack("<BBHI", 1, 1, 0, 16384), version=1)
    out["submit_vb_not_whole_words"] = hello + frame(T["SUBMIT_VB"], 2, u32(0, 0, 0, 0) + b"\0\0\0\0" + b"\1\2\3")
    out["read_multi_not_whole_addrs"] = hello + frame(T["READ_MULTI"], 2, u32(0xF0000100) + b"\0\0")
    out["wait_idle_not_whole_pairs"] = hello + frame(T["WAIT_IDLE"], 2, u32(4, 7, 1000) + b"\0\0\0\0")
    return out


def replies():
    # The order wire_reply_fuzz drives: open, read32, write32+flush, burst_read 20000
    # (16384 + 3616), burst_write 20000 (16380 + 3620), wait_irq, flash_info,
    # flash_read 100, flash_write 100, flash_activate, reset, write32 + wait_idle, submit_vb, read_multi of 3.
    slot = struct.pack("<IIBBHIII", 0x10000, 0x70000, 1, 1, 0, 100, zlib.crc32(bytes(100)), 3)
    seq = [hello_reply(1),
           frame(T["READ32"], 2, u32(0xB0A20000), REPLY),
           frame(T["WRITE_BATCH"], 3, u32(1), REPLY),
           frame(T["BURST_READ"], 4, bytes(16384), REPLY),
           frame(T["BURST_READ"], 5, bytes(3616), REPLY),
           frame(T["BURST_WRITE"], 6, b"", REPLY),
           frame(T["BURST_WRITE"], 7, b"", REPLY),
           frame(T["WAIT_IRQ"], 8, struct.pack("<BBHI", 1, 0, 0, 0), REPLY),
           frame(T["FLASH_INFO"], 9, u32(1 << 20, 4096, 1) + slot + slot, REPLY),
           frame(T["FLASH_READ"], 10, bytes(100), REPLY),
           frame(T["FLASH_WRITE"], 11, u32(zlib.crc32(bytes(100))), REPLY),
           frame(T["FLASH_ACTIVATE"], 12, u32(4), REPLY),
           frame(T["RESET"], 13, b"", REPLY),
           frame(T["WAIT_IDLE"], 14, u32(IDLE, 0, 4, 0, 3), REPLY),
           frame(T["SUBMIT_VB"], 15, u32(IDLE, 0, 1, 0, 2) + struct.pack("<BBH", 1, 0, 0), REPLY),
           frame(T["READ_MULTI"], 16, u32(7, 0, 9), REPLY)]
    out = {"session_all_ok": b"".join(seq)}
    out["hello_only"] = seq[0]
    out["busy"] = error(T["HELLO"], 0, BUSY, text=b"board busy: serving another client since 06:00:00")
    out["bus_error_on_read"] = seq[0] + error(T["READ32"], 2, BUS_ERROR, 0xF00F0000, 1, b"unmapped")
    out["bad_crc_then_ok"] = seq[0] + error(T["READ32"], 2, BAD_CRC) + seq[1]
    out["stale_and_duplicated"] = seq[0] + seq[0] + seq[1] + seq[1] + b"".join(seq[2:])
    cut = bytearray(seq[1])
    cut[14] ^= 4
    out["corrupted_reply"] = seq[0] + bytes(cut) + seq[1]
    out["cut_off_reply"] = seq[0] + seq[3][:5000]
    out["wrong_type_for_seq"] = seq[0] + frame(T["WRITE32"], 2, b"", REPLY) + seq[1]
    out["short_burst_read"] = b"".join(seq[:3]) + frame(T["BURST_READ"], 4, bytes(10), REPLY)
    out["old_version_hello"] = frame(T["HELLO"], 1, hello_reply(1)[12:-4], REPLY, version=VERSION + 1)
    out["wait_idle_device_error"] = b"".join(seq[:13]) + frame(T["WAIT_IDLE"], 14, u32(DEVICE_ERROR, 0x80000009, 8, 0x40, 3), REPLY)
    out["wait_idle_bad_outcome"] = b"".join(seq[:13]) + frame(T["WAIT_IDLE"], 14, u32(7, 0, 0, 0, 0), REPLY)
    out["submit_vb_bus_error"] = b"".join(seq[:14]) + error(T["SUBMIT_VB"], 15, BUS_ERROR, 0x3FF000, 3, b"out_of_range")
    out["submit_vb_timeout_not_rung"] = b"".join(seq[:14]) + frame(T["SUBMIT_VB"], 15, u32(TIMEOUT, 1, 0, 0, 1000) + struct.pack("<BBH", 0, 0, 0), REPLY)
    out["read_multi_short"] = b"".join(seq[:15]) + frame(T["READ_MULTI"], 16, u32(7), REPLY)
    out["read_multi_bus_error"] = b"".join(seq[:15]) + error(T["READ_MULTI"], 16, BUS_ERROR, 0xF0000104, 1, b"read_multi[1] of 3")
    out["submit_vb_idle_not_rung"] = b"".join(seq[:14]) + frame(T["SUBMIT_VB"], 15, u32(IDLE, 0, 1, 0, 0) + struct.pack("<BBH", 0, 0, 0), REPLY)
    return out


def write(name, entries):
    d = os.path.join(HERE, "corpus", name)
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(d):
        os.remove(os.path.join(d, f))
    for k, v in sorted(entries.items()):
        with open(os.path.join(d, k), "wb") as fh:
            fh.write(v)


write("wire_request", requests())
write("wire_reply", replies())
