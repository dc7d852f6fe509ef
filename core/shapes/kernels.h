// Metaball kernels as functions of r² (formulas in core/model/blob_desc.h).
// A Kernel carries the component's R and s and, for the infinite-support kernels, the cut-off
// that makes them compactly supported with a stated error (see CutOff below).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/model/blob_desc.h"

namespace zs {

struct Kernel {
    BlobKernel kind = BlobKernel::Pov;
    double R = 2, s = 2;
    // Support radius: R for the compact kernels, the cut-off radius for the others.
    double support = 2;
    // Infinite-support kernels are used as k(r) − k(support) inside the support (continuous, and
    // within |k(support)| of the true kernel everywhere). Zero for the compact kernels.
    double shift = 0;
    // Inverse square only: the value is capped at `cap` (= 2·threshold): a positive component
    // above the threshold is inside whatever the others add, so the surface is unchanged, and
    // the slope becomes bounded. (Negative components are capped at −cap too: exact only where
    // the positive ones add less than cap − T there.)
    double cap = 0;
    // |dk/dr| increases up to rPeak and decreases beyond it (every kernel here is unimodal in
    // slope), so on r >= rMin > rPeak the slope is bounded by its value at rMin.
    double rPeak = 0;

    // Value at r² (0 outside the support).
    double Value(double r2) const {
        if (!(r2 < support * support)) return 0;
        double x = r2 / (R * R);
        switch (kind) {
            case BlobKernel::Pov:
                return s * Sq(1 - x);
            case BlobKernel::Blender:
                return s * Sq(1 - x) * (1 - x);
            case BlobKernel::Wyvill:
                return s * (1 + x * (-22.0 / 9 + x * (17.0 / 9 - x * 4.0 / 9)));
            case BlobKernel::Nishimura: {
                if (x <= 1.0 / 9) return s * (1 - 3 * x);
                return 1.5 * s * Sq(1 - std::sqrt(x));
            }
            case BlobKernel::Gaussian:
                return s * std::exp(-x) - shift;
            case BlobKernel::InverseSquare: {
                double v = r2 > 0 ? s / r2 : (s > 0 ? cap : -cap);
                if (cap > 0) v = std::clamp(v, -cap, cap);
                return v - shift;
            }
        }
        return 0;
    }

    // d Value / d(r²) (0 outside the support).
    double DerivR2(double r2) const {
        if (!(r2 < support * support)) return 0;
        double iR2 = 1 / (R * R), x = r2 * iR2;
        switch (kind) {
            case BlobKernel::Pov:
                return -2 * s * (1 - x) * iR2;
            case BlobKernel::Blender:
                return -3 * s * Sq(1 - x) * iR2;
            case BlobKernel::Wyvill:
                return s * iR2 * (-22.0 / 9 + x * (34.0 / 9 - x * 12.0 / 9));
            case BlobKernel::Nishimura: {
                if (x <= 1.0 / 9) return -3 * s * iR2;
                // d/dx of 1.5 s (1 − √x)² = −1.5 s (1 − √x)/√x.
                double q = std::sqrt(x);
                return q > 0 ? -1.5 * s * (1 - q) / q * iR2 : 0;
            }
            case BlobKernel::Gaussian:
                return -s * std::exp(-x) * iR2;
            case BlobKernel::InverseSquare: {
                if (!(r2 > 0)) return 0;
                double v = s / r2;
                if (cap > 0 && std::abs(v) >= cap) return 0;
                return -s / (r2 * r2);
            }
        }
        return 0;
    }

    // Coefficients of Value as a polynomial in r² (inside the support), for the polynomial
    // kernels; returns the degree (2 or 3) or −1.
    int PolyInR2(double *c) const {
        double i = 1 / (R * R), i2 = i * i, i3 = i2 * i;
        switch (kind) {
            case BlobKernel::Pov:
                c[0] = s, c[1] = -2 * s * i, c[2] = s * i2;
                return 2;
            case BlobKernel::Blender:
                c[0] = s, c[1] = -3 * s * i, c[2] = 3 * s * i2, c[3] = -s * i3;
                return 3;
            case BlobKernel::Wyvill:
                c[0] = s, c[1] = -22.0 / 9 * s * i, c[2] = 17.0 / 9 * s * i2,
                c[3] = -4.0 / 9 * s * i3;
                return 3;
            default:
                return -1;
        }
    }

