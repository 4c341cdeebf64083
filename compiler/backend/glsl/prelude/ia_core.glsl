// Interval core: representation, outward steps, + - * / sqr sqrt pown.
// An interval is vec2(lo, hi); empty is (+inf, -inf) and propagates; NaN
// never appears in a result bound (a NaN bound steps to the outward infinity).
// `//@ fn NAME requires ...` opens a section; the backend emits only the
// sections the generated code calls, with what they require.

//@ fn base
#define INF uintBitsToFloat(0x7f800000u)
#define EMPTY vec2(INF, -INF)
#define ENTIRE vec2(-INF, INF)
#define IA_BIG intBitsToFloat(0x7e800000)
#define IA_FLT_MIN intBitsToFloat(0x00800000)
bool ia_empty(vec2 a) { return !(a.x <= a.y); }
// Denormal bounds widened outward into the flush-to-zero set (lo: 0 or
// -FLT_MIN, hi: FLT_MIN or -0). llvmpipe and many GPUs read a denormal
// operand as 0, which moves such a bound inward by up to FLT_MIN: in a sum
// with FLT_MIN, a product with 2^100, a comparison, min, floor or sign.
// Every op applies this to its operands first; steps never make denormals.
vec2 ia_ftz(vec2 a) {
  ivec2 b = floatBitsToInt(a);
  ivec2 m = b & 0x7fffffff;
  if (m.x != 0 && m.x < 0x00800000) a.x = b.x < 0 ? -IA_FLT_MIN : 0.0;
  if (m.y != 0 && m.y < 0x00800000) a.y = b.y < 0 ? -0.0 : IA_FLT_MIN;
  return a;
}

//@ fn ia_step requires base
// Monotone integer key: consecutive floats have consecutive keys; both zeros
// and the denormals (flushed to zero on llvmpipe) are key 0.
int ia_key(float x) {
  int b = floatBitsToInt(x);
  int m = b & 0x7fffffff;
  m = m < 0x00800000 ? 0 : m;
  return b < 0 ? -m : m;
}
float ia_from_key(int k) { return k < 0 ? -intBitsToFloat(-k) : intBitsToFloat(k); }
// x moved up by n >= 1 floats of the flush-to-zero set: the step above 0 is
// FLT_MIN, a key among the negative denormals becomes 0; saturates at +inf.
float ia_up(float x, int n) {
  if (!IA_OUTWARD) return x;
  if (isnan(x)) return INF;
  int k = ia_key(x);
  int r = k == 0 ? 0x00800000 + (n - 1) : k + n;
  r = (k < 0 && r > -0x00800000) ? 0 : r;
  return ia_from_key(min(r, 0x7f800000));
}
float ia_dn(float x, int n) { return -ia_up(-x, n); }
// Bound r of a sum a + b: exact when the operands cancel, else 2 steps
// (GLSL + is < 1 ulp, not correctly rounded; 2 steps cover a binade edge).
float ia_sum_dn(float r, float a, float b) { return a == -b ? 0.0 : ia_dn(r, 2); }
float ia_sum_up(float r, float a, float b) { return a == -b ? 0.0 : ia_up(r, 2); }

//@ fn ihull requires base
vec2 ihull(vec2 a, vec2 b) {
  a = ia_ftz(a);
  b = ia_ftz(b);
  return vec2(min(a.x, b.x), max(a.y, b.y));
}

//@ fn ineg requires base
vec2 ineg(vec2 a) { return ia_empty(a) ? a : vec2(-a.y, -a.x); }

//@ fn iadd requires ia_step
vec2 iadd(vec2 a, vec2 b) {
  a = ia_ftz(a);
  b = ia_ftz(b);
  if (ia_empty(a) || ia_empty(b)) return EMPTY;
  precise float lo = a.x + b.x;
  precise float hi = a.y + b.y;
  return vec2(ia_sum_dn(lo, a.x, b.x), ia_sum_up(hi, a.y, b.y));
}

//@ fn isub requires ia_step
vec2 isub(vec2 a, vec2 b) {
  a = ia_ftz(a);
  b = ia_ftz(b);
  if (ia_empty(a) || ia_empty(b)) return EMPTY;
  precise float lo = a.x - b.y;
  precise float hi = a.y - b.x;
  return vec2(ia_sum_dn(lo, a.x, -b.y), ia_sum_up(hi, a.y, -b.x));
}

