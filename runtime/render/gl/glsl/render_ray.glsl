// The stackless interval bisection along one ray (docs/rendering.md). Uses
// from the backend's scene part: F_interval, ray_axis, INF, B_LO, B_HI and
// the uniform u_max_steps (docs/glsl-interface.md).

// Slab test against the bounds: [t0, t1] with t0 >= tmin, false when empty;
// face: the outward normal of the face entered at t0 (the first axis whose
// entry is latest), zero when the ray starts inside (t0 = tmin).
bool ray_box(vec3 o, vec3 d, float tmin, out float t0, out float t1, out vec3 face) {
  t0 = tmin;
  t1 = INF;
  face = vec3(0.0);
  for (int i = 0; i < 3; i++) {
    if (d[i] == 0.0) {
      if (o[i] < B_LO[i] || o[i] > B_HI[i]) return false;
      continue;
    }
    float a = (B_LO[i] - o[i]) / d[i], b = (B_HI[i] - o[i]) / d[i];
    if (min(a, b) > t0) {
      t0 = min(a, b);
      face = vec3(0.0);
      face[i] = d[i] > 0.0 ? -1.0 : 1.0;
    }
    t1 = min(t1, max(a, b));
  }
  return t0 <= t1;
}

struct Hit {
  bool hit;
  float t;    // along the unit ray; INF for a miss
  int steps;  // interval evaluations; negative when the cap answered
  vec3 face;  // non-zero: a cut face of the bounds, its outward normal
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
// With cut (primary rays, unless the bounds are open) a ray that enters the
// bounds by a face where F over the entry point lies below 0 hits there
// (docs/rendering.md, step 1), as the CPU renderers' cut_face.hpp decides.
Hit cast_ray(vec3 o, vec3 d, float tmin, float eps, bool cut) {
  Hit h = Hit(false, INF, 0, vec3(0.0));
  float t0, t1;
  vec3 face;
  if (!ray_box(o, d, tmin, t0, t1, face)) return h;
  uint k = 0u;
  int depth = 0;
  int steps = 0;
  // The cut face's test takes the loop's first turn, so that F_interval
  // keeps one call site (llvmpipe inlines the field at each); it is not a
  // step of the bisection (the CPU renderers do not count it either).
  bool entry = cut && face != vec3(0.0);
  while (steps < u_max_steps) {
    float a = seg_end(t0, t1, k, depth), b = seg_end(t0, t1, k + 1u, depth);
    vec2 T = entry ? vec2(t0, t0) : vec2(min(a, b), max(a, b));
    vec2 F = F_interval(ray_axis(o.x, d.x, T), ray_axis(o.y, d.y, T), ray_axis(o.z, d.z, T));
    if (entry) {
      entry = false;
      if (F.x <= F.y && F.y < 0.0) {  // not empty (lo > hi), not NaN, below 0
        h.hit = true;
        h.t = t0;
        h.steps = 1;
        h.face = face;
        return h;
      }
      continue;
    }
    steps++;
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
