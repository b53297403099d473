"""An independent implementation of shepherd-stats' bootstrap (no Rust, no rand): SplitMix64
key expansion, ChaCha8 (RFC 8439's quarter round, 8 rounds, 64-bit block counter, nonce 0),
Lemire's multiply-shift index with rejection, means summed left to right, numpy's linear
quantile. Prints the values pinned in src/rng.rs and src/bootstrap.rs.

    python3 -m venv /tmp/venv-stats && /tmp/venv-stats/bin/pip install numpy
    /tmp/venv-stats/bin/python crates/shepherd-stats/reference/bootstrap_ref.py
"""
import struct

import numpy as np

M64 = (1 << 64) - 1
M32 = (1 << 32) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & M64
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return state, z ^ (z >> 31)


def rotl(x, n):
    return ((x << n) | (x >> (32 - n))) & M32


def quarter(s, a, b, c, d):
    s[a] = (s[a] + s[b]) & M32; s[d] = rotl(s[d] ^ s[a], 16)
    s[c] = (s[c] + s[d]) & M32; s[b] = rotl(s[b] ^ s[c], 12)
    s[a] = (s[a] + s[b]) & M32; s[d] = rotl(s[d] ^ s[a], 8)
    s[c] = (s[c] + s[d]) & M32; s[b] = rotl(s[b] ^ s[c], 7)


class ChaCha8:
    def __init__(self, key_bytes):
        self.key = list(struct.unpack("<8I", key_bytes))
        self.counter = 0
        self.words = []

    def block(self):
        init = [0x61707865, 0x3320646E, 0x79622D32, 0x6B206574] + self.key + [
            self.counter & M32, self.counter >> 32, 0, 0]
        s = list(init)
        for _ in range(4):  # 4 double rounds = 8 rounds
            quarter(s, 0, 4, 8, 12); quarter(s, 1, 5, 9, 13)
            quarter(s, 2, 6, 10, 14); quarter(s, 3, 7, 11, 15)
            quarter(s, 0, 5, 10, 15); quarter(s, 1, 6, 11, 12)
            quarter(s, 2, 7, 8, 13); quarter(s, 3, 4, 9, 14)
        self.counter += 1
        return [(x + y) & M32 for x, y in zip(s, init)]

    def next_u32(self):
        if not self.words:
            self.words = self.block()
        return self.words.pop(0)

    def next_u64(self):
        lo = self.next_u32()
        return lo | (self.next_u32() << 32)


def index_rng(seed):
    state, key = seed, b""
    for _ in range(4):
        state, out = splitmix64(state)
        key += struct.pack("<Q", out)
    return ChaCha8(key)


def below(rng, n):
    m = rng.next_u64() * n
    if (m & M64) < n:
        t = ((1 << 64) - n) % n
        while (m & M64) < t:
            m = rng.next_u64() * n
    return m >> 64


def bootstrap_mean_ci(data, resamples, confidence, seed):
    rng = index_rng(seed)
    n = len(data)
    means = []
    for _ in range(resamples):
        s = 0.0
        for _ in range(n):
            s += data[below(rng, n)]
        means.append(s / n)
    alpha = (1 - confidence) / 2
    return np.quantile(np.array(means), [alpha, 1 - alpha])


if __name__ == "__main__":
    r = index_rng(42)
    draws = [r.next_u64() for _ in range(34)]
    print("stream 42, draws 0..3:", [hex(x) for x in draws[:3]])
    print("stream 42, draws 31..34:", [hex(x) for x in draws[31:34]])
    data = [12.0, 15.5, 9.25, 20.0, 11.0, 14.75, 18.0, 10.5]
    for resamples, confidence, seed in [(1000, 0.95, 1), (200, 0.9, 2024)]:
        lo, hi = bootstrap_mean_ci(data, resamples, confidence, seed)
        print(f"bootstrap {resamples} {confidence} {seed}: {float(lo)!r} {float(hi)!r}",
              hex(struct.unpack('<Q', struct.pack('<d', lo))[0]),
              hex(struct.unpack('<Q', struct.pack('<d', hi))[0]))
