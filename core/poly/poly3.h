// Trivariate polynomials F(x, y, z) = Σ c x^i y^j z^k, and their restriction to a ray, which is a
// univariate Polynomial in t (core/poly/polynomial.h).
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/math/vecmath.h"
#include "core/poly/polynomial.h"

namespace zs {

struct Monomial {
    int i = 0, j = 0, k = 0;  // powers of x, y, z
    double c = 0;
    bool operator==(const Monomial &o) const = default;
};

class Poly3 {
  public:
    Poly3() = default;
    // Merges equal exponents, drops zero coefficients, sorts (POV-Ray's descending order).
    explicit Poly3(std::vector<Monomial> terms);

    const std::vector<Monomial> &Terms() const { return terms_; }
    int Degree() const { return degree_; }  // total degree; 0 for the zero polynomial

    double Eval(const Point3 &p) const;
    Vec3 Gradient(const Point3 &p) const;
    // F(o + t d) as a polynomial in t of degree Degree(); no allocation.
    Polynomial AlongRay(const Point3 &o, const Vec3 &d) const;

    Poly3 operator+(const Poly3 &b) const;
    Poly3 operator-(const Poly3 &b) const;
    Poly3 operator*(const Poly3 &b) const;
    Poly3 Pow(int n) const;

  private:
    std::vector<Monomial> terms_;
    int degree_ = 0;
};

// A syntax or semantic error in a polynomial expression; `offset` is the 0-based byte offset in the
// text, so callers can turn it into a file:line:column.
struct PolyParseError {
    size_t offset = 0;
    std::string message;  // "expected ..., got ..."
};

// Parses a polynomial in x, y, z: numbers, + - * /(by a constant), ^ with a non-negative integer
// exponent, parentheses, and implicit multiplication is NOT allowed (write 2*x).
std::variant<Poly3, PolyParseError> ParsePolyExpression(std::string_view text);

}  // namespace zs
