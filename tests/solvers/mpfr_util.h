// MPFR at 2000 bits for the solver tests: the exact double polynomial's signs, and a Sturm count
// over rounding cells that is independent of the certified solver's exact integer one.
#pragma once

#include <mpfr.h>

#include <cmath>
#include <vector>

namespace zs::test {

constexpr mpfr_prec_t kBits = 2000;

// An owning mpfr_t at kBits.
struct Mp {
    mpfr_t v;
    Mp() {
        mpfr_init2(v, kBits);
        mpfr_set_zero(v, 1);
    }
    explicit Mp(double x) : Mp() { mpfr_set_d(v, x, MPFR_RNDN); }
    Mp(const Mp &o) : Mp() { mpfr_set(v, o.v, MPFR_RNDN); }
    Mp &operator=(const Mp &o) {
        mpfr_set(v, o.v, MPFR_RNDN);
        return *this;
    }
    ~Mp() { mpfr_clear(v); }
};
using MpPoly = std::vector<Mp>;  // coefficient i multiplies t^i

inline int SignAt(const MpPoly &p, const Mp &x) {
    if (p.empty()) return 0;
    Mp acc = p.back();
    for (int i = int(p.size()) - 2; i >= 0; --i) {
        mpfr_mul(acc.v, acc.v, x.v, MPFR_RNDN);
        mpfr_add(acc.v, acc.v, p[i].v, MPFR_RNDN);
    }
    return mpfr_sgn(acc.v);
}

inline MpPoly ToMp(const std::vector<double> &c) {
    MpPoly p;
    for (double x : c) p.emplace_back(x);
    while (!p.empty() && mpfr_zero_p(p.back().v)) p.pop_back();
    return p;
}

// Floating-point Sturm sequence at 2000 bits (independent of the solver's exact integer one).
// A remainder that cancels to below 2^-1500 of its dividend is taken as zero, so the sequence ends
// at gcd(p, p') and counts distinct roots also when p has multiple ones.
inline std::vector<MpPoly> MpSturm(const MpPoly &p) {
    std::vector<MpPoly> seq{p};
    MpPoly d;
    for (size_t i = 1; i < p.size(); ++i) {
        Mp t;
        mpfr_mul_ui(t.v, p[i].v, i, MPFR_RNDN);
        d.push_back(t);
    }
    seq.push_back(d);
    while (seq.back().size() > 1) {
        MpPoly r = seq[seq.size() - 2];
        const MpPoly &b = seq.back();
        Mp f, t;
        for (int k = int(r.size()) - 1; k >= int(b.size()) - 1; --k) {
            mpfr_div(f.v, r[k].v, b.back().v, MPFR_RNDN);
            for (size_t j = 0; j < b.size(); ++j) {
                mpfr_mul(t.v, f.v, b[j].v, MPFR_RNDN);
                mpfr_sub(r[k - (b.size() - 1) + j].v, r[k - (b.size() - 1) + j].v, t.v, MPFR_RNDN);
            }
            mpfr_set_zero(r[k].v, 1);
        }
        r.resize(b.size() - 1);
        // Relative to the dividend: cancellation to below 2^-1500 is an exact zero.
        Mp scale;
        for (const Mp &c : seq[seq.size() - 2])
            if (mpfr_cmpabs(c.v, scale.v) > 0) mpfr_abs(scale.v, c.v, MPFR_RNDN);
        mpfr_mul_2si(scale.v, scale.v, -1500, MPFR_RNDN);
        while (!r.empty() && mpfr_cmpabs(r.back().v, scale.v) <= 0) r.pop_back();
        if (r.empty()) break;
        for (Mp &c : r) mpfr_neg(c.v, c.v, MPFR_RNDN);
        seq.push_back(r);
    }
    return seq;
}

inline int Variations(const std::vector<MpPoly> &seq, const Mp &x) {
    int v = 0, prev = 0;
    for (const MpPoly &p : seq) {
        int s = SignAt(p, x);
        if (s == 0) continue;
        if (prev != 0 && s != prev) ++v;
        prev = s;
    }
    return v;
}

// The lower and upper ends of the rounding cell of the double x (midpoints to its neighbours).
inline Mp CellLow(double x) {
    Mp m(x), n(std::nextafter(x, -INFINITY));
    mpfr_add(m.v, m.v, n.v, MPFR_RNDN);
    mpfr_div_2ui(m.v, m.v, 1, MPFR_RNDN);
    return m;
}
inline Mp CellHigh(double x) {
    Mp m(x), n(std::nextafter(x, INFINITY));
    mpfr_add(m.v, m.v, n.v, MPFR_RNDN);
    mpfr_div_2ui(m.v, m.v, 1, MPFR_RNDN);
    return m;
}

}  // namespace zs::test
