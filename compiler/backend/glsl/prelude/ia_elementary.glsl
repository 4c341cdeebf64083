// Elementary functions over intervals. exp, log, sin and cos take the point
// enclosures of ia_transcendental.glsl (a few ulps, proven in
// docs/glsl-backend.md); outside their ranges, and for the rest, the GLSL
// built-ins with what GL 4.5 / VK-GL-CTS promise: exp (3 + 2|x|) ulp, log
// 3 ulp (absolute 2^-21 on [0.5, 2]); each is doubled for a binade edge.
// Known ranges are applied after widening: they keep signs right.

//@ fn iexp requires ia_step ia_exp_point
int ia_exp_steps(float x) { return 2 * (3 + 2 * int(ceil(min(abs(x), 200.0)))) + 1; }
float ia_exp_bound(float v, bool up) {
  vec2 r;
  if (ia_exp_point(v, r)) return up ? r.y : r.x;
  return up ? ia_up(exp(v), ia_exp_steps(v)) : ia_dn(exp(v), ia_exp_steps(v));
}
vec2 iexp(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float lo = max(ia_exp_bound(x.x, false), 0.0);
  float hi = ia_exp_bound(x.y, true);
  if (x.x >= 0.0) lo = max(lo, 1.0);
  if (x.y <= 0.0) hi = min(hi, 1.0);
  return vec2(lo, hi);
}

//@ fn ilog requires ia_step ia_log_point
// Set-based: points x <= 0 are dropped. Below FLT_MIN (denormals) the built-in.
float ia_log_err() { return IA_OUTWARD ? 4.76837158e-7 : 0.0; }  // 2^-21
float ia_log_bound(float v, bool up) {
  vec2 r;
  if (ia_log_point(v, r)) return up ? r.y : r.x;
  return up ? ia_up(log(v) + ia_log_err(), 6) : ia_dn(log(v) - ia_log_err(), 6);
}
vec2 ilog(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x) || x.y <= 0.0) return EMPTY;
  float lo = x.x <= 0.0 ? -INF : ia_log_bound(x.x, false);
  float hi = ia_log_bound(x.y, true);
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

//@ fn ia_sincos requires ia_step ia_sc_reduce ia_sc_point
// Endpoint values plus every extremum j pi/2 inside X: j from the endpoints'
// reductions, k_a + 1 when x.x is surely past k_a pi/2 (r_a > its error), up
// to k_b - 1 when x.y is surely before k_b pi/2. Full range for wide X or
// beyond the reduction's |x| <= 12800.
vec2 ia_sincos(vec2 x, int phase) {
  if (ia_empty(x)) return x;
  if (!(x.y - x.x < 6.25) || !(max(-x.x, x.y) <= 12800.0)) return vec2(-1.0, 1.0);
  float ka, kb, ea, eb;
  float ra = ia_sc_reduce(x.x, ka, ea), rb = ia_sc_reduce(x.y, kb, eb);
  vec2 fa = ia_sc_point(ka, ra, ea, phase), fb = ia_sc_point(kb, rb, eb, phase);
  float lo = min(fa.x, fb.x), hi = max(fa.y, fb.y);
  int k0 = int(ka) + (ra > ea ? 1 : 0);
  int k1 = int(kb) - (rb < -eb ? 1 : 0);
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

//@ fn ia_arc requires ia_step
// asin, acos, atan (docs/interval.md, "Math builtins"): the built-ins, with
// the absolute allowance of iatan2 (4096 ulp of |r| <= pi is under 2^-10:
// 2^-9 here). Each is monotone, so the range is its value at the ends.
#define IA_HALF_PI_UP intBitsToFloat(0x3fc90fdb)  // the float above pi/2
float ia_arc_bound(float r, bool up) {
  float e = IA_OUTWARD ? 1.953125e-3 : 0.0;
  return up ? ia_up(r + e, 1) : ia_dn(r - e, 1);
}

//@ fn iasin requires ia_arc
// Set-based on [-1, 1] (as isqrt, ilog); asin x >= x on x >= 0 keeps 0 tight.
vec2 iasin(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x) || x.y < -1.0 || x.x > 1.0) return EMPTY;
  float a = max(x.x, -1.0), b = min(x.y, 1.0);
  float lo = ia_arc_bound(asin(a), false), hi = ia_arc_bound(asin(b), true);
  if (a >= 0.0) lo = max(lo, a);
  if (b <= 0.0) hi = min(hi, b);
  return vec2(max(lo, -IA_HALF_PI_UP), min(hi, IA_HALF_PI_UP));
}

