// Shadows: an any-hit ray toward the light (docs/rendering.md).

//@ fn vis_shadow requires cast_ray light_dir
// From p + 2 shadow_eps n toward L (off the surface by more than the coarse
// segments, so they do not enclose the surface the ray leaves); the first
// segment that may hold the surface before the ray leaves the bounds shadows
// p (a capped ray counts as a hit).
float vis_at(vec3 p, vec3 n) {
  Hit h = cast_ray(p + 2.0 * u_shadow_eps * n, light_dir(), 0.0, u_shadow_eps);
  return h.hit ? 0.0 : 1.0;
}
