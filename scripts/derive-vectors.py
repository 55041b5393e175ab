#!/usr/bin/env python3
"""Hand-derived test vectors for ppconv's fixed-point arithmetic.

Computes, with exact rational arithmetic (fractions.Fraction) and straight from the written
equations, the expected results of
  - the shear DDA (per-slice host constants D, A, T0 and the slot logic: ray, enable, phase),
  - the weight generator (lagrange2, lagrange3, nearest, box; rounded and truncated),
  - the front-to-back compositing (Q1.A alpha, Q1.C colour, Q1.L LUT entries),
and writes them to vectors/{dda,weights,compositing}/expected.json (sorted keys, indent 1).
No C++ of the project is run or imported: the equations are written out below and restated in
each vectors/*/README.md.

Usage: python3 scripts/derive-vectors.py   (from anywhere; writes into the source tree)
Read by testbench/tests/test_vectors.cpp (ctest -R HandVectors).
"""
import json
import math
import os
import sys
from fractions import Fraction as Fr

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Results computed by an implementation in double (the host's slice constants, golden's weights
# and LUT) equal the exact ones as long as the exact value is not too close to a rounding tie: a
# double's error on these magnitudes (< 2^20) is below 1e-9, so this margin is generous.
TIE_MARGIN = Fr(1, 10**6)


# ---------------------------------------------------------------- exact helpers

def floor(x):
    return math.floor(Fr(x))


def ceil(x):
    return math.ceil(Fr(x))


def round_half_away(x):
    """llround: round half away from zero."""
    x = Fr(x)
    return floor(x + Fr(1, 2)) if x >= 0 else -floor(-x + Fr(1, 2))


def round_half_up(x):
    return floor(Fr(x) + Fr(1, 2))


def tie_distance(x):
    """Distance of x from the nearest half-integer (a rounding tie of round-to-nearest)."""
    x = Fr(x)
    d = x - floor(x) - Fr(1, 2)
    return abs(d)


def frac_str(x):
    x = Fr(x)
    return str(x.numerator) if x.denominator == 1 else "%d/%d" % (x.numerator, x.denominator)


def checked_round(x, what):
    """round_half_away(x), asserting x is far from a tie (so a double evaluation agrees)."""
    if tie_distance(x) < TIE_MARGIN:
        sys.exit("derive-vectors: %s = %s is (too close to) a rounding tie" % (what, frac_str(x)))
    return round_half_away(x)


# ---------------------------------------------------------------- 1. shear DDA

def slot(T, D, A, F, P):
    """The slot logic: ray, remainder, enable, phase (truncated) and phase rounded to nearest."""
    one = 1 << F
    ray = ceil(Fr(T, one))
    rem = ray * one - T
    assert 0 <= rem < one
    enabled = rem < D
    top = (1 << P) - 1
    if enabled:
        f = floor(Fr(rem * A, one))  # the offset in the cell, voxel units, F fraction bits
        phase = min(floor(Fr(f, 1 << (F - P))), top)
        phase_rounded = min(floor(Fr(f + (1 << (F - P - 1)), 1 << (F - P))), top)
    else:
        phase = phase_rounded = 1 << (P - 1)
    return {"T": T, "ray": ray, "rem": rem, "enabled": enabled, "phase": phase,
            "phase_rounded": phase_rounded}


def slice_constants(F, k0, k, e, Toff, M):
    """The host's per-slice constants: D = round(2^F / sigma), A = round(2^F sigma),
    T0 = round(2^F (phi - B) / sigma), B = e (1 - sigma) - Toff sigma, round half away from zero."""
    one = 1 << F
    sigma = 1 - Fr(k) / k0
    phi = Fr(-1, 2) if M % 2 else Fr(0)
    B = e * (1 - sigma) - Toff * sigma
    xD, xA, xT = one / sigma, one * sigma, one * (phi - B) / sigma
    out = {"sigma": frac_str(sigma), "B": frac_str(B), "phi": frac_str(phi),
           "D_exact": frac_str(xD), "A_exact": frac_str(xA), "T0_exact": frac_str(xT),
           "D": checked_round(xD, "2^F/sigma(%d)" % k), "A": checked_round(xA, "2^F sigma(%d)" % k),
           "T0": checked_round(xT, "T0(k=%d, M=%d)" % (k, M)),
           "tie_margin": float(min(tie_distance(xD), tie_distance(xA), tie_distance(xT)))}
    return out


def derive_dda():
    F, P = 12, 4
    k0 = Fr(-41, 2)  # -20.5
    axes = {"i": (Fr(21, 4), Fr(3, 4)),     # ei = 5.25, Ti = 0.75
            "j": (Fr(-19, 8), Fr(3, 2))}    # ej = -2.375, Tj = 1.5
    view = {"k0": float(k0), "ei": float(axes["i"][0]), "Ti": float(axes["i"][1]),
            "ej": float(axes["j"][0]), "Tj": float(axes["j"][1])}
    slices = []
    for M in (2, 3):
        for k in (0, 3, 7):
            s = {"M": M, "k": k}
            for ax, (e, Toff) in axes.items():
                c = slice_constants(F, k0, k, e, Toff, M)
                # D, A, sigma, phi do not depend on the axis
                for key in ("sigma", "phi", "D", "A", "D_exact", "A_exact"):
                    s[key] = c[key]
                s["B" + ax] = c["B"]
                s["T0" + ax] = c["T0"]
                s["T0" + ax + "_exact"] = c["T0_exact"]
                s["tie_margin_" + ax] = c["tie_margin"]
                s["slots_" + ax] = [dict(n=n, **slot(c["T0"] + n * c["D"], c["D"], c["A"], F, P))
                                    for n in range(-2, 13)]
            slices.append(s)

    # Hand-checkable corners, on slice k = 3's D and A (sigma = 47/41).
    D3 = round_half_away(Fr(1 << F) / (1 - Fr(3) / k0))
    A3 = round_half_away(Fr(1 << F) * (1 - Fr(3) / k0))
    one = 1 << F
    corners = [
        ("on a cell boundary: r = 0, phase 0", 5 * one, D3, A3),
        ("on a negative cell boundary: r = 0", -3 * one, D3, A3),
        ("just past a boundary: r = 2^F - 1 >= D, disabled", 2 * one + 1, D3, A3),
        ("enable edge: r = D - 1, enabled, the top phase", 2 * one - (D3 - 1), D3, A3),
        ("enable edge: r = D, disabled, the centre phase", 2 * one - D3, D3, A3),
        ("enable edge, negative T: r = D - 1", -7 * one - (D3 - 1), D3, A3),
        # (r A) >> F >> (F - P) reaches 2^P only with D A > 2^2F + A, which no single sigma gives
        # (the rounding errors of D and A are at most 1/2 each); legal register values do:
        ("phase clamp: r A >= 2^2F with D = 2^F, A = 2^F + 2 (registers, not one sigma)", 3 * one - (one - 1),
         one, one + 2),
    ]
    corner_list = []
    for what, T, D, A in corners:
        corner_list.append(dict(what=what, D=D, A=A, **slot(T, D, A, F, P)))
    # the hand check of the corners (the comments in the README)
    assert corner_list[0]["ray"] == 5 and corner_list[0]["rem"] == 0 and corner_list[0]["phase"] == 0
    assert corner_list[3]["rem"] == D3 - 1 and corner_list[3]["enabled"]
    assert corner_list[4]["rem"] == D3 and not corner_list[4]["enabled"] and corner_list[4]["phase"] == 1 << (P - 1)
    assert corner_list[6]["phase"] == (1 << P) - 1 and (corner_list[6]["rem"] * (one + 2)) >> F >> (F - P) == 1 << P

    # Phase bias: many enabled slots of slices k = 1 .. 19 (F = 16, P = 8); the error of a phase
    # against the exact offset r A / 2^(2F) (phase LSBs), truncated and rounded to nearest.
    bF, bP = 16, 8
    bias_slices = []
    err_t, err_r, count = Fr(0), Fr(0), 0
    for M in (2, 3):
        for k in range(1, 20):
            c = slice_constants(bF, k0, k, axes["i"][0], axes["i"][1], M)
            bias_slices.append({"M": M, "k": k, "D": c["D"], "A": c["A"], "T0": c["T0"]})
            for n in range(0, 256):
                s = slot(c["T0"] + n * c["D"], c["D"], c["A"], bF, bP)
                if not s["enabled"]:
                    continue
                exact = Fr(s["rem"] * c["A"] * (1 << bP), 1 << (2 * bF))
                err_t += s["phase"] - exact
                err_r += s["phase_rounded"] - exact
                count += 1
    bias = {"F": bF, "P": bP, "slots": [0, 255], "slices": bias_slices, "enabled_count": count,
            "mean_error_truncated": float(err_t / count), "mean_error_rounded": float(err_r / count),
            "mean_error_truncated_exact": frac_str(err_t / count),
            "mean_error_rounded_exact": frac_str(err_r / count)}
    assert bias["mean_error_truncated"] < -0.4 and abs(bias["mean_error_rounded"]) < 0.05, bias

    return {"F": F, "P": P, "view": view, "slices": slices, "corners": corner_list, "phase_bias": bias}


# ---------------------------------------------------------------- 2. weights

def exact_weights(kernel, M, ph, P):
    f = Fr(ph, 1 << P)
    if kernel == "nearest":
        return [Fr(1)]
    if kernel == "lagrange2":
        return [1 - f, f]
    if kernel == "lagrange3":
        t = f - Fr(1, 2)
        return [t * (t - 1) / 2, 1 - t * t, t * (t + 1) / 2]
    if kernel == "box":
        return [Fr(1, M)] * M
    raise ValueError(kernel)


def quantise(w, W, truncate):
    """Each weight rounded half up (or floored) to W fraction bits; the residual 2^W - sum to the
    first tap of largest |w| (exact value). Returns (weights, index of the residual tap)."""
    one = 1 << W
    q = [floor(x * one) if truncate else round_half_up(x * one) for x in w]
    big = 0
    for l in range(len(w)):
        if abs(w[l]) > abs(w[big]):
            big = l
    q[big] += one - sum(q)
    return q, big


def weight_entry(kernel, M, ph, P, W):
    # (golden evaluates the Lagrange weights in double: they are dyadic with few bits, so exact,
    # ties included; 1/M of the box is not, but M w 2^W is far from a tie for M = 3, 4, 5)
    w = exact_weights(kernel, M, ph, P)
    r, big = quantise(w, W, False)
    t, _ = quantise(w, W, True)
    e = {"kernel": kernel, "M": M, "W": W, "exact": [frac_str(x) for x in w], "rounded": r, "truncated": t,
         "residual_tap": big}
    if kernel != "box":
        e["P"] = P
        e["phase"] = ph
    return e


def derive_weights():
    entries = []
    kernels = (("nearest", 1), ("lagrange2", 2), ("lagrange3", 3))
    for W in (10, 8):
        for kernel, M in kernels:
            for ph in range(16):
                entries.append(weight_entry(kernel, M, ph, 4, W))
            for ph in (0, 1, 127, 128, 129, 255):
                entries.append(weight_entry(kernel, M, ph, 8, W))
        for M in (3, 4, 5):
            entries.append(weight_entry("box", M, 0, 0, W))
    for e in entries:
        assert sum(e["rounded"]) == 1 << e["W"] and sum(e["truncated"]) == 1 << e["W"]

    # Bias: over all 256 phases (P = 8), the mean error (LSBs of 2^-W) of the taps that do not take
    # the residual. lagrange2 needs W < P (for W >= P its weights are exact).
    bias = []
    for kernel, M, Ws in (("lagrange2", 2, (2, 3, 4)), ("lagrange3", 3, (6, 8, 10))):
        for W in Ws:
            er, et, n = Fr(0), Fr(0), 0
            for ph in range(256):
                w = exact_weights(kernel, M, ph, 8)
                r, big = quantise(w, W, False)
                t, big_t = quantise(w, W, True)
                assert big == big_t
                for l in range(M):
                    if l == big:
                        continue
                    er += r[l] - w[l] * (1 << W)
                    et += t[l] - w[l] * (1 << W)
                    n += 1
            bias.append({"kernel": kernel, "M": M, "P": 8, "W": W, "taps_counted": n,
                         "mean_error_rounded": float(er / n), "mean_error_truncated": float(et / n),
                         "mean_error_rounded_exact": frac_str(er / n),
                         "mean_error_truncated_exact": frac_str(et / n)})
    for b in bias:
        assert abs(b["mean_error_rounded"]) < 0.1 and b["mean_error_truncated"] < -0.3, b
    return {"entries": entries, "bias": bias}


# ---------------------------------------------------------------- 3. compositing

def R(x, n, nearest):
    return floor(Fr(x + (1 << (n - 1)), 1 << n)) if nearest else floor(Fr(x, 1 << n))


def composite(acc, e, L, A, C, nearest):
    """t = R((2^A - acc_a) a, L); acc_a = min(acc_a + t, 2^A); acc_c = min(acc_c + R(t c, A + L - C), 2^C)."""
    a, rgb = acc
    t = R(((1 << A) - a) * e[3], L, nearest)
    a2 = min(a + t, 1 << A)
    rgb2 = [min(rgb[ch] + R(t * e[ch], A + L - C, nearest), 1 << C) for ch in range(3)]
    sat = [rgb[ch] + R(t * e[ch], A + L - C, nearest) > (1 << C) for ch in range(3)]
    return (a2, rgb2), t, any(sat)


def piecewise(points, s):
    """The transfer function's piecewise-linear rule, clamped at both ends (exact)."""
    if s <= points[0][0]:
        return points[0][1]
    if s >= points[-1][0]:
        return points[-1][1]
    for (s0, v0), (s1, v1) in zip(points, points[1:]):
        if s0 <= s < s1:
            return v0 + (v1 - v0) * Fr(s - s0, s1 - s0)
    raise AssertionError


# Breakpoints (scalar, (r, g, b, alpha) as Q1.L numerators) of each format's transfer function.
# Scalars between breakpoints are interpolated (linearly, per channel).
TF_POINTS = {
    12: [(0, (4095, 1234, 77, 0)),          # zero alpha
         (40, (3001, 2047, 513, 1365)),
         (80, (1, 4096, 2731, 2049)),
         (120, (4096, 4096, 4096, 3)),      # white, a very small alpha
         (140, (4096, 4096, 4096, 657)),    # white
         (160, (2500, 100, 3333, 4096)),    # opaque
         (200, (777, 3999, 1025, 1023)),
         (255, (4096, 0, 2048, 4095))],
    8: [(0, (255, 77, 3, 0)),               # zero alpha
        (40, (187, 127, 33, 85)),
        (80, (1, 256, 171, 129)),
        (120, (256, 256, 256, 3)),          # white, a very small alpha
        (140, (256, 256, 256, 43)),         # white
        (160, (156, 6, 208, 256)),          # opaque
        (200, (49, 250, 64, 63)),
        (255, (256, 256, 256, 256))],       # white, opaque
}

SEQUENCES = [
    ("partial, partial, opaque (saturates alpha), then one more", [40, 80, 160, 200]),
    ("zero alpha first and in between, an interpolated entry", [0, 120, 0, 93, 255]),
    ("six samples of small and middling alphas", [120, 200, 120, 40, 93, 200]),
    ("white samples, then the top entry (white and opaque at L = 8, where the colour saturates)",
     [120, 140, 140, 130, 255]),
]

FORMATS = [(12, 16, 16), (8, 12, 10)]


def derive_compositing():
    out = []
    for L, A, C in FORMATS:
        pts = TF_POINTS[L]
        one = Fr(1 << L)
        tf = {"opacity": [[s, Fr(v[3]) / one] for s, v in pts],
              "color": [[s, [Fr(v[ch]) / one for ch in range(3)]] for s, v in pts]}
        used = sorted({s for _, seq in SEQUENCES for s in seq})
        lut = {}
        for s in used:  # entry idx = scalar idx (voxel_bits = lut_index = 8): llround(clamp(tf(s)) 2^L)
            a = piecewise([(p, v) for p, v in tf["opacity"]], s)
            rgb = [piecewise([(p, v[ch]) for p, v in tf["color"]], s) for ch in range(3)]
            vals = [min(max(x, Fr(0)), Fr(1)) * one for x in rgb + [a]]
            lut[s] = [checked_round(x, "LUT(L=%d)[%d]" % (L, s)) for x in vals]
        fmt = {"L": L, "A": A, "C": C,
               "transfer_function": {"opacity": [[s, v[3]] for s, v in pts],
                                     "color": [[s, list(v[:3])] for s, v in pts],
                                     "note": "values are numerators of 2^-L"},
               "lut": [{"index": s, "rgba": lut[s]} for s in used], "sequences": []}
        for what, seq in SEQUENCES:
            sq = {"what": what, "samples": seq}
            for mode in ("nearest", "truncate"):
                acc = (0, [0, 0, 0])
                steps = []
                for s in seq:
                    acc, t, sat = composite(acc, lut[s], L, A, C, mode == "nearest")
                    steps.append({"sample": s, "t": t, "a": acc[0], "rgb": list(acc[1]), "color_saturated": sat})
                sq[mode] = steps
            sq["modes_differ"] = sq["nearest"] != sq["truncate"]
            fmt["sequences"].append(sq)
        out.append(fmt)
    # the properties the vectors are chosen for
    for fmt in out:
        one_a = 1 << fmt["A"]
        for sq in fmt["sequences"]:
            assert sq["modes_differ"], sq["what"]
        first = fmt["sequences"][0]
        assert all(st["a"] == one_a for st in first["nearest"][2:]), "the opaque sample saturates alpha"
        assert all(st["a"] == one_a for st in first["truncate"][2:])
    assert any(st["color_saturated"] for st in out[1]["sequences"][3]["nearest"]), \
        "the white sequence reaches the colour saturation at (8, 12, 10)"
    return {"formats": out, "voxel_bits": 8, "lut_index_bits": 8}


# ---------------------------------------------------------------- output

def write(name, data):
    d = os.path.join(ROOT, "vectors", name)
    os.makedirs(d, exist_ok=True)
    p = os.path.join(d, "expected.json")
    with open(p, "w") as f:
        json.dump(data, f, sort_keys=True, indent=1)
        f.write("\n")
    return p


def main():
    dda, weights, comp = derive_dda(), derive_weights(), derive_compositing()
    n_slots = sum(len(s["slots_i"]) + len(s["slots_j"]) for s in dda["slices"]) + len(dda["corners"])
    n_w = len(weights["entries"])
    n_c = sum(len(sq[m]) for f in comp["formats"] for sq in f["sequences"] for m in ("nearest", "truncate"))
    for name, data in (("dda", dda), ("weights", weights), ("compositing", comp)):
        print("wrote", os.path.relpath(write(name, data), ROOT))
    print("dda: %d slice records, %d slot vectors (incl. %d corners); weights: %d entries, %d bias rows; "
          "compositing: %d accumulator steps" % (len(dda["slices"]), n_slots, len(dda["corners"]), n_w,
                                               len(weights["bias"]), n_c))


if __name__ == "__main__":
    main()
