#include "core/poly/polynomial.h"

#include <algorithm>
#include <cassert>

#include "core/math/vecmath.h"

namespace zs {

Polynomial::Polynomial(std::span<const double> c) {
    assert(!c.empty() && c.size() <= size_t(kMaxDegree + 1));
    degree_ = int(c.size()) - 1;
    std::copy(c.begin(), c.end(), c_.begin());
}

Polynomial Polynomial::Constant(double a) {
    Polynomial p;
    p.c_[0] = a;
    return p;
}

Polynomial Polynomial::Linear(double a, double b) {
    Polynomial p;
    p.degree_ = 1;
    p.c_[0] = a;
    p.c_[1] = b;
    return p;
}

void Polynomial::SetDegree(int n) {
    assert(n >= 0 && n <= kMaxDegree);
    for (int i = degree_ + 1; i <= n; ++i) c_[i] = 0;
    degree_ = n;
}

double Polynomial::operator()(double t) const {
    double p = c_[degree_];
    for (int i = degree_ - 1; i >= 0; --i) p = MulAdd(p, t, c_[i]);
    return p;
}

void Polynomial::EvalWithDerivative(double t, double *p, double *dp) const {
    double v = c_[degree_], d = 0;
    for (int i = degree_ - 1; i >= 0; --i) {
        d = MulAdd(d, t, v);
        v = MulAdd(v, t, c_[i]);
    }
    *p = v;
    *dp = d;
}

double Polynomial::EvalErrorBound(double t) const {
    double at = std::abs(t);
    double p = c_[degree_], mu = std::abs(p) * 0.5;
    for (int i = degree_ - 1; i >= 0; --i) {
        p = MulAdd(p, t, c_[i]);
        mu = MulAdd(mu, at, std::abs(p));
    }
    return kMachineEpsilon * (2 * mu - std::abs(p));
}

Polynomial Polynomial::Derivative() const {
    Polynomial d;
    if (degree_ == 0) return d;
    d.degree_ = degree_ - 1;
    for (int i = 1; i <= degree_; ++i) d.c_[i - 1] = c_[i] * i;
    return d;
}

Polynomial Polynomial::Trimmed() const {
    Polynomial p = *this;
    while (p.degree_ > 0 && p.c_[p.degree_] == 0) --p.degree_;
    return p;
}

Polynomial Polynomial::Deflate(double r) const {
    Polynomial q;
    if (degree_ == 0) return q;
    q.degree_ = degree_ - 1;
    double carry = c_[degree_];
    for (int i = degree_ - 1; i >= 0; --i) {
        q.c_[i] = carry;
        carry = MulAdd(carry, r, c_[i]);
    }
    return q;
}

Polynomial Polynomial::operator+(const Polynomial &b) const {
    Polynomial r = *this;
    r.SetDegree(std::max(degree_, b.degree_));
    for (int i = 0; i <= b.degree_; ++i) r.c_[i] += b.c_[i];
    return r;
}

Polynomial Polynomial::operator-(const Polynomial &b) const { return *this + b * -1.0; }

Polynomial Polynomial::operator*(const Polynomial &b) const {
    Polynomial r;
    r.SetDegree(degree_ + b.degree_);
    for (int i = 0; i <= degree_; ++i)
        for (int j = 0; j <= b.degree_; ++j) r.c_[i + j] += c_[i] * b.c_[j];
    return r;
}

Polynomial Polynomial::operator*(double s) const {
    Polynomial r = *this;
    for (int i = 0; i <= degree_; ++i) r.c_[i] *= s;
    return r;
}

void Polynomial::MulLinear(double a, double b) {
    assert(degree_ < kMaxDegree);
    c_[degree_ + 1] = 0;
    for (int i = degree_ + 1; i >= 1; --i) c_[i] = MulAdd(c_[i - 1], b, c_[i] * a);
    c_[0] *= a;
    ++degree_;
}

}  // namespace zs
