#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the C3D fuzz seeds (tests/fuzz/corpus/c3d/): small generated takes in each
processor format and storage, with a gap and an analog channel. Rerun after changing them:
    python3 tools/fuzz/make_c3d_seeds.py tests/fuzz/corpus/c3d
"""
import math
import struct
import sys
from pathlib import Path

BLOCK = 512


def packer(proc):
    end = '>' if proc == 86 else '<'

    def i16(v):
        return struct.pack(end + 'h', v)

    def f32(v):
        if proc == 85:  # DEC: IEEE bits of 4v, 16-bit words swapped
            b = struct.pack('<f', v * 4.0)
            return b[2:4] + b[0:2]
        return struct.pack(end + 'f', v)
    return i16, f32


def pad(b):
    return b + b'\0' * (-len(b) % BLOCK)


def params(proc, labels, scale, rate, data_block):
    i16, f32 = packer(proc)
    width = max(len(x) for x in labels)
    recs = [(b'POINT', -1, b'\0')]

    def param(name, body):
        recs.append((name, 1, body + b'\0'))
    param(b'USED', b'\x02\x00' + i16(len(labels)))
    param(b'SCALE', b'\x04\x00' + f32(scale))
    param(b'RATE', b'\x04\x00' + f32(rate))
    param(b'DATA_START', b'\x02\x00' + i16(data_block))
    param(b'UNITS', b'\xff\x01\x02mm')
    param(b'LABELS', b'\xff\x02' + bytes([width, len(labels)]) + b''.join(x.ljust(width).encode() for x in labels))
    out = bytes([1, 0x50, 1, proc])
    for k, (name, group, body) in enumerate(recs):
        out += bytes([len(name), group & 0xff]) + name + i16(0 if k == len(recs) - 1 else 2 + len(body)) + body
    return pad(out + b'\0\0')


def take(proc, floats, frames=4, analog=0, gap=None):
    i16, f32 = packer(proc)
    labels = ['vsk:LELB', 'vsk:RELB', 'vsk:LWRA']
    scale = 0.25
    hs = -scale if floats else scale
    h = bytes([2, 0x50]) + i16(len(labels)) + i16(analog) + i16(1) + i16(frames) + i16(0) + f32(hs) + i16(3) + \
        i16(analog) + f32(80.0)
    data = b''
    for f in range(frames):
        for p in range(len(labels)):
            missing = gap == (f, p)
            xyz = [0.0, 0.0, 0.0] if missing else [100.0 * p + f, 50.0 * math.sin(f), 1200.0 + p]
            if floats:
                data += b''.join(f32(v) for v in xyz) + f32(-1.0 if missing else 0.0)
            else:
                data += b''.join(i16(round(v / scale)) for v in xyz) + i16(-1 if missing else 0)
        for a in range(analog):
            data += f32(float(a)) if floats else i16(a)
    return pad(h) + params(proc, labels, hs, 80.0, 3) + pad(data)


def main():
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    seeds = {
        'intel_int.c3d': take(84, False, gap=(1, 0)),
        'intel_float_analog.c3d': take(84, True, analog=3),
        'dec_float.c3d': take(85, True),
        'mips_int_gap.c3d': take(86, False, gap=(3, 2)),
        'one_frame.c3d': take(84, True, frames=1),
    }
    for name, data in seeds.items():
        (out / name).write_bytes(data)


if __name__ == '__main__':
    main()
