// Univariate polynomials with coefficients in increasing degree: coef[i] multiplies t^i.
// Storage is inline (no allocation per ray); kMaxDegree bounds every polynomial the renderer
// builds.
#pragma once

#include <array>
#include <cmath>
#include <span>

namespace zs {

inline constexpr int kMaxDegree = 32;

class Polynomial {
  public:
    Polynomial() = default;
    explicit Polynomial(std::span<const double> c);
    // A constant; Polynomial::Linear(a, b) is a + b t.
    static Polynomial Constant(double a);
    static Polynomial Linear(double a, double b);

    // Degree as stored (leading coefficients may be zero; see Trimmed()).
    int Degree() const { return degree_; }
    int Size() const { return degree_ + 1; }
    double &operator[](int i) { return c_[i]; }
    double operator[](int i) const { return c_[i]; }
    std::span<const double> Coefs() const { return {c_.data(), size_t(degree_ + 1)}; }
    std::span<double> Coefs() { return {c_.data(), size_t(degree_ + 1)}; }
    void SetDegree(int n);  // new coefficients are zero

    // Horner evaluation.
    double operator()(double t) const;
    // Value and first derivative in one pass.
    void EvalWithDerivative(double t, double *p, double *dp) const;
    // Running error bound of Horner's rule (Higham, Accuracy and Stability, 5.1): |p(t) -
    // fl(p(t))|.
    double EvalErrorBound(double t) const;

    Polynomial Derivative() const;
    // Drops leading coefficients that are exactly zero (degree >= 0 always).
    Polynomial Trimmed() const;
    // Divides by (t - r); returns the quotient, the remainder is discarded.
    Polynomial Deflate(double r) const;

    Polynomial operator+(const Polynomial &b) const;
    Polynomial operator-(const Polynomial &b) const;
    Polynomial operator*(const Polynomial &b) const;  // degrees must sum to <= kMaxDegree
    Polynomial operator*(double s) const;
    // Multiplies in place by (a + b t); cheap, and the building block of ray substitution.
    void MulLinear(double a, double b);

  private:
    std::array<double, kMaxDegree + 1> c_{};
    int degree_ = 0;
};

}  // namespace zs
