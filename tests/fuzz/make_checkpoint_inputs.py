#!/usr/bin/env python3
"""Regenerates the checkpoint fuzz corpus and its crafted regressions after the checkpoint format or the
training options change (the fingerprint is part of the file, so old inputs stop at it).

  python3 tests/fuzz/make_checkpoint_inputs.py build/demos/ompl_dqn

writes tests/fuzz/corpus/checkpoint/tiny.ckpt (a real `train` checkpoint with the options of
fuzz_checkpoint.cpp) and tests/fuzz/regressions/checkpoint/*.ckpt: the same file with one field set to a
hostile value and a valid length and CRC-32, so that the reader's field checks are what refuses it.
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OPTIONS = ["--map-set", "paper", "--episodes", "3", "--hidden", "8", "--buffer", "64", "--batch", "8", "--warmup", "8",
           "--radius", "1", "--eval-every", "0", "--size", "5", "--max-obstacles", "3"]


class Layout:
    """Offsets of the fields of a checkpoint (Checkpoint.cpp's saveCheckpoint order)."""

    def __init__(self, b):
        self.b = b
        p = 20
        n = self.u32(p)
        p += 4 + n
        self.episode = p
        self.steps = p + 4
        p += 4 + 8 * 3
        shapes = []
        for _ in range(2):  # online, target
            layers = self.u32(p)
            p += 4
            shapes = []
            for _ in range(layers):
                rows, cols = self.u32(p), self.u32(p + 4)
                shapes.append((rows, cols))
                p += 8 + 4 * (rows * cols + rows)
        p += 2 * sum(4 * (r * c + r) for r, c in shapes)  # Adam's two moments
        n = self.u32(p)
        p += 4 + n  # the engine's text
        _, dim, size = struct.unpack_from("<QiQ", b, p)
        self.store_size = p + 12
        p += 28 + 4 * size * dim * 2 + 4 * size * 2
        self.actions = p
        p += 3 * size  # actions, codes, optimal-move labels
        self.regrets = p
        p += 4 * 8 * size  # the labels' regrets, 8 floats each
        self.log_rows = p

    def u32(self, p):
        return struct.unpack_from("<I", self.b, p)[0]


def reframed(b):
    b = bytearray(b)
    struct.pack_into("<Q", b, 12, len(b))
    struct.pack_into("<I", b, len(b) - 4, zlib.crc32(bytes(b[:-4])) & 0xFFFFFFFF)
    return bytes(b)


def patched(b, offset, fmt, value):
    b = bytearray(b)
    struct.pack_into(fmt, b, offset, value)
    return reframed(b)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_checkpoint_inputs.py OMPL_DQN_BINARY")
    with tempfile.TemporaryDirectory() as tmp:
        model = os.path.join(tmp, "c.model")
        subprocess.run([sys.argv[1], "train", *OPTIONS, "--output", model], check=True,
                       stdout=subprocess.DEVNULL)
        with open(model + ".ckpt", "rb") as f:
            tiny = f.read()
    at = Layout(tiny)
    out = {
        "action_0xff.ckpt": patched(tiny, at.actions, "<B", 0xFF),
        "action_8.ckpt": patched(tiny, at.actions + 1, "<B", 8),
        "buffer_size_huge.ckpt": patched(tiny, at.store_size, "<Q", 1 << 40),
        "episode_negative.ckpt": patched(tiny, at.episode, "<i", -5),
        "log_rows_huge.ckpt": patched(tiny, at.log_rows, "<I", 0xFFFFFFFF),
        "regret_negative.ckpt": patched(tiny, at.regrets, "<f", -1.0),
        "steps_huge.ckpt": patched(tiny, at.steps, "<q", 1 << 62),
    }
    with open(os.path.join(HERE, "corpus", "checkpoint", "tiny.ckpt"), "wb") as f:
        f.write(tiny)
    for name, data in out.items():
        with open(os.path.join(HERE, "regressions", "checkpoint", name), "wb") as f:
            f.write(data)
    print("wrote tiny.ckpt (%d bytes) and %d regressions" % (len(tiny), len(out)))


if __name__ == "__main__":
    main()
