// The body of the vectorised pair pass (pair_pass.h), included by pair_pass_avx2.cc (four lanes)
// and pair_pass_avx512.cc (eight) with BPM_PAIR_PASS_FN set to the function to define. The lines
// mirror Simulation::ComputePairForces before it was vectorised and ComputeContactInline
// (contact_law_inline.h, its lines in the comments), with the kLanes-lane operators of
// simd_lanes.inc. Test: PairPassKernel.* (tests/bond_model).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "bond_model/kernels/pair_pass.h"

#include <immintrin.h>

#pragma GCC diagnostic ignored "-Wpsabi"  // no vector crosses a function boundary: all inline

namespace bpm::pair_pass {
namespace {

#include "bond_model/kernels/simd_lanes.inc"

// contact_detail::ProjectKeepLength: v projected onto the plane normal to n, its length kept;
// v itself where |v| = 0, zero where the projection is zero.
[[gnu::always_inline]] inline v3 ProjectKeepLength(const v3& v, const v3& n) {
  const vd len2 = Dot(v, v);
  const v3 p = v - n * Dot(v, n);
  const vd p2 = Dot(p, p);
  const v3 kept = p * Sqrt(len2 / p2);
  const v3 zero = {vd{}, vd{}, vd{}};
  return Sel(len2 == 0.0, v, Sel(p2 == 0.0, zero, kept));
}

// DampingCoefficient (contact_law.h): -2 sqrt(5/6) beta sqrt(k m*).
[[gnu::always_inline]] inline vd Damping(vd beta, vd stiffness, vd m_star) {
  return -2.0 * std::sqrt(5.0 / 6.0) * beta * Sqrt(stiffness * m_star);
}

// contact_detail::TypeATorque: -mu_r F_n R w/|w|, zero where |w| = 0 or R = 0.
[[gnu::always_inline]] inline v3 TypeATorque(vd mu_r, vd fn, vd arm, const v3& w) {
  const vd wn = Sqrt(Dot(w, w));
  const v3 t = w * ((-mu_r * fn * arm) / wn);
  const v3 zero = {vd{}, vd{}, vd{}};
  return Sel((wn == 0.0) | (arm == 0.0), zero, t);
}

constexpr int kBlock = 64;  // pairs sorted into contact / no contact at a time
constexpr int kAhead = 16;  // pairs: how far ahead the positions are prefetched

}  // namespace

int BPM_PAIR_PASS_FN(const Args& a, int begin, int end) {
  int contacts = 0;
  const double dt = a.dt;
  for (int c0 = begin; c0 < end; c0 += kBlock) {
    const int c1 = end - c0 < kBlock ? end : c0 + kBlock;
    // Contacts of this block into `list`; a pair that has just separated (or lost a sphere)
    // forgets its history and loads.
    int list[kBlock];
    int nlist = 0;
    for (int k = c0; k < c1; ++k) {
      // The second spheres are scattered in memory: their positions are fetched a few pairs
      // ahead, and a contact's velocities as soon as it is found, for the lanes below (perf: the
      // loads of x_j stalled this loop).
      if (k + kAhead < end) __builtin_prefetch(a.x + 3 * a.pair_j[k + kAhead]);
      const int i = a.pair_i[k], j = a.pair_j[k];
      const double *xi = a.x + 3 * i, *xj = a.x + 3 * j;
      const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
      const double rsum = a.radius[i] + a.radius[j];
      const double dist2 = (dx * dx + dy * dy) + dz * dz;
      if (dist2 >= rsum * rsum || !a.active[i] || !a.active[j]) {
        if (a.touch[k]) {
          a.touch[k] = 0;
          std::memset(&a.history[k], 0, sizeof(RawHistory));
          std::memset(&a.out[k], 0, sizeof(RawPairOut));
        }
        continue;
      }
      __builtin_prefetch(a.v + 3 * j);
      __builtin_prefetch(a.w + 3 * j);
      list[nlist++] = k;
    }
    contacts += nlist;
    for (int g = 0; g < nlist; g += kLanes) {
      // Lanes past the list repeat its last contact and store nothing.
      int kk[kLanes], ii[kLanes], jj[kLanes];
      bool used[kLanes];
      const RawCoefficients* cf[kLanes];
      bool any_a = false, any_epsd = false;
      for (int l = 0; l < kLanes; ++l) {
        used[l] = g + l < nlist;
        kk[l] = list[used[l] ? g + l : nlist - 1];
        ii[l] = a.pair_i[kk[l]];
        jj[l] = a.pair_j[kk[l]];
        cf[l] = &a.coefficients[a.material[ii[l]] * a.materials + a.material[jj[l]]];
        any_a = any_a || cf[l]->rolling == 1;
        any_epsd = any_epsd || cf[l]->rolling == 2;
      }
#define BPM_CF(field) Lanes([&](int l) { return cf[l]->field; })
      const vd e_star = BPM_CF(e_star), g_star = BPM_CF(g_star), beta = BPM_CF(beta),
               mu_s = BPM_CF(mu_s), mu_r = BPM_CF(mu_r);
#undef BPM_CF
      const v3 x_i = Gather3(a.x, ii), x_j = Gather3(a.x, jj);
      const v3 v_i = Gather3(a.v, ii), v_j = Gather3(a.v, jj);
      const v3 w_i = Gather3(a.w, ii), w_j = Gather3(a.w, jj);
      const vd r_i = Gather(a.radius, ii), r_j = Gather(a.radius, jj);
      const vd r_star = Gather(a.r_star, kk), m_star = Gather(a.m_star, kk);

      const v3 d = x_j - x_i;
      const vd rsum = r_i + r_j;
      const vd dist = Sqrt(Dot(d, d));
      const v3 n = d / dist;
      const vd overlap = rsum - dist;
      // CheckOverlap's fast exit, lane by lane; the engine decides the rest.
      for (int l = 0; l < kLanes; ++l) {
        if (!used[l]) continue;
        const double r = r_j[l] < r_i[l] ? r_j[l] : r_i[l];  // std::min(r_i, r_j)
        if (!(overlap[l] < a.max_overlap_fraction * r * (1.0 - 1e-9)))
          a.check_overlap(a.context, ii[l], jj[l], overlap[l]);
      }
      const vd arm_i = r_i - 0.5 * overlap, arm_j = r_j - 0.5 * overlap;
      const v3 xc_i = n * arm_i, xc_j = n * -arm_j;             // contact point from each centre
      const v3 v_rel = (v_j + Cross(w_j, xc_j)) - (v_i + Cross(w_i, xc_i));

      // ComputeContactInline.
      const vd vn = Dot(v_rel, n);                              // > 0: separating
      const v3 vt = v_rel - n * vn;
      const vd root = Sqrt(r_star * overlap);                   // sqrt(R* overlap)
      const vd sn = 2.0 * e_star * root;                        // HertzNormalStiffness
      const vd fn_el = 4.0 / 3.0 * e_star * root * overlap;     // HertzNormalForce
      vd fn = fn_el - Damping(beta, sn, m_star) * vn;
      if (a.clip_zero) fn = Sel(fn < 0.0, vd{}, fn);
      const vd st = 8.0 * g_star * root;                        // MindlinTangentialStiffness
      v3 hist = Gather3(a.history[0].tangential_displacement, kk, static_cast<long>(sizeof(RawHistory)));
      hist = ProjectKeepLength(hist, n) + vt * dt;
      v3 ft = hist * -st;                                       // ft = -st dt_hist
      const vd f_cap = mu_s * Abs(fn);
      const vd ft_el = Sqrt(Dot(ft, ft));
      const vm slide = ft_el > f_cap;                           // gross sliding: rescale
      const vd ratio = Sel(ft_el > 0.0, f_cap / ft_el, vd{});
      hist = Sel(slide, hist * ratio, hist);
      ft = Sel(slide, ft * ratio, ft - vt * Damping(beta, st, m_star));

      const v3 f = n * fn + ft;
      v3 t_i = Cross(n * arm_i, -f);
      v3 t_j = Cross(n * -arm_j, f);
      if (any_a) {
        const vm is_a = LaneMask([&](int l) { return cf[l]->rolling == 1; });
        t_i = Sel(is_a, t_i + TypeATorque(mu_r, fn_el, arm_i, w_i), t_i);
        t_j = Sel(is_a, t_j + TypeATorque(mu_r, fn_el, arm_j, w_j), t_j);
      }
      v3 mr = {vd{}, vd{}, vd{}};
      if (any_epsd) {
        const vm is_e = LaneMask([&](int l) { return cf[l]->rolling == 2; });
        v3 w_rel = w_i - w_j;
        w_rel = w_rel - n * Dot(w_rel, n);                      // rolling only, twist excluded
        mr = Gather3(a.history[0].rolling_moment, kk, static_cast<long>(sizeof(RawHistory)));
        mr = ProjectKeepLength(mr, n);
        const vd kr = 2.25 * sn * mu_r * mu_r * r_star * r_star;
        mr = mr - w_rel * kr * dt;                              // mr -= kr w_rel dt
        const vd m_cap = mu_r * r_star * Sel(fn_el < 0.0, vd{}, fn_el);  // std::max(fn_el, 0)
        const vd m = Sqrt(Dot(mr, mr));
        mr = Sel(m > m_cap, mr * Sel(m > 0.0, m_cap / m, vd{}), mr);
        t_i = Sel(is_e, t_i + mr, t_i);
        t_j = Sel(is_e, t_j - mr, t_j);
      }

      for (int l = 0; l < kLanes; ++l) {
        if (!used[l]) continue;
        const int k = kk[l];
        Store3(a.history[k].tangential_displacement, hist, l);
        if (cf[l]->rolling == 2) Store3(a.history[k].rolling_moment, mr, l);
        a.touch[k] = 1;
        Store3(a.out[k].f, f, l);
        Store3(a.out[k].ti, t_i, l);
        Store3(a.out[k].tj, t_j, l);
      }
    }
  }
  return contacts;
}

}  // namespace bpm::pair_pass