//@ fn iacos requires ia_arc
vec2 iacos(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x) || x.y < -1.0 || x.x > 1.0) return EMPTY;
  float a = max(x.x, -1.0), b = min(x.y, 1.0);
  float lo = b == 1.0 ? 0.0 : ia_arc_bound(acos(b), false);
  float hi = ia_arc_bound(acos(a), true);
  return vec2(max(lo, 0.0), min(hi, 2.0 * IA_HALF_PI_UP));
}

//@ fn iatan requires ia_arc
vec2 iatan(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float lo = ia_arc_bound(atan(x.x), false), hi = ia_arc_bound(atan(x.y), true);
  if (x.x >= 0.0) { lo = max(lo, 0.0); hi = min(hi, x.y); }  // 0 <= atan x <= x
  if (x.y <= 0.0) { hi = min(hi, 0.0); lo = max(lo, x.x); }
  return vec2(max(lo, -IA_HALF_PI_UP), min(hi, IA_HALF_PI_UP));
}

//@ fn ia_exps requires iexp iadd isub imul
// exp(v) and exp(-v) enclosed by iexp (proven, docs/glsl-backend.md): the
// hyperbolic functions are built from them, not from GLSL's sinh/cosh/tanh,
// whose precision GL only "inherits" from an exp formula.
vec2 ia_sinh_at(float v) { return imul(isub(iexp(vec2(v)), iexp(vec2(-v))), vec2(0.5)); }
vec2 ia_cosh_at(float v) { return imul(iadd(iexp(vec2(v)), iexp(vec2(-v))), vec2(0.5)); }

//@ fn isinh requires ia_exps
// Non-decreasing; sinh x >= x on x >= 0 keeps 0 (and the small x) tight.
vec2 isinh(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float lo = ia_sinh_at(x.x).x, hi = ia_sinh_at(x.y).y;
  if (x.x >= 0.0) lo = max(lo, x.x);
  if (x.y <= 0.0) hi = min(hi, x.y);
  return vec2(lo, hi);
}

//@ fn icosh requires ia_exps
// Even, growing with |x|: from the smallest and largest magnitude; >= 1.
vec2 icosh(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float m = x.x >= 0.0 ? x.x : (x.y <= 0.0 ? -x.y : 0.0), g = max(-x.x, x.y);
  return vec2(max(ia_cosh_at(m).x, 1.0), ia_cosh_at(g).y);
}

//@ fn itanh requires iexp iadd isub idiv
// tanh v = 1 - 2 / (exp(2 v) + 1), one use of exp per end (2 v is exact or
// overflows to inf, where the quotient is 0); in [-1, 1], |tanh x| <= |x|.
vec2 ia_tanh_at(float v) { return isub(vec2(1.0), idiv(vec2(2.0), iadd(iexp(vec2(2.0 * v)), vec2(1.0)))); }
vec2 itanh(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float lo = ia_tanh_at(x.x).x, hi = ia_tanh_at(x.y).y;
  if (x.x >= 0.0) { lo = max(lo, 0.0); hi = min(hi, x.y); }
  if (x.y <= 0.0) { hi = min(hi, 0.0); lo = max(lo, x.x); }
  return clamp(vec2(lo, hi), -1.0, 1.0);
}

//@ fn ilog10 requires ilog imul
// log10 x = log x * (1 / ln 10), with the floats around 1 / ln 10.
vec2 ilog10(vec2 x) { return imul(ilog(x), vec2(intBitsToFloat(0x3ede5bd8), intBitsToFloat(0x3ede5bd9))); }
