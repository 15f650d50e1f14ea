#!/usr/bin/env python3
"""Writes the fuzz corpus of the handler-tool protocol decoder (firmware/protocol/corpus/seed_<n>).

The frames are built here from docs/protocol/handler-tool.md alone (0x00, COBS, 0x00; CRC-16/CCITT-FALSE), so the seeds
are also an independent check of the C++ encoder: the unit tests decode them. Deterministic; the output is
committed, this script is its provenance.
"""
import os
import random
import sys


def crc16(data):
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def cobs(body):
    out, block = bytearray(), bytearray()
    for byte in body:
        if byte == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(byte)
    out += bytes([len(block) + 1]) + block
    return b"\x00" + bytes(out) + b"\x00"


def frame(kind, seq, payload):
    body = bytes([kind, seq, len(payload)]) + bytes(payload)
    crc = crc16(body)
    return cobs(body + bytes([crc >> 8, crc & 0xFF]))


random.seed(11)
folder = sys.argv[1] if len(sys.argv) > 1 else "firmware/protocol/corpus"
os.makedirs(folder, exist_ok=True)
seeds = [
    frame(0x01, 1, [1]),                                  # hello
    frame(0x81, 0, [1, 1, 0, 0, 0x07, 0x00]),             # hello_reply
    frame(0x02, 2, [1]),                                  # start, two-finger gripper
    frame(0x03, 3, []),                                   # reset
    frame(0x04, 4, [0, 0]),                               # save_result success
    frame(0x04, 5, [1, 3]),                               # save_result error: tool moving
    frame(0x06, 6, [0xE8, 0x03, 0xF4, 0x01, 0xFA, 0x00, 0xE8, 0x03, 0xE8, 0x03]),  # configure
    frame(0x82, 0, [1, 1, 0]),                            # state_report
    frame(0x7D, 0, []) + frame(0x7E, 0, [4]),             # heartbeat, ack
    frame(0x7F, 0, [9, 3]),                               # nak
    b"\x55\xAA" + frame(0x83, 7, []),                     # noise, then save_request
    bytes(range(1, 60)) + b"\x00" + frame(0x84, 8, []),   # an overlong run, then cancel_request
    frame(0x07, 9, [4, 1])[:-3] + frame(0x08, 10, []),    # a cut frame, then get_state
    b"\x00\x00\x00" + frame(0x05, 11, [0, 0]),            # empty frames
]
for _ in range(10):
    seeds.append(b"".join(frame(random.randrange(256), random.randrange(256),
                                [random.randrange(256) for _ in range(random.randrange(25))]) for _ in range(3)))
for n, data in enumerate(seeds):
    with open(os.path.join(folder, f"seed_{n}"), "wb") as out:
        out.write(data)
print(f"{len(seeds)} seeds in {folder}")
