// Elementary functions over intervals. GLSL promises (GL 4.5 / VK-GL-CTS):
// exp (3 + 2|x|) ulp, log 3 ulp (absolute 2^-21 on [0.5, 2]), sin/cos
// absolute 2^-11 on [-pi, pi]; each is doubled for a binade edge. Known
// ranges are applied after widening: they keep signs right.

//@ fn iexp requires ia_step
int ia_exp_steps(float x) { return 2 * (3 + 2 * int(ceil(min(abs(x), 200.0)))) + 1; }
vec2 iexp(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float lo = max(ia_dn(exp(x.x), ia_exp_steps(x.x)), 0.0);
  float hi = ia_up(exp(x.y), ia_exp_steps(x.y));
  if (x.x >= 0.0) lo = max(lo, 1.0);
  if (x.y <= 0.0) hi = min(hi, 1.0);
  return vec2(lo, hi);
}

//@ fn ilog requires ia_step
// Set-based: points x <= 0 are dropped.
float ia_log_err() { return IA_OUTWARD ? 4.76837158e-7 : 0.0; }  // 2^-21
vec2 ilog(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x) || x.y <= 0.0) return EMPTY;
  float lo = x.x <= 0.0 ? -INF : ia_dn(log(x.x) - ia_log_err(), 6);
  float hi = ia_up(log(x.y) + ia_log_err(), 6);
  if (x.x >= 1.0) lo = max(lo, 0.0);
  if (x.y <= 1.0) hi = min(hi, 0.0);
  return vec2(lo, hi);
}

//@ fn ipow requires iexp ilog imul
// x^y = exp(y log x) on x > 0 (and x = 0 with y > 0): y log x is bilinear, so
// the interval product of Y and log X is its exact range over the box.
vec2 ipow(vec2 x, vec2 y) {
  x = ia_ftz(x);
  y = ia_ftz(y);
  if (ia_empty(x) || ia_empty(y) || x.y < 0.0) return EMPTY;
  if (x.y == 0.0) return y.y > 0.0 ? vec2(0.0) : EMPTY;
  return iexp(imul(y, ilog(x)));
}

//@ fn icbrt requires ia_step pcbrt
// No cbrt in GLSL: a candidate from pow, certified by cubing with outward
// steps (c^3 <= v proves c <= cbrt v), else the bound |cbrt v| <= max(|v|, 1).
float ia_cube_up(float c) {
  precise float s = c * c;
  if (c >= 0.0) { precise float p = ia_up(s, 2) * c; return ia_up(p, 2); }
  precise float q = max(ia_dn(s, 2), 0.0) * -c;
  return -max(ia_dn(q, 2), 0.0);
}
float ia_cbrt_dn(float v) {
  if (v == 0.0 || isinf(v)) return v;
  float c = ia_dn(pcbrt(v), 4);  // three tries, unrolled: no loop (see cast_ray)
  if (ia_cube_up(c) <= v) return c;
  c = ia_dn(c, 64);
  if (ia_cube_up(c) <= v) return c;
  c = ia_dn(c, 1024);
  if (ia_cube_up(c) <= v) return c;
  return v > 0.0 ? 0.0 : min(v, -1.0);
}
vec2 icbrt(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  if (!IA_OUTWARD) return vec2(pcbrt(x.x), pcbrt(x.y));
  return vec2(ia_cbrt_dn(x.x), -ia_cbrt_dn(-x.y));
}

