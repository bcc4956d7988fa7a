// Four-lane arithmetic for the engine's vectorised passes (bond_pass_kernel.inc,
// pair_pass_kernel.inc): GCC vector extensions, each operator lane by lane the IEEE operation
// of the scalar code, Eigen's order of evaluation spelled out (dot = (x x' + y y') + z z', cross
// as Eigen's MatrixBase::cross, v * s per component). Included inside an anonymous namespace of
// a kernel file built with -mavx2 (its own copy: no symbol shared with other files), after
// <cmath> and <immintrin.h>; no Eigen (bond_pass.h says why).

constexpr int kLanes = 4;
typedef double vd __attribute__((vector_size(32)));
typedef long long vm __attribute__((vector_size(32)));  // lane masks: all ones or zero

struct v3 {
  vd x, y, z;
};

[[gnu::always_inline]] inline vd Sel(vm m, vd a, vd b) {  // m ? a : b
  return (vd)(((vm)a & m) | ((vm)b & ~m));
}
[[gnu::always_inline]] inline v3 Sel(vm m, const v3& a, const v3& b) {
  return {Sel(m, a.x, b.x), Sel(m, a.y, b.y), Sel(m, a.z, b.z)};
}
[[gnu::always_inline]] inline vd Sqrt(vd a) { return (vd)_mm256_sqrt_pd((__m256d)a); }
[[gnu::always_inline]] inline vd Abs(vd a) {  // std::abs: the sign bit cleared
  const long long mask = 0x7fffffffffffffffLL;
  return (vd)((vm)a & (vm){mask, mask, mask, mask});
}
[[gnu::always_inline]] inline v3 operator+(const v3& a, const v3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline v3 operator-(const v3& a, const v3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline v3 operator-(const v3& a) { return {-a.x, -a.y, -a.z}; }
[[gnu::always_inline]] inline v3 operator*(const v3& a, vd s) {  // a_k s (= s a_k, exactly)
  return {a.x * s, a.y * s, a.z * s};
}
[[gnu::always_inline]] inline v3 operator*(const v3& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
[[gnu::always_inline]] inline v3 operator/(const v3& a, vd s) {
  return {a.x / s, a.y / s, a.z / s};
}
[[gnu::always_inline]] inline vd Dot(const v3& a, const v3& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
[[gnu::always_inline]] inline v3 Cross(const v3& a, const v3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Rodrigues::operator(): v c + axis x v s + axis (axis . v)(1 - c), or v where `identity`.
[[gnu::always_inline]] inline v3 Rotate(vm identity, const v3& axis, vd c, vd s,
                                        const v3& v) {
  const v3 k = Cross(axis, v);
  const vd d = Dot(axis, v);
  const vd one_minus_c = 1.0 - c;
  const v3 r = (v * c + k * s) + (axis * d) * one_minus_c;
  return Sel(identity, v, r);
}

[[gnu::always_inline]] inline vd Gather(const double* p, const int* id) {
  return vd{p[id[0]], p[id[1]], p[id[2]], p[id[3]]};
}
[[gnu::always_inline]] inline v3 Gather3(const double* p, const int* id) {
  const double *p0 = p + 3 * id[0], *p1 = p + 3 * id[1], *p2 = p + 3 * id[2],
               *p3 = p + 3 * id[3];
  return {vd{p0[0], p1[0], p2[0], p3[0]}, vd{p0[1], p1[1], p2[1], p3[1]},
          vd{p0[2], p1[2], p2[2], p3[2]}};
}
// The three doubles at `first` of element id[l] of an array of structs `stride` bytes apart.
[[gnu::always_inline]] inline v3 Gather3(const double* first, const int* id, long stride) {
  const char* base = reinterpret_cast<const char*>(first);
  const double* p[kLanes];
  for (int l = 0; l < kLanes; ++l) p[l] = reinterpret_cast<const double*>(base + id[l] * stride);
  return {vd{p[0][0], p[1][0], p[2][0], p[3][0]}, vd{p[0][1], p[1][1], p[2][1], p[3][1]},
          vd{p[0][2], p[1][2], p[2][2], p[3][2]}};
}
[[gnu::always_inline]] inline void Store3(double* p, const v3& v, int l) {
  p[0] = v.x[l];
  p[1] = v.y[l];
  p[2] = v.z[l];
}

