// Traced reflections (docs/rendering.md): up to u_reflections rays.

//@ fn shade_traced requires shade_local env cast_ray hit_normal material_at
// Each bounce keeps (1 - r) of its local color and passes r on; the last
// one (or a miss) sees the environment. Without its own reflect a material
// reflects 0.3. One loop keeps cast_ray inlined once.
vec3 shade_hit(vec3 p, vec3 d, vec3 n, int m) {
  vec3 acc = vec3(0.0);
  float w = 1.0;
  for (int i = 0; i < 64; i++) {
    vec3 c = shade_local(p, d, n, m);
    float r = MAT_REFLECT[m] > 0.0 ? MAT_REFLECT[m] : 0.3;
    vec3 rd = reflect(d, n);
    if (i >= u_reflections) {
      acc += w * mix(c, env(rd), r);
      break;
    }
    acc += w * (1.0 - r) * c;
    w *= r;
    vec3 ro = p + 2.0 * u_eps * n;
    Hit h = cast_ray(ro, rd, 0.0, u_eps);
    if (!h.hit) {
      acc += w * env(rd);
      break;
    }
    p = ro + h.t * rd;
    d = rd;
    n = hit_normal(p, d);
    m = material_at(p);
  }
  return acc;
}