    // Bound on |d Value / d r| over all r: |s|/R times the largest |dk/dρ| of the unit kernel
    // (ρ = r/R), rounded up: 8/(3√3) at ρ = 1/√3 (Pov), 96/(25√5) at ρ = 1/√5 (Blender),
    // 1.58343 at ρ ≈ 0.5035 (Wyvill), 2 at ρ = 1/3 (Nishimura), √(2/e) at ρ = 1/√2 (Gaussian).
    double MaxSlope() const {
        double a = std::abs(s);
        switch (kind) {
            case BlobKernel::Pov:
                return 1.5397 * a / R;
            case BlobKernel::Blender:
                return 1.7174 * a / R;
            case BlobKernel::Wyvill:
                return 1.5835 * a / R;
            case BlobKernel::Nishimura:
                return 2.0001 * a / R;
            case BlobKernel::Gaussian:
                return 2 * a * std::sqrt(1 / (2 * std::exp(1.0))) / R * 1.0001;
            case BlobKernel::InverseSquare: {
                // |d(s/r²)/dr| = 2|s|/r³, largest where the cap starts: r = √(|s|/cap).
                if (!(cap > 0)) return INFINITY;
                double r = std::sqrt(a / cap);
                return 2 * a / (r * r * r) * 1.0001;
            }
        }
        return INFINITY;
    }

    // Bound on |dk/dr| over r >= rMin (local Lipschitz bounds for segment tracing).
    double SlopeBeyond(double rMin) const {
        if (!(rMin > rPeak)) return MaxSlope();
        if (!(rMin < support)) return 0;
        return std::abs(DerivR2(rMin * rMin)) * 2 * rMin * 1.0001;
    }

    // Radius of an isolated component's surface at threshold T (0 if none).
    double IsolatedRadius(double T) const {
        double q = T / s;
        if (!(q > 0)) return 0;
        switch (kind) {
            case BlobKernel::Pov:
                return q < 1 ? R * std::sqrt(1 - std::sqrt(q)) : 0;
            case BlobKernel::Blender:
                return q < 1 ? R * std::sqrt(1 - std::cbrt(q)) : 0;
            case BlobKernel::Nishimura:
                if (q >= 1) return 0;
                if (q >= 2.0 / 3) return R * std::sqrt((1 - q) / 3);
                return R * (1 - std::sqrt(q / 1.5));
            case BlobKernel::Wyvill: {
                // Monotone on [0, R]: bisection.
                double lo = 0, hi = R;
                if (q >= 1) return 0;
                for (int i = 0; i < 200; ++i) {
                    double m = 0.5 * (lo + hi);
                    Kernel k = *this;
                    k.support = R;
                    (k.Value(m * m) > T ? lo : hi) = m;
                }
                return 0.5 * (lo + hi);
            }
            case BlobKernel::Gaussian:
                return q < 1 ? R * std::sqrt(-std::log(q)) : 0;
            case BlobKernel::InverseSquare:
                return std::sqrt(s / T);
        }
        return 0;
    }

    static double Sq(double x) { return x * x; }
};

// Builds the kernel of one component. For the infinite-support kernels the cut-off radius is
// chosen so that |k(support)| <= errBudget: the field then differs from the true one by at most
// errBudget per component at any point (a uniform bound; see blob.h).
inline Kernel MakeKernel(BlobKernel kind, double R, double s, double threshold, double errBudget) {
    Kernel k;
    k.kind = kind;
    k.R = R;
    k.s = s;
    k.support = R;
    double a = std::abs(s);
    switch (kind) {
        case BlobKernel::Pov:
            k.rPeak = R / std::sqrt(3.0);
            break;
        case BlobKernel::Blender:
            k.rPeak = R / std::sqrt(5.0);
            break;
        case BlobKernel::Wyvill:
            k.rPeak = R * 0.50350;
            break;  // 120ρ⁴ − 204ρ² + 44 = 0
        case BlobKernel::Nishimura:
            k.rPeak = R / 3;
            break;
        case BlobKernel::Gaussian:
            k.rPeak = R / std::sqrt(2.0);
            break;
        case BlobKernel::InverseSquare:
            k.rPeak = std::sqrt(a / (2 * std::abs(threshold)));
            break;
    }
    if (kind == BlobKernel::Gaussian) {
        // s·exp(−r²/R²) = errBudget  ⇒  r = R √ln(|s|/errBudget).
        double ratio = a / errBudget;
        k.support = ratio > 1 ? R * std::sqrt(std::log(ratio)) : 0;
        k.shift = 0;
        if (k.support > 0) k.shift = s * std::exp(-Kernel::Sq(k.support / R));
    } else if (kind == BlobKernel::InverseSquare) {
        k.R = 1;
        k.cap = 2 * std::abs(threshold);
        k.support = std::sqrt(a / errBudget);
        k.shift = s / (k.support * k.support);
    }
    return k;
}

}  // namespace zs
