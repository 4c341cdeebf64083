// The stackless interval bisection along one ray (docs/rendering.md). Uses
// from the backend's scene part: F_interval, ray_axis, INF, B_LO, B_HI and
// the uniform u_max_steps (docs/glsl-interface.md).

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
// main calls it once (one loop serves every ray), so the field is compiled once.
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
