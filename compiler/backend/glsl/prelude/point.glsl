// Point-mode helpers for what GLSL lacks: integer powers and the cube root.

//@ fn ppown
// x^n by repeated squaring (x^500 in about a dozen multiplies).
float ppown(float x, int n) {
  int m = abs(n);
  float acc = 1.0, base = x;
  while (m != 0) {
    if ((m & 1) != 0) acc *= base;
    m >>= 1;
    if (m != 0) base *= base;
  }
  return n < 0 ? 1.0 / acc : acc;
}

//@ fn pcbrt
float pcbrt(float x) { return sign(x) * pow(abs(x), 1.0 / 3.0); }