//@ fn ia_sincos requires ia_step
// sin (phase 0) or cos (phase 1) at v with its absolute error bound e. The
// spec's 2^-11 holds on [-pi, pi] only, so larger |v| is reduced by 2pi here;
// the reduction error is below 2^-17 + |v| 2^-19 (float 2pi, k 2pi, the subtractions).
float ia_sc_at(float v, int phase, out float e) {
  float r = v;
  e = 4.8828125e-4;  // 2^-11
  if (abs(v) > 3.14159250) {
    float k = floor(v * 0.159154937 + 0.5);
    r = v - k * 6.28318548;
    r -= r > 3.14159250 ? 6.28318548 : (r < -3.14159250 ? -6.28318548 : 0.0);
    e += 7.62939453e-6 + abs(v) * 1.90734863e-6;
  }
  e = IA_OUTWARD ? e : 0.0;
  return phase == 0 ? sin(r) : cos(r);
}
// Endpoint values plus every extremum k pi/2 (k from the outward-rounded
// quarter-period indices x 2/pi) inside X; full range for wide or huge X.
vec2 ia_sincos(vec2 x, int phase) {
  if (ia_empty(x)) return x;
  if (!(x.y - x.x < 6.25) || !(max(-x.x, x.y) <= 65536.0)) return vec2(-1.0, 1.0);
  float ea, eb;
  float fa = ia_sc_at(x.x, phase, ea);
  float fb = ia_sc_at(x.y, phase, eb);
  float lo = ia_dn(min(fa - ea, fb - eb), 1), hi = ia_up(max(fa + ea, fb + eb), 1);
  int k0 = int(ceil(ia_dn(x.x * 0.636619747, 4)));
  int k1 = int(floor(ia_up(x.y * 0.636619747, 4)));
  int kmax = (1 - phase) & 3, kmin = (3 - phase) & 3;  // sin peaks at k = 1 mod 4, cos at 0
  if (k1 >= k0 + ((kmax - k0) & 3)) hi = 1.0;
  if (k1 >= k0 + ((kmin - k0) & 3)) lo = -1.0;
  if (phase == 0 && x.x >= 0.0 && x.y <= 3.0) { lo = max(lo, 0.0); hi = min(hi, x.y); }  // 0 <= sin x <= x
  if (phase == 0 && x.y <= 0.0 && x.x >= -3.0) { hi = min(hi, 0.0); lo = max(lo, x.x); }
  return clamp(vec2(lo, hi), -1.0, 1.0);
}

//@ fn isin requires ia_sincos
vec2 isin(vec2 x) { return ia_sincos(ia_ftz(x), 0); }

//@ fn icos requires ia_sincos
vec2 icos(vec2 x) { return ia_sincos(ia_ftz(x), 1); }

//@ fn itan requires isin icos idiv
// tan = sin / cos pointwise, so the quotient of the enclosures encloses it
// (set-based division drops the poles); not tight, but GLSL's tan has no bound.
vec2 itan(vec2 x) { return idiv(isin(x), icos(x)); }

//@ fn iatan2 requires ia_step
// atan2(y, x) over a box, range (-pi, pi], the origin dropped (IEEE 1788).
// GLSL atan has no GL bound; 4096 ulp (Vulkan) of |r| <= pi is under 2^-10: 2^-9 here.
float ia_at2(float y, float x, bool up) {
  float e = IA_OUTWARD ? 1.953125e-3 : 0.0;
  float r = atan(y, x);
  return up ? ia_up(r + e, 1) : ia_dn(r - e, 1);
}
vec2 iatan2(vec2 y, vec2 x) {
  y = ia_ftz(y);
  x = ia_ftz(x);
  if (ia_empty(x) || ia_empty(y)) return EMPTY;
  const float ph = 3.14159274, pl = 3.14159250;  // floats around pi
  vec2 full = vec2(-ph, ph);
  if (x.x == 0.0 && x.y == 0.0 && y.x == 0.0 && y.y == 0.0) return EMPTY;
  bool y0 = y.x <= 0.0 && 0.0 <= y.y;
  if (y0 && x.x <= 0.0 && 0.0 <= x.y) {
    if (x.x < 0.0) return full;
    return vec2(y.x < 0.0 ? -ph * 0.5 : 0.0, y.y > 0.0 ? ph * 0.5 : 0.0);
  }
  if (y0 && x.y < 0.0) {
    if (y.x < 0.0) return full;
    return vec2(max(ia_at2(y.y, x.y, false), -ph), ph);
  }
  float lo = min(min(ia_at2(y.x, x.x, false), ia_at2(y.x, x.y, false)),
                 min(ia_at2(y.y, x.x, false), ia_at2(y.y, x.y, false)));
  float hi = max(max(ia_at2(y.x, x.x, true), ia_at2(y.x, x.y, true)),
                 max(ia_at2(y.y, x.x, true), ia_at2(y.y, x.y, true)));
  if (y.x >= 0.0) lo = max(lo, 0.0);
  if (y.y <= 0.0) hi = min(hi, 0.0);
  if (x.x >= 0.0) { lo = max(lo, -ph * 0.5); hi = min(hi, ph * 0.5); }
  if (x.y <= 0.0 && y.x >= 0.0) lo = max(lo, pl * 0.5);
  if (x.y <= 0.0 && y.y <= 0.0) hi = min(hi, -pl * 0.5);
  return vec2(max(lo, -ph), min(hi, ph));
}
