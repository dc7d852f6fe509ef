// Horner's rule with a rigorous a-priori bound on its rounding error, valid at every magnitude:
// subnormal coefficients, subnormal or huge x, partial results that underflow. The certified
// solver (certified_roots.cpp) takes a sign as proven when the computed value exceeds this bound.
//
// Proof. The standard model with gradual underflow (Higham, "Accuracy and Stability of Numerical
// Algorithms", 2nd ed., §2.2, eq. 2.8): for a product (or a fused multiply-add),
//   fl(a·b) = a·b·(1 + α) + η,  |α| <= u,  |η| <= λ/2,  α·η = 0,
// and for a sum fl(a + b) = (a + b)(1 + β), |β| <= u, with no η term (a sum that lands in the
// subnormal range is exact). u is the unit roundoff, λ the smallest positive subnormal.
// Horner computes q_n = c_n, q_i = fl(fl(q_{i+1}·x) + c_i); unrolled,
//   q_0 = Σ_i c_i x^i (1 + θ_i) + Σ_{i<n} η_i x^i (1 + θ'_i),   |θ_i|, |θ'_i| <= γ_2n,
// so, with S = Σ |c_i| |x|^i and W = Σ_{i<n} |x|^i,
//   |q_0 − p(x)| <= γ_2n S + (λ/2)(1 + γ_2n) W.                                      (1)
// The underflow term is multiplied by the powers of x that follow it: an η of 2^-1075 lost in
// the product c_6 x at x = 1127 reaches p(x) as 2^-1075 · 1127^5 ≈ 5e-309, far above any
// constant multiple of λ, so a bound of the form k·λ is not rigorous: near a root of a polynomial
// with subnormal coefficients it lets the certified solver take wrong signs (tested by
// tests/fuzz/regressions/fuzz_solvers/reference-subnormal-*).
// S and W are computed by the same recurrence on |c_i|, |x| (and 1); all their terms are
// non-negative, so the computed Ŝ >= (1 − u)^2n S − (λ/2)(1 + u)^2n W and Ŵ >= (1 − u)^2n W.
// Substituting into (1): |q_0 − p(x)| <= (2n + 2) u Ŝ + 1.01 λ Ŵ for n <= 64. The bound returned is
//   B = (2n + 4 + extra) u Ŝ + (4n + 8) λ Ŵ,
// whose own computation loses at most a relative 3u and an absolute (2n + 8)(λ/2) (u Ŝ and λ Ŵ
// are products by powers of two, exact unless they underflow; since Ŵ >= 1 the second term
// absorbs every absolute loss). `extra` covers coefficients that were rounded before the call:
// a relative perturbation of at most extra·u/2 per coefficient adds (extra/2) u S to (1).
// Overflow: if Ŝ and Ŵ are finite, every partial q_i is finite (|fl(q·x) + c| <= fl(|q||x|) +
// |c| by monotonic rounding), and the bound is trusted; otherwise nothing is proven.
#pragma once

namespace zs {

template <typename F>
struct HornerBound {
    F value = 0;         // Horner's computed p(x)
    F bound = 0;         // |value − p(x)| <= bound (when `valid`)
    bool valid = false;  // false on overflow or NaN: nothing is proven

    // 1 or −1 if the sign of p(x) is proven, 0 if p(x) = 0 is proven (value and bound both 0),
    // else 2.
    int Sign() const {
        if (!valid) return 2;
        if (value > bound) return 1;
        if (value < -bound) return -1;
        return bound == 0 && value == 0 ? 0 : 2;
    }
};

// p(x) = Σ_{i<=n} c[i] x^i by Horner, with the bound above. u: the format's unit roundoff (2^-53
// for double); lambda: its smallest positive subnormal (2^-1074 for double); extra: slack for
// coefficients rounded beforehand (0 if they are exact).
template <typename F>
HornerBound<F> HornerWithBound(const F *c, int n, F x, F u, F lambda, int extra = 0) {
    auto abs = [](F v) { return v < 0 ? -v : v; };
    const F ax = abs(x);
    F p = c[n], s = abs(c[n]), w = 1;
    for (int i = n - 1; i >= 0; --i) {
        p = p * x + c[i];
        s = s * ax + abs(c[i]);
        if (i > 0) w = w * ax + 1;
    }
    HornerBound<F> r;
    r.value = p;
    if (n == 0) w = 0;                             // a constant: no product, no rounding
    if (!(s - s == 0) || !(w - w == 0)) return r;  // overflow or NaN
    r.bound = F(2 * n + 4 + extra) * u * s + F(4 * n + 8) * lambda * w;
    r.valid = r.bound - r.bound == 0;
    return r;
}

}  // namespace zs
