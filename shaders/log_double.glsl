// Natural logarithm in double precision (GLSL has log() for float only).
#ifndef AMLOC_SHADERS_LOG_DOUBLE_GLSL_
#define AMLOC_SHADERS_LOG_DOUBLE_GLSL_

#if AMLOC_FLOAT64
// Returns ln x for finite x > 0 to about 1 ulp: x = m·2^e with m in [√½, √2), then
// ln m = 2·atanh(z), z = (m − 1)/(m + 1), |z| < 0.172, by its series to z^27.
double LogDouble(double x) {
  int e;
  double m = frexp(x, e);  // m in [0.5, 1)
  if (m < 0.70710678118654752440LF) {
    m *= 2.0LF;
    e -= 1;
  }
  const double z = (m - 1.0LF) / (m + 1.0LF), z2 = z * z;
  double term = z, sum = z;
  for (int k = 3; k <= 27; k += 2) {
    term *= z2;
    sum += term / double(k);
  }
  return 2.0LF * sum + double(e) * 0.69314718055994530942LF;
}
#define PARTIAL_LOG(x) LogDouble(x)
#else
#define PARTIAL_LOG(x) log(x)
#endif

#endif  // AMLOC_SHADERS_LOG_DOUBLE_GLSL_
