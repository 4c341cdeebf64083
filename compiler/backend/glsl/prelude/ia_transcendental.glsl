// Point enclosures of sin, cos, exp and log: own range reduction (Cody-Waite,
// constants exact in float) and Taylor polynomials, evaluated with `precise`
// (no contraction), each widened by its proven error bound. The proof, the
// rounding model it assumes (+ - * correctly rounded in an unknown direction,
// / 2.5 ulp) and the ranges are in docs/glsl-backend.md; the polynomial bounds
// come from scripts/transcendental_bounds.py. Decimal constants have 9
// significant digits, so each names exactly the float the proof uses.

//@ fn ia_tr_encl requires ia_step
// [p - e, p + e] for |f - p| <= e: 2 steps cover the rounding of each bound.
vec2 ia_tr_encl(float p, float e) {
  if (!IA_OUTWARD) return vec2(p);
  precise float lo = p - e;
  precise float hi = p + e;
  return vec2(ia_dn(lo, 2), ia_up(hi, 2));
}

//@ fn ia_sc_reduce requires base
// v = k pi/2 + r for |v| <= 12800, returning r; err bounds its distance from
// the exact v - k pi/2. pi/2 = 1.5703125 + 4.83751297e-4 + 7.54979013e-8 + tau:
// k C1 and k C2 are exact (8 and 11 bits, |k| < 2^13), both first
// subtractions are exact; |r| <= 0.788; err = |k| 1.1e-14 + u |r| (0 for k = 0).
float ia_sc_reduce(float v, out float k, out float err) {
  k = round(v * 0.636619747);
  precise float r = ((v - k * 1.5703125) - k * 4.83751297e-4) - k * 7.54979013e-8;
  err = k == 0.0 ? 0.0 : 1.1e-14 * abs(k) + 1.193e-7 * abs(r);
  return r;
}

//@ fn ia_sc_point requires ia_tr_encl
// sin (phase 0) or cos (phase 1) of k pi/2 + r, r from ia_sc_reduce: by
// k + phase mod 4 it is +-sin r or +-cos r, and those move by at most err.
vec2 ia_sc_point(float k, float r, float err, int phase) {
  precise float s = r * r;
  int quadrant = (int(k) + phase) & 3;
  float p, eps;
  if ((quadrant & 1) == 0) {  // sin r = r + r s (-1/3! + s (1/5! + s (-1/7! + s / 9!)))
    precise float q = -0.166666672 + s * (8.33333377e-3 + s * (-1.98412701e-4 + s * 2.7557319e-6));
    precise float t = (r * s) * q;
    precise float ps = r + t;
    p = ps;
    eps = 1.9e-7;  // 1.581 u
  } else {  // cos r = 1 + s (-1/2 + s (1/4! + s (-1/6! + s (1/8! - s / 10!))))
    precise float q =
        -0.5 + s * (4.16666679e-2 + s * (-1.38888892e-3 + s * (2.48015876e-5 + s * -2.755732e-7)));
    precise float pc = 1.0 + s * q;
    p = pc;
    eps = 2.8e-7;  // 2.331 u
  }
  p = quadrant >= 2 ? -p : p;
  return ia_tr_encl(p, eps * abs(p) + err);
}

//@ fn ia_exp_point requires ia_tr_encl
// exp at v in [-87, 88] (false beyond: the caller falls back). r = v - k ln2
// with ln2 = 0.693145752 + 1.42860677e-6 + tau: k C1 exact (15 bits, |k| <=
// 127), the first subtraction exact; |r| <= 0.3466; 2^k is exact and the
// product by it too (the result stays normal).
bool ia_exp_point(float v, out vec2 enc) {
  if (!(v >= -87.0 && v <= 88.0)) return false;
  float k = round(v * 1.44269502);
  precise float r = (v - k * 0.693145752) - k * 1.42860677e-6;
  precise float q = 0.5 + r * (0.166666672 + r * (4.16666679e-2 + r * (8.33333377e-3 +
                    r * (1.38888892e-3 + r * 1.98412701e-4))));
  precise float p = 1.0 + r * (1.0 + r * q);
  precise float scaled = p * intBitsToFloat((int(k) + 127) << 23);
  enc = ia_tr_encl(scaled, 2.92e-7 * scaled);  // 2.094 u polynomial + the reduction
  return true;
}

//@ fn ia_log_point requires ia_tr_encl
// log at normal v > 0 (false otherwise). v = 2^e m, m in (sqrt(1/2), sqrt 2]
// from the bits; f = m - 1 exact; log m = 2 atanh(f / (2 + f)) by its series
// to s^9; log v = e C1 + (e C2 + log m) with e C1 exact (|e| <= 128).
bool ia_log_point(float v, out vec2 enc) {
  if (!(v >= 1.17549435e-38 && v <= 3.40282347e38)) return false;
  int b = floatBitsToInt(v);
  int e = (b >> 23) - 127;
  float m = intBitsToFloat((b & 0x007fffff) | 0x3f800000);
  if (m > 1.41421354) {
    m = intBitsToFloat((b & 0x007fffff) | 0x3f000000);  // m / 2
    e += 1;
  }
  precise float f = m - 1.0;
  precise float s = f / (2.0 + f);
  precise float z = s * s;
  precise float q = 0.333333343 + z * (0.200000003 + z * (0.142857149 + z * 0.111111112));
  precise float ps = s + (s * z) * q;
  float p = 2.0 * ps;
  float err = 5.9e-7 * abs(p);  // 4.888 u
  if (e != 0) {
    float ef = float(e);
    precise float w = ef * 1.42860677e-6 + p;
    precise float total = ef * 0.693145752 + w;
    err += 1.193e-7 * (abs(w) + abs(total)) + 2.3e-13 * abs(ef);
    p = total;
  }
  enc = ia_tr_encl(p, err);
  return true;
}
