// The interval enclosure of a ray segment's box, one axis at a time. The
// backend always emits it: the GL renderer's bisection (runtime/render/gl/glsl)
// calls it with F_interval (docs/glsl-interface.md).

//@ fn ray_axis requires ia_step
// o + T d over a segment T, enclosed outward (2 steps per + and *). A
// denormal o or d, which the arithmetic may read as 0, counts as the
// interval from 0 to FLT_MIN of its sign.
vec2 ray_axis(float o, float d, vec2 T) {
  vec2 O = ia_ftz(vec2(o));
  T = ia_ftz(T);
  int dm = floatBitsToInt(d) & 0x7fffffff;
  precise vec2 p = d >= 0.0 ? T * d : T.yx * d;
  if (dm != 0 && dm < 0x00800000) p = vec2(-1.0, 1.0) * (max(abs(T.x), abs(T.y)) * IA_FLT_MIN);
  precise float lo = O.x + ia_dn(p.x, 2);
  precise float hi = O.y + ia_up(p.y, 2);
  return vec2(ia_dn(lo, 2), ia_up(hi, 2));
}
