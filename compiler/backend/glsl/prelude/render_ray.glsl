// Primary rays and the stackless interval bisection (docs/rendering.md).
// Uses the generated F_interval and the baked constants B_LO, B_HI.

//@ fn camera_dir
// Pixel (i, j from the top) looks through ((2(i+.5)/W - 1) tan W/H, (1 - 2(j+.5)/H) tan);
// gl_FragCoord counts from the bottom, so both reduce to 2 FragCoord / size - 1.
// Orthographic (u_ortho_half_width > 0): parallel rays along forward, from the
// image-plane point through the eye; perspective: every ray starts at the eye.
vec3 camera_origin() {
  vec2 q = (2.0 * gl_FragCoord.xy / u_resolution - 1.0) * u_ortho_half_width;
  return u_eye + q.x * u_right + (q.y * (u_resolution.y / u_resolution.x)) * u_up;
}
vec3 camera_dir() {
  if (u_ortho_half_width > 0.0) return u_forward;
  vec2 q = 2.0 * gl_FragCoord.xy / u_resolution - 1.0;
  float px = q.x * u_tan_half_fov * (u_resolution.x / u_resolution.y);
  float py = q.y * u_tan_half_fov;
  return normalize(u_forward + px * u_right + py * u_up);
}

//@ fn ray_box requires base
// Slab test against the bounds: [t0, t1] with t0 >= tmin, false when empty.
bool ray_box(vec3 o, vec3 d, float tmin, out float t0, out float t1) {
  t0 = tmin;
  t1 = INF;
  for (int i = 0; i < 3; i++) {
    if (d[i] == 0.0) {
      if (o[i] < B_LO[i] || o[i] > B_HI[i]) return false;
      continue;
    }
    float a = (B_LO[i] - o[i]) / d[i], b = (B_HI[i] - o[i]) / d[i];
    t0 = max(t0, min(a, b));
    t1 = min(t1, max(a, b));
  }
  return t0 <= t1;
}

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

//@ fn cast_ray requires ray_box ray_axis
struct Hit {
  bool hit;
  float t;    // along the unit ray; INF for a miss
  int steps;  // interval evaluations; negative when the cap answered
};
// End of segment k of 2^depth equal parts of [t0, t1]: a function of
// k / 2^depth alone, so siblings share their end exactly (no gaps).
float seg_end(float t0, float t1, uint k, int depth) {
  float q = float(k) * exp2(-float(depth));
  return q >= 1.0 ? t1 : t0 + (t1 - t0) * q;
}
// Depth-first, near half first; the path is k at `depth` (down: k*2, far
// sibling: k+1, back up: k/2 while odd). A segment is dropped only when F
// certainly excludes 0 (or is empty); a NaN bound keeps it.
// The loop is the only one per step, and a miss returns from inside it: the
// code after it runs only for the cap, u_max_steps, or for a driver's own
// loop limit, which ends a loop early as if its condition had failed
// (llvmpipe allows 65535 iterations of all loops together, per fragment
// group). Either way a conservative hit, never a silent miss.
Hit cast_ray(vec3 o, vec3 d, float tmin, float eps) {
  Hit h = Hit(false, INF, 0);
  float t0, t1;
  if (!ray_box(o, d, tmin, t0, t1)) return h;
  uint k = 0u;
  int depth = 0;
  int steps = 0;
  while (steps < u_max_steps) {
    float a = seg_end(t0, t1, k, depth), b = seg_end(t0, t1, k + 1u, depth);
    steps++;
    vec2 T = vec2(min(a, b), max(a, b));
    vec2 F = F_interval(ray_axis(o.x, d.x, T), ray_axis(o.y, d.y, T), ray_axis(o.z, d.z, T));
    if ((F.x <= 0.0 && 0.0 <= F.y) || isnan(F.x) || isnan(F.y)) {
      float m = seg_end(t0, t1, 2u * k + 1u, depth + 1);
      if (b - a <= eps || m <= T.x || m >= T.y || depth >= 30) {
        h.hit = true;
        h.t = 0.5 * (a + b);
        h.steps = steps;
        return h;
      }
      k *= 2u;
      depth++;
      continue;
    }
    int up = findLSB(~k);  // the trailing ones of k: levels done, no inner loop
    k >>= uint(up);
    depth -= up;
    if (depth == 0) {
      h.steps = steps;
      return h;
    }
    k += 1u;
  }
  h.hit = true;
  h.t = 0.5 * (seg_end(t0, t1, k, depth) + seg_end(t0, t1, k + 1u, depth));
  h.steps = -max(steps, 1);
  return h;
}
