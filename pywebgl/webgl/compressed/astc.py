"""ASTC decoder, LDR profile (2D blocks 4x4 .. 12x12, linear RGBA and sRGB8_ALPHA8).

The rules are those of the Khronos Data Format Specification, chapter "ASTC Compressed Texture
Image Formats" (KHR_texture_compression_astc_ldr).  Every block is 16 bytes.  Decoding is
vectorised over blocks: the blocks are grouped by their 13 low bits (block mode and partition
count), then by colour endpoint modes, and every group is decoded with array operations (its
weight grid, ranges and bit positions are the same for all its blocks).

Illegal blocks, reserved block modes, HDR endpoint modes and HDR void-extent blocks decode to
the LDR error colour, opaque magenta (section "Illegal Encodings", "LDR Profile Support").
The UNORM16 interpolation result becomes 8 bits by rounding (linear) or its top 8 bits (sRGB,
section "Weight Application").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["decode", "FOOTPRINTS"]

BLOCK_BYTES = 16
FOOTPRINTS = (
    (4, 4), (5, 4), (5, 5), (6, 5), (6, 6), (8, 5), (8, 6), (8, 8),
    (10, 5), (10, 6), (10, 8), (10, 10), (12, 10), (12, 12),
)  # fmt: skip
ERROR_COLOUR = np.array([255, 0, 255, 255], dtype=np.uint8)


# -- integer sequence encoding ---------------------------------------------------------------
@dataclass(frozen=True)
class Range:
    """A value range 0..top coded with ``trits``/``quints`` and ``bits`` low bits."""

    top: int
    trits: int
    quints: int
    bits: int

    def size(self, count: int) -> int:
        """Bits taken by ``count`` values (section "Data Size Determination")."""
        return (
            -(-count * 8 * self.trits // 5) + -(-count * 7 * self.quints // 3) + count * self.bits
        )


# Every ISE range, smallest first.
RANGES = tuple(
    Range(top, t, q, b)
    for top, t, q, b in (
        (1, 0, 0, 1), (2, 1, 0, 0), (3, 0, 0, 2), (4, 0, 1, 0), (5, 1, 0, 1), (7, 0, 0, 3),
        (9, 0, 1, 1), (11, 1, 0, 2), (15, 0, 0, 4), (19, 0, 1, 2), (23, 1, 0, 3), (31, 0, 0, 5),
        (39, 0, 1, 3), (47, 1, 0, 4), (63, 0, 0, 6), (79, 0, 1, 4), (95, 1, 0, 5),
        (127, 0, 0, 7), (159, 0, 1, 5), (191, 1, 0, 6), (255, 0, 0, 8),
    )
)  # fmt: skip
_BY_TOP = {r.top: r for r in RANGES}
# Weight ranges by (P, rho) (table "ASTC weight range encodings").
_WEIGHT_TOPS = {
    (0, 2): 1, (0, 3): 2, (0, 4): 3, (0, 5): 4, (0, 6): 5, (0, 7): 7,
    (1, 2): 9, (1, 3): 11, (1, 4): 15, (1, 5): 19, (1, 6): 23, (1, 7): 31,
}  # fmt: skip


def _trit_table() -> np.ndarray:
    """The five trits coded by each 8-bit T (section "Integer Sequence Encoding")."""
    out = np.zeros((256, 5), dtype=np.int64)
    for t in range(256):
        bit = [(t >> k) & 1 for k in range(8)]
        if (t >> 2) & 7 == 7:
            c = ((t >> 5) & 7) << 2 | (t & 3)
            t4 = t3 = 2
        else:
            c = t & 31
            if (t >> 5) & 3 == 3:
                t4, t3 = 2, bit[7]
            else:
                t4, t3 = bit[7], (t >> 5) & 3
        cb = [(c >> k) & 1 for k in range(5)]
        if c & 3 == 3:
            t2, t1, t0 = 2, cb[4], cb[3] << 1 | (cb[2] & ~cb[3] & 1)
        elif (c >> 2) & 3 == 3:
            t2, t1, t0 = 2, 2, c & 3
        else:
            t2, t1, t0 = cb[4], (c >> 2) & 3, cb[1] << 1 | (cb[0] & ~cb[1] & 1)
        out[t] = (t0, t1, t2, t3, t4)
    return out


def _quint_table() -> np.ndarray:
    """The three quints coded by each 7-bit Q."""
    out = np.zeros((128, 3), dtype=np.int64)
    for q in range(128):
        qb = [(q >> k) & 1 for k in range(7)]
        if (q >> 1) & 3 == 3 and (q >> 5) & 3 == 0:
            q2 = qb[0] << 2 | (qb[4] & ~qb[0] & 1) << 1 | (qb[3] & ~qb[0] & 1)
            q1 = q0 = 4
        else:
            if (q >> 1) & 3 == 3:
                q2 = 4
                c = ((q >> 3) & 3) << 3 | ((~q >> 5) & 3) << 1 | qb[0]
            else:
                q2 = (q >> 5) & 3
                c = q & 31
            if c & 7 == 5:
                q1, q0 = 4, (c >> 3) & 3
            else:
                q1, q0 = (c >> 3) & 3, c & 7
        out[q] = (q0, q1, q2)
    return out


_TRITS = _trit_table()
_QUINTS = _quint_table()


def _ise_layout(rng: Range, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bit positions of each value's low bits (count, bits), of each trit/quint group's
    packed bits (groups, 8 or 7) and each value's (group, slot)."""
    b = rng.bits
    low = np.zeros((count, b), dtype=np.int64)
    if rng.trits or rng.quints:
        per, packed = (5, 8) if rng.trits else (3, 7)
        # Where the packed bits sit between the values' low bits (tables "trit-based
        # packing", "quint-based packing"): pieces after each of the values.
        pieces = (2, 2, 1, 2, 1) if rng.trits else (3, 2, 2)
        groups = -(-count // per)
        tbits = np.zeros((groups, packed), dtype=np.int64)
        for g in range(groups):
            pos = g * (packed + per * b)
            k = 0
            for slot in range(per):
                i = g * per + slot
                if i < count:
                    low[i] = pos + np.arange(b)
                pos += b
                tbits[g, k : k + pieces[slot]] = pos + np.arange(pieces[slot])
                pos += pieces[slot]
                k += pieces[slot]
        slots = np.arange(count)
        return low, tbits, np.stack([slots // per, slots % per], axis=1)
    low[:] = np.arange(count)[:, None] * b + np.arange(b)
    return low, np.zeros((0, 0), dtype=np.int64), np.zeros((count, 2), dtype=np.int64)


def _ise_decode(stream: np.ndarray, rng: Range, count: int) -> np.ndarray:
    """(n, count) values from (n, L) stream bits (bits past the sequence read as 0)."""
    n = len(stream)
    total = rng.size(count)
    low, tbits, where = _ise_layout(rng, count)
    padded = np.zeros((n, max(total, int(low.max(initial=0)), int(tbits.max(initial=0))) + 1),
                      dtype=np.int64)  # fmt: skip
    padded[:, :total] = stream[:, :total]
    m = (padded[:, low] << np.arange(rng.bits)).sum(axis=2)  # (n, count); 0 with no low bits
    if not (rng.trits or rng.quints):
        return m
    packed = (padded[:, tbits] << np.arange(tbits.shape[1])).sum(axis=2)  # (n, groups)
    table = _TRITS if rng.trits else _QUINTS
    high = table[packed][:, where[:, 0], where[:, 1]]
    return high << rng.bits | m


# -- unquantization ---------------------------------------------------------------------------
# (pattern of B over the low bits, C) for trit/quint ranges (tables "ASTC colour/weight
# unquantization parameters"); letter a is bit 0 of the low bits, b bit 1, ...
_COLOUR_BCD = {
    5: ("000000000", 204), 9: ("000000000", 113), 11: ("b000b0bb0", 93), 19: ("b0000bb00", 54),
    23: ("cb000cbcb", 44), 39: ("cb0000cbc", 26), 47: ("dcb000dcb", 22), 79: ("dcb0000dc", 13),
    95: ("edcb000ed", 11), 159: ("edcb0000e", 6), 191: ("fedcb000f", 5),
}  # fmt: skip
_WEIGHT_BCD = {
    5: ("0000000", 50), 9: ("0000000", 28), 11: ("b000b0b", 23), 19: ("b0000b0", 13),
    23: ("cb000cb", 11),
}  # fmt: skip


def _pattern(pattern: str, m: int) -> int:
    value = 0
    for ch in pattern:
        value = value << 1 | (0 if ch == "0" else (m >> (ord(ch) - ord("a"))) & 1)
    return value


def _replicate(value: int, bits: int, width: int) -> int:
    out, have = 0, 0
    while have < width:
        out = out << bits | value
        have += bits
    return out >> (have - width)


def _unquant_table(rng: Range, colour: bool) -> np.ndarray:
    width, top_bit = (9, 0x80) if colour else (7, 0x20)
    table = np.zeros(rng.top + 1, dtype=np.int64)
    for v in range(rng.top + 1):
        if not (rng.trits or rng.quints):
            u = _replicate(v, rng.bits, 8 if colour else 6)
        elif not colour and rng.bits == 0:
            u = {2: (0, 32, 63), 4: (0, 16, 32, 47, 63)}[rng.top][v]
        else:
            m, d = v & ((1 << rng.bits) - 1), v >> rng.bits
            pattern, c = (_COLOUR_BCD if colour else _WEIGHT_BCD)[rng.top]
            a = ((1 << width) - 1) if m & 1 else 0
            u = d * c + _pattern(pattern, m)
            u ^= a
            u = (a & top_bit) | (u >> 2)
        table[v] = u if colour else u + (u > 32)
    return table


_COLOUR_UNQ = {r.top: _unquant_table(r, True) for r in RANGES if r.top >= 5}
_WEIGHT_UNQ = {top: _unquant_table(_BY_TOP[top], False) for top in set(_WEIGHT_TOPS.values())}


# -- block mode --------------------------------------------------------------------------------
@dataclass(frozen=True)
class BlockMode:
    grid_w: int
    grid_h: int
    dual: bool
    weights: Range


def block_mode(mode: int) -> BlockMode | None:
    """Decode an 11-bit 2D block mode (table "ASTC 2D block mode layout"); None if reserved."""
    bit = lambda k: (mode >> k) & 1  # noqa: E731
    dual, high = bit(10), bit(9)
    if mode & 3:
        rho = bit(4) | (mode & 3) << 1
        a, b = (mode >> 7) & 3, (mode >> 5) & 3
        sel = (mode >> 2) & 3
        if sel == 0:
            w, h = a + 4, b + 2
        elif sel == 1:
            w, h = a + 8, b + 2
        elif sel == 2:
            w, h = b + 2, a + 8
        elif bit(8) == 0:
            w, h = b + 2, bit(7) + 6
        else:
            w, h = bit(7) + 2, b + 2
    else:
        rho = bit(4) | ((mode >> 2) & 3) << 1
        a, b = (mode >> 5) & 3, (mode >> 7) & 3
        if mode & 15 == 0:
            return None
        if b == 0:
            w, h = 12, a + 2
        elif b == 1:
            w, h = a + 2, 12
        elif b == 3:
            if bit(6):
                return None
            w, h = (6, 10) if bit(5) == 0 else (10, 6)
        else:
            w, h = a + 6, ((mode >> 9) & 3) + 6
            dual = high = 0
    if rho < 2:
        return None
    return BlockMode(w, h, bool(dual), _BY_TOP[_WEIGHT_TOPS[(high, rho)]])


# -- partitions --------------------------------------------------------------------------------
def _hash52(p: np.ndarray) -> np.ndarray:
    p = p.astype(np.uint32)
    with np.errstate(over="ignore"):
        p ^= p >> 15
        p -= p << 17
        p += p << 7
        p += p << 4
        p ^= p >> 5
        p += p << 16
        p ^= p >> 7
        p ^= p >> 3
        p ^= p << 6
        p ^= p >> 17
    return p


def partition_of(seed: np.ndarray, count: int, bw: int, bh: int) -> np.ndarray:
    """(n, bh * bw) partition of each texel (section "Partition Pattern Generation")."""
    small = bw * bh < 31
    ys, xs = np.divmod(np.arange(bw * bh), bw)
    x = (xs << 1 if small else xs).astype(np.int64)
    y = (ys << 1 if small else ys).astype(np.int64)
    seed = seed.astype(np.int64) + (count - 1) * 1024
    rnum = _hash52(seed).astype(np.int64)
    s = [(rnum >> sh) & 0xF for sh in (0, 4, 8, 12, 16, 20, 24, 28, 18, 22, 26)]
    s.append(((rnum >> 30) | (rnum << 2)) & 0xF)
    s = [v * v for v in s]
    odd, two = (seed & 1) == 1, (seed & 2) == 2
    three = 6 if count == 3 else 5
    sh1 = np.where(odd, np.where(two, 4, 5), three)
    sh2 = np.where(odd, three, np.where(two, 4, 5))
    sh3 = np.where(seed & 0x10, sh1, sh2)
    shifts = (sh1, sh2, sh1, sh2, sh1, sh2, sh1, sh2, sh3, sh3, sh3, sh3)
    s = [(v >> sh)[:, None] for v, sh in zip(s, shifts, strict=True)]
    r = rnum[:, None]
    a = (s[0] * x + s[1] * y + (r >> 14)) & 0x3F
    b = (s[2] * x + s[3] * y + (r >> 10)) & 0x3F
    c = (s[4] * x + s[5] * y + (r >> 6)) & 0x3F
    d = (s[6] * x + s[7] * y + (r >> 2)) & 0x3F
    if count < 4:
        d = d * 0
    if count < 3:
        c = c * 0
    return np.where(
        (a >= b) & (a >= c) & (a >= d), 0, np.where((b >= c) & (b >= d), 1, np.where(c >= d, 2, 3))
    )


# -- colour endpoints --------------------------------------------------------------------------
def _bit_transfer_signed(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    b = (b >> 1) | (a & 0x80)
    a = (a >> 1) & 0x3F
    return np.where(a & 0x20, a - 0x40, a), b


def _blue_contract(c: np.ndarray) -> np.ndarray:
    out = c.copy()
    out[:, 0] = (c[:, 0] + c[:, 2]) >> 1
    out[:, 1] = (c[:, 1] + c[:, 2]) >> 1
    return out


def _rgba(r: np.ndarray | int, g: np.ndarray | int, b: np.ndarray | int,
          a: np.ndarray | int) -> np.ndarray:  # fmt: skip
    n = max(np.size(v) for v in (r, g, b, a))
    return np.stack([np.broadcast_to(v, (n,)) for v in (r, g, b, a)], axis=1).astype(np.int64)


def endpoints(cem: int, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The two RGBA8 endpoints of LDR colour endpoint mode ``cem`` from its values (n, k)
    (section "LDR Endpoint Decoding")."""
    v = [v[:, k] for k in range(v.shape[1])]
    if cem == 0:
        return _rgba(v[0], v[0], v[0], 255), _rgba(v[1], v[1], v[1], 255)
    if cem == 1:
        l0 = (v[0] >> 2) | (v[1] & 0xC0)
        l1 = np.minimum(l0 + (v[1] & 0x3F), 0xFF)
        return _rgba(l0, l0, l0, 255), _rgba(l1, l1, l1, 255)
    if cem == 4:
        return _rgba(v[0], v[0], v[0], v[2]), _rgba(v[1], v[1], v[1], v[3])
    if cem == 5:
        v1, v0 = _bit_transfer_signed(v[1], v[0])
        v3, v2 = _bit_transfer_signed(v[3], v[2])
        e0 = _rgba(v0, v0, v0, v2)
        e1 = _rgba(v0 + v1, v0 + v1, v0 + v1, v2 + v3)
        return np.clip(e0, 0, 255), np.clip(e1, 0, 255)
    if cem in (6, 10):
        a0, a1 = (255, 255) if cem == 6 else (v[4], v[5])
        e0 = _rgba(v[0] * v[3] >> 8, v[1] * v[3] >> 8, v[2] * v[3] >> 8, a0)
        return e0, _rgba(v[0], v[1], v[2], a1)
    if cem in (8, 12):
        a0, a1 = (255, 255) if cem == 8 else (v[6], v[7])
        lo, hi = _rgba(v[0], v[2], v[4], a0), _rgba(v[1], v[3], v[5], a1)
        keep = ((v[1] + v[3] + v[5]) >= (v[0] + v[2] + v[4]))[:, None]
        return np.where(keep, lo, _blue_contract(hi)), np.where(keep, hi, _blue_contract(lo))
    if cem in (9, 13):
        pairs = [_bit_transfer_signed(v[k + 1], v[k]) for k in range(0, 8 if cem == 13 else 6, 2)]
        d = [p[0] for p in pairs]
        base = [p[1] for p in pairs]
        if cem == 9:
            d.append(np.zeros_like(d[0]))
            base.append(np.full_like(base[0], 255))
        e0 = _rgba(*base)
        e1 = _rgba(*(bv + dv for bv, dv in zip(base, d, strict=True)))
        keep = ((d[0] + d[1] + d[2]) >= 0)[:, None]
        lo = np.where(keep, e0, _blue_contract(e1))
        hi = np.where(keep, e1, _blue_contract(e0))
        return np.clip(lo, 0, 255), np.clip(hi, 0, 255)
    raise ValueError(f"colour endpoint mode {cem} is HDR")


_HDR_CEMS = frozenset({2, 3, 7, 11, 14, 15})


# -- blocks ------------------------------------------------------------------------------------
def _infill(bw: int, bh: int, gw: int, gh: int) -> tuple[np.ndarray, np.ndarray]:
    """Per texel the four grid indices and their factors (section "Weight Infill")."""
    ds, dt = (1024 + bw // 2) // (bw - 1), (1024 + bh // 2) // (bh - 1)
    t, s = np.divmod(np.arange(bw * bh), bw)
    gs = (ds * s * (gw - 1) + 32) >> 6
    gt = (dt * t * (gh - 1) + 32) >> 6
    js, fs, jt, ft = gs >> 4, gs & 15, gt >> 4, gt & 15
    v0 = js + jt * gw
    w11 = (fs * ft + 8) >> 4
    factors = np.stack([16 - fs - ft + w11, fs - w11, ft - w11, w11], axis=1)
    index = np.stack([v0, v0 + 1, v0 + gw, v0 + gw + 1], axis=1)
    return np.minimum(index, gw * gh - 1), factors


def _decode_group(bits: np.ndarray, mode: BlockMode, parts: int, cems: tuple[int, ...],
                  shared: bool, bw: int, bh: int, srgb: bool) -> np.ndarray:  # fmt: skip
    """(n, texels, 4) uint8 of blocks sharing block mode, partition count and CEMs."""
    n, texels = len(bits), bw * bh
    error = np.broadcast_to(ERROR_COLOUR, (n, texels, 4)).copy()
    planes = 2 if mode.dual else 1
    count = mode.grid_w * mode.grid_h * planes
    weight_bits = mode.weights.size(count)
    if (
        count > 64
        or not 24 <= weight_bits <= 96
        or mode.grid_w > bw
        or mode.grid_h > bh
        or (mode.dual and parts == 4)
    ):
        return error
    single = shared
    extra = 0 if parts == 1 or single else 3 * parts - 4
    config = 17 if parts == 1 else (29 if single else 25 + 3 * parts)
    config += 2 if mode.dual else 0
    values = sum(2 * ((c >> 2) + 1) for c in cems)
    remaining = 128 - config - weight_bits
    fitting = [r for r in RANGES if r.top >= 5 and r.size(values) <= remaining]
    if values > 18 or not fitting:
        return error
    colour_range = fitting[-1]
    start = 17 if parts == 1 else 29
    raw = _ise_decode(bits[:, start:], colour_range, values)
    colours = _COLOUR_UNQ[colour_range.top][raw]
    weights = _WEIGHT_UNQ[mode.weights.top][_ise_decode(bits[:, ::-1], mode.weights, count)]
    index, factors = _infill(bw, bh, mode.grid_w, mode.grid_h)
    plane_w = []
    for p in range(planes):
        grid = weights[:, p::planes]  # (n, grid)
        plane_w.append(((grid[:, index] * factors).sum(axis=2) + 8) >> 4)  # (n, texels)
    weight = np.repeat(plane_w[0][..., None], 4, axis=2)
    if mode.dual:
        ccs_at = 128 - weight_bits - extra - 2
        ccs = bits[:, ccs_at] | bits[:, ccs_at + 1] << 1
        for channel in range(4):  # table "ASTC dual plane color component selector values"
            chosen = ccs == channel
            weight[chosen, :, channel] = plane_w[1][chosen]
    if parts == 1:
        part = np.zeros((n, texels), dtype=np.int64)
    else:
        seed = (bits[:, 13:23] << np.arange(10)).sum(axis=1)
        part = partition_of(seed, parts, bw, bh)
    e0 = np.zeros((n, parts, 4), dtype=np.int64)
    e1 = np.zeros((n, parts, 4), dtype=np.int64)
    hdr = np.zeros(parts, dtype=bool)
    pos = 0
    for p, cem in enumerate(cems):
        k = 2 * ((cem >> 2) + 1)
        if cem in _HDR_CEMS:
            hdr[p] = True
        else:
            e0[:, p], e1[:, p] = endpoints(cem, colours[:, pos : pos + k])
        pos += k
    rows = np.arange(n)[:, None]
    c0, c1 = e0[rows, part], e1[rows, part]  # (n, texels, 4)
    if srgb:
        c0, c1 = c0 << 8 | 0x80, c1 << 8 | 0x80
    else:
        c0, c1 = c0 * 257, c1 * 257
    c = (c0 * (64 - weight) + c1 * weight + 32) >> 6
    out = (c >> 8) if srgb else (c * 255 + 32767) // 65535
    out = out.astype(np.uint8)
    if hdr.any():
        out[hdr[part]] = ERROR_COLOUR
    return out


def _cems(bits: np.ndarray, parts: int, weight_bits: int) -> np.ndarray:
    """(n, 1 + parts): whether one CEM is shared by all partitions, then each partition's
    colour endpoint mode (section "Color Endpoint Mode")."""
    field = lambda start, count: (bits[:, start : start + count] << np.arange(count)).sum(axis=1)  # noqa: E731
    if parts == 1:
        return np.stack([np.ones(len(bits), dtype=np.int64), field(13, 4)], axis=1)
    six = field(23, 6)
    sel = six & 3
    extra_n = 3 * parts - 4
    # An oversized weight grid makes the block illegal (_decode_group): its extra bits are moot.
    extra = field(128 - weight_bits - extra_n, extra_n) if weight_bits <= 96 else 0
    full = six | extra << 6
    out = np.empty((len(bits), parts), dtype=np.int64)
    for p in range(parts):
        c = (full >> (2 + p)) & 1
        m = (full >> (2 + parts + 2 * p)) & 3
        out[:, p] = (sel - 1 + c) << 2 | m
    shared = sel == 0
    out = np.where(shared[:, None], (six >> 2)[:, None], out)
    return np.concatenate([shared[:, None].astype(np.int64), out], axis=1)


def _void_extent(bits: np.ndarray, srgb: bool) -> np.ndarray:
    """(n, 4) colour of void-extent blocks (section "Void-Extent Blocks")."""
    f = lambda start, count: (bits[:, start : start + count] << np.arange(count)).sum(axis=1)  # noqa: E731
    c = np.stack([f(64 + 16 * k, 16) for k in range(4)], axis=1)
    out = ((c >> 8) if srgb else (c * 255 + 32767) // 65535).astype(np.uint8)
    s0, s1, t0, t1 = f(12, 13), f(25, 13), f(38, 13), f(51, 13)
    all_ones = (s0 == 0x1FFF) & (s1 == 0x1FFF) & (t0 == 0x1FFF) & (t1 == 0x1FFF)
    bad = (bits[:, 9] == 1) | (bits[:, 10] == 0) | (bits[:, 11] == 0)
    bad |= ~all_ones & ((s0 >= s1) | (t0 >= t1))
    out[bad] = ERROR_COLOUR
    return out


def decode(data: np.ndarray, width: int, height: int, block_w: int = 4, block_h: int = 4,
           srgb: bool = False) -> np.ndarray:  # fmt: skip
    """Decode ASTC LDR blocks of ``block_w`` x ``block_h`` texels to uint8 (height, width, 4)."""
    bx, by = -(-width // block_w), -(-height // block_h)
    raw = np.asarray(data, dtype=np.uint8).reshape(-1)[: bx * by * BLOCK_BYTES]
    if raw.size != bx * by * BLOCK_BYTES:
        raise ValueError(f"ASTC data for {width}x{height} needs {bx * by * BLOCK_BYTES} bytes")
    blocks = raw.reshape(-1, BLOCK_BYTES)
    bits = np.unpackbits(blocks, axis=1, bitorder="little").astype(np.int64)
    n, texels = len(blocks), block_w * block_h
    out = np.broadcast_to(ERROR_COLOUR, (n, texels, 4)).copy()
    low13 = blocks[:, 0].astype(np.int64) | (blocks[:, 1].astype(np.int64) & 0x1F) << 8
    void = (low13 & 0x1FF) == 0x1FC
    if void.any():
        out[void] = _void_extent(bits[void], srgb)[:, None, :]
    for key in np.unique(low13[~void]):
        mode = block_mode(int(key) & 0x7FF)
        if mode is None:
            continue  # reserved: error colour
        parts = (int(key) >> 11) + 1
        sel = np.nonzero((low13 == key) & ~void)[0]
        count = mode.grid_w * mode.grid_h * (2 if mode.dual else 1)
        cems = _cems(bits[sel], parts, mode.weights.size(count))
        groups, inverse = np.unique(cems, axis=0, return_inverse=True)
        for g, cem_row in enumerate(groups):
            members = sel[inverse.reshape(-1) == g]
            cems_of = tuple(int(c) for c in cem_row[1:])
            out[members] = _decode_group(bits[members], mode, parts, cems_of, bool(cem_row[0]),
                                         block_w, block_h, srgb)  # fmt: skip
    img = out.reshape(by, bx, block_h, block_w, 4).transpose(0, 2, 1, 3, 4)
    img = img.reshape(by * block_h, bx * block_w, 4)
    return np.ascontiguousarray(img[:height, :width])


# -- formats (WEBGL_compressed_texture_astc) ---------------------------------------------------
EXTENSION_NAME = "WEBGL_compressed_texture_astc"
RGBA_BASE, SRGB_BASE = 0x93B0, 0x93D0  # COMPRESSED_RGBA_ASTC_4x4_KHR, ..._SRGB8_ALPHA8_...


Decoder = Callable[[np.ndarray, int, int], np.ndarray]


def _decoder(block_w: int, block_h: int, srgb: bool) -> Decoder:
    def decode_footprint(data: np.ndarray, width: int, height: int) -> np.ndarray:
        return decode(data, width, height, block_w, block_h, srgb)

    return decode_footprint


# enum, name, block width, block height, sRGB, decoder: the rows ``compressed.FORMATS`` adds.
ROWS = tuple(
    (base + k, f"COMPRESSED_{kind}_ASTC_{bw}x{bh}_KHR", bw, bh, srgb, _decoder(bw, bh, srgb))
    for base, kind, srgb in ((RGBA_BASE, "RGBA", False), (SRGB_BASE, "SRGB8_ALPHA8", True))
    for k, (bw, bh) in enumerate(FOOTPRINTS)
)