//@ fn imul requires ia_step
// Corner products with 0 * inf = 0 (IEEE 1788); sign-definite operands give a
// sign-definite product, so 0 bounds stay tight.
vec2 imul(vec2 a, vec2 b) {
  a = ia_ftz(a);
  b = ia_ftz(b);
  if (ia_empty(a) || ia_empty(b)) return EMPTY;
  precise vec4 p = vec4(a.x * b.x, a.x * b.y, a.y * b.x, a.y * b.y);
  p = mix(p, vec4(0.0), isnan(p));
  float lo = ia_dn(min(min(p.x, p.y), min(p.z, p.w)), 2);
  float hi = ia_up(max(max(p.x, p.y), max(p.z, p.w)), 2);
  bool ap = a.x >= 0.0, an = a.y <= 0.0, bp = b.x >= 0.0, bn = b.y <= 0.0;
  bool z = (ap && an) || (bp && bn);
  if ((ap && bp) || (an && bn) || z) lo = max(lo, 0.0);
  if ((ap && bn) || (an && bp) || z) hi = min(hi, 0.0);
  return vec2(lo, hi);
}

//@ fn idiv requires ia_step
// Set-based division: divisor points 0 are dropped. GLSL / is 2.5 ulp for
// |b| in [2^-126, 2^126]: 5 steps; a divisor beyond 2^126 is clamped there and
// the result hulled with 0 (x / y lies between x / 2^126 and 0 out there).
vec2 idiv(vec2 x, vec2 y) {
  x = ia_ftz(x);
  y = ia_ftz(y);
  if (ia_empty(x) || ia_empty(y) || (y.x == 0.0 && y.y == 0.0)) return EMPTY;
  vec2 yc = clamp(y, -IA_BIG, IA_BIG);
  bool big = yc != y;
  vec2 r;
  if (y.x > 0.0 || y.y < 0.0) {
    precise vec4 q = vec4(x.x / yc.x, x.x / yc.y, x.y / yc.x, x.y / yc.y);
    q = mix(q, vec4(0.0), isnan(q));
    float lo = ia_dn(min(min(q.x, q.y), min(q.z, q.w)), 5);
    float hi = ia_up(max(max(q.x, q.y), max(q.z, q.w)), 5);
    if ((x.x >= 0.0 && y.x > 0.0) || (x.y <= 0.0 && y.y < 0.0)) lo = max(lo, 0.0);
    if ((x.x >= 0.0 && y.y < 0.0) || (x.y <= 0.0 && y.x > 0.0)) hi = min(hi, 0.0);
    r = vec2(lo, hi);
  } else if (x.x == 0.0 && x.y == 0.0) {
    return vec2(0.0);
  } else if (y.x < 0.0 && y.y > 0.0) {
    return ENTIRE;
  } else if (y.x == 0.0) {  // y in (0, y.hi]
    precise float a = x.x / yc.y;
    precise float b = x.y / yc.y;
    if (x.x >= 0.0) r = vec2(max(ia_dn(a, 5), 0.0), INF);
    else if (x.y <= 0.0) r = vec2(-INF, min(ia_up(b, 5), 0.0));
    else return ENTIRE;
  } else {  // y in [y.lo, 0)
    precise float a = x.x / yc.x;
    precise float b = x.y / yc.x;
    if (x.x >= 0.0) r = vec2(-INF, min(ia_up(a, 5), 0.0));
    else if (x.y <= 0.0) r = vec2(max(ia_dn(b, 5), 0.0), INF);
    else return ENTIRE;
  }
  return big ? vec2(min(r.x, 0.0), max(r.y, 0.0)) : r;
}

//@ fn irecip requires idiv
vec2 irecip(vec2 x) { return idiv(vec2(1.0), x); }

//@ fn isqr requires ia_step
vec2 isqr(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x)) return x;
  float m = x.x >= 0.0 ? x.x : (x.y <= 0.0 ? -x.y : 0.0);
  float M = max(-x.x, x.y);
  precise float lo = m * m;
  precise float hi = M * M;
  return vec2(max(ia_dn(lo, 2), 0.0), ia_up(hi, 2));
}

//@ fn isqrt requires ia_step
// GLSL sqrt is 1 / inversesqrt (2 ulp, then / at 2.5 ulp): under 9 ulps of
// the result, doubled for a binade edge. sqrt(0) is taken as exactly 0.
vec2 isqrt(vec2 x) {
  x = ia_ftz(x);
  if (ia_empty(x) || x.y < 0.0) return EMPTY;
  float l = max(x.x, 0.0);
  float lo = l == 0.0 ? 0.0 : max(ia_dn(sqrt(l), 20), 0.0);
  float hi = x.y == 0.0 ? 0.0 : ia_up(sqrt(x.y), 20);
  return vec2(lo, hi);
}

//@ fn ipown_chain requires ia_step
// x^n is emitted per literal n by the backend (pown.cpp: `vec2 ipown_N(vec2)`),
// square-and-multiply on magnitudes written out for that n, so no loop counts
// against a driver's loop limit (see cast_ray) and only the products n needs
// are compiled. Each product is stepped outward (toward -inf for the lower
// chain, clamped at 0): never NaN, overflow saturates.
float ia_pow_round(float p, bool up) { return up ? ia_up(p, 2) : max(ia_dn(p, 2), 0.0); }
