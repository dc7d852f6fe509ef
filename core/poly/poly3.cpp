#include "core/poly/poly3.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>

namespace zs {

namespace {

// POV-Ray's coefficient order: lexicographic descending in (i, j, k).
bool PovBefore(const Monomial &a, const Monomial &b) {
    if (a.i != b.i) return a.i > b.i;
    if (a.j != b.j) return a.j > b.j;
    return a.k > b.k;
}

double IntPow(double x, int n) {
    double r = 1;
    for (; n > 0; --n) r *= x;
    return r;
}

}  // namespace

Poly3::Poly3(std::vector<Monomial> terms) {
    std::sort(terms.begin(), terms.end(), PovBefore);
    for (const Monomial &m : terms) {
        if (!terms_.empty() && terms_.back().i == m.i && terms_.back().j == m.j &&
            terms_.back().k == m.k)
            terms_.back().c += m.c;
        else
            terms_.push_back(m);
    }
    std::erase_if(terms_, [](const Monomial &m) { return m.c == 0; });
    degree_ = 0;
    for (const Monomial &m : terms_) degree_ = std::max(degree_, m.i + m.j + m.k);
}

double Poly3::Eval(const Point3 &p) const {
    double s = 0;
    for (const Monomial &m : terms_)
        s += m.c * IntPow(p.x, m.i) * IntPow(p.y, m.j) * IntPow(p.z, m.k);
    return s;
}

Vec3 Poly3::Gradient(const Point3 &p) const {
    Vec3 g;
    for (const Monomial &m : terms_) {
        double px = IntPow(p.x, m.i), py = IntPow(p.y, m.j), pz = IntPow(p.z, m.k);
        if (m.i > 0) g.x += m.c * m.i * IntPow(p.x, m.i - 1) * py * pz;
        if (m.j > 0) g.y += m.c * m.j * px * IntPow(p.y, m.j - 1) * pz;
        if (m.k > 0) g.z += m.c * m.k * px * py * IntPow(p.z, m.k - 1);
    }
    return g;
}

// Nested Horner over the sorted terms: F = Σ_i X^i Σ_j Y^j Σ_k c X-free..., with X = ox + t dx
// etc. Every step is a multiplication by a linear factor, so the cost is O(terms · degree). The
// three accumulators are plain arrays grown as needed, not a Polynomial temporary per group, which
// is zeroed and copied whole (33 doubles) and costs a large share of a quartic's render
// (docs/bench.md, "Measurements cited by the code").
Polynomial Poly3::AlongRay(const Point3 &o, const Vec3 &d) const {
    // Coefficients c[0..n] of a polynomial being built; n = 0 with c[0] = 0 is zero.
    struct Acc {
        double c[kMaxDegree + 1];
        int n;
        void Zero() {
            c[0] = 0;
            n = 0;
        }
        // *= (a + b t)^m, exactly as Polynomial::MulLinear does it m times.
        void MulLinearPow(double a, double b, int m) {
            for (; m > 0; --m) {
                c[n + 1] = 0;
                for (int i = n + 1; i >= 1; --i) c[i] = MulAdd(c[i - 1], b, c[i] * a);
                c[0] *= a;
                ++n;
            }
        }
        void Add(const Acc &b) {
            for (int i = n + 1; i <= b.n; ++i) c[i] = 0;
            n = std::max(n, b.n);
            for (int i = 0; i <= b.n; ++i) c[i] += b.c[i];
        }
    };
    Acc px, qy, rz;
    px.Zero();
    int prevI = -1;
    size_t n = terms_.size();
    size_t a = 0;
    while (a < n) {
        int i = terms_[a].i;
        // Terms with this i: [a, b).
        size_t b = a;
        while (b < n && terms_[b].i == i) ++b;
        qy.Zero();  // Horner over j
        int prevJ = -1;
        size_t c = a;
        while (c < b) {
            int j = terms_[c].j;
            size_t e = c;
            while (e < b && terms_[e].j == j) ++e;
            rz.Zero();  // Horner over k
            int prevK = -1;
            for (size_t q = c; q < e; ++q) {
                int k = terms_[q].k;
                if (prevK >= 0) rz.MulLinearPow(o.z, d.z, prevK - k);
                rz.c[0] += terms_[q].c;
                prevK = k;
            }
            rz.MulLinearPow(o.z, d.z, prevK);
            if (prevJ >= 0) qy.MulLinearPow(o.y, d.y, prevJ - j);
            qy.Add(rz);
            prevJ = j;
            c = e;
        }
        qy.MulLinearPow(o.y, d.y, prevJ);
        if (prevI >= 0) px.MulLinearPow(o.x, d.x, prevI - i);
        px.Add(qy);
        prevI = i;
        a = b;
    }
    if (prevI > 0) px.MulLinearPow(o.x, d.x, prevI);
    Polynomial out;
    out.SetDegree(std::max(px.n, degree_));
    for (int i = 0; i <= px.n; ++i) out[i] = px.c[i];
    return out;
}

Poly3 Poly3::operator+(const Poly3 &b) const {
    std::vector<Monomial> t = terms_;
    t.insert(t.end(), b.terms_.begin(), b.terms_.end());
    return Poly3(std::move(t));
}

Poly3 Poly3::operator-(const Poly3 &b) const {
    std::vector<Monomial> t = terms_;
    for (Monomial m : b.terms_) {
        m.c = -m.c;
        t.push_back(m);
    }
    return Poly3(std::move(t));
}

Poly3 Poly3::operator*(const Poly3 &b) const {
    std::vector<Monomial> t;
    t.reserve(terms_.size() * b.terms_.size());
    for (const Monomial &x : terms_)
        for (const Monomial &y : b.terms_)
            t.push_back({x.i + y.i, x.j + y.j, x.k + y.k, x.c * y.c});
    return Poly3(std::move(t));
}

Poly3 Poly3::Pow(int n) const {
    Poly3 result(std::vector<Monomial>{{0, 0, 0, 1}});
    Poly3 base = *this;
    // Binary exponentiation.
    while (n > 0) {
        if (n & 1) result = result * base;
        n >>= 1;
        if (n) base = base * base;
    }
    return result;
}

// ---- parser -------------------------------------------------------------------------------------

namespace {

// Largest exponent and total degree the parser accepts: far above kMaxPolyDegree, low enough
// that a typo like x^1000000 cannot exhaust memory.
constexpr int kMaxParseDegree = 64;

struct ParseFail {
    PolyParseError err;
};

class PolyParser {
  public:
    explicit PolyParser(std::string_view s) : s_(s) {}

    Poly3 ParseAll() {
        Poly3 p = Expr();
        SkipSpace();
        if (pos_ < s_.size()) Fail("expected an operator or end of expression, got " + Describe());
        return p;
    }

  private:
    std::string_view s_;
    size_t pos_ = 0;

    [[noreturn]] void Fail(const std::string &msg) { throw ParseFail{{pos_, msg}}; }

    void SkipSpace() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    char Peek() {
        SkipSpace();
        return pos_ < s_.size() ? s_[pos_] : '\0';
    }
    std::string Describe() {
        SkipSpace();
        if (pos_ >= s_.size()) return "end of expression";
        char ch = s_[pos_];
        if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') {
            size_t e = pos_;
            while (e < s_.size() &&
                   (std::isalnum(static_cast<unsigned char>(s_[e])) || s_[e] == '.'))
                ++e;
            return "number '" + std::string(s_.substr(pos_, e - pos_)) + "'";
        }
        if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
            size_t e = pos_;
            while (e < s_.size() &&
                   (std::isalnum(static_cast<unsigned char>(s_[e])) || s_[e] == '_'))
                ++e;
            return "'" + std::string(s_.substr(pos_, e - pos_)) + "'";
        }
        return "'" + std::string(1, ch) + "'";
    }

    static Poly3 Const(double c) { return Poly3(std::vector<Monomial>{{0, 0, 0, c}}); }

    static bool IsConstant(const Poly3 &p) {
        return p.Terms().empty() || (p.Terms().size() == 1 && p.Degree() == 0);
    }
    static double ConstValue(const Poly3 &p) { return p.Terms().empty() ? 0 : p.Terms()[0].c; }

    void CheckDegree(const Poly3 &p, size_t at) {
        if (p.Degree() > kMaxParseDegree) {
            pos_ = at;
            Fail("expected a polynomial of degree at most " + std::to_string(kMaxParseDegree) +
                 ", got degree " + std::to_string(p.Degree()));
        }
    }

    Poly3 Expr() {
        Poly3 p = Term();
        for (;;) {
            char ch = Peek();
            if (ch == '+') {
                ++pos_;
                p = p + Term();
            } else if (ch == '-') {
                ++pos_;
                p = p - Term();
            } else {
                return p;
            }
        }
    }

    Poly3 Term() {
        Poly3 p = Unary();
        for (;;) {
            char ch = Peek();
            if (ch == '*') {
                size_t at = pos_++;
                Poly3 q = Unary();
                if (p.Degree() + q.Degree() > kMaxParseDegree) {
                    pos_ = at;
                    Fail("expected a polynomial of degree at most " +
                         std::to_string(kMaxParseDegree) + ", got degree " +
                         std::to_string(p.Degree() + q.Degree()));
                }
                p = p * q;
            } else if (ch == '/') {
                ++pos_;
                size_t at = (SkipSpace(), pos_);
                Poly3 q = Unary();
                if (!IsConstant(q)) {
                    pos_ = at;
                    Fail("expected a constant divisor, got an expression in x, y or z");
                }
                if (ConstValue(q) == 0) {
                    pos_ = at;
                    Fail("expected a non-zero divisor, got 0");
                }
                p = p * Const(1.0 / ConstValue(q));
            } else {
                return p;
            }
        }
    }

    Poly3 Unary() {
        char ch = Peek();
        if (ch == '-') {
            ++pos_;
            return Const(0) - Unary();
        }
        if (ch == '+') {
            ++pos_;
            return Unary();
        }
        return Power();
    }

    Poly3 Power() {
        Poly3 base = Primary();
        if (Peek() != '^') return base;
        ++pos_;
        SkipSpace();
        size_t at = pos_;
        size_t e = pos_;
        while (e < s_.size() && std::isdigit(static_cast<unsigned char>(s_[e]))) ++e;
        bool fractional = e < s_.size() && (s_[e] == '.' || s_[e] == 'e' || s_[e] == 'E');
        if (e == pos_ || fractional)
            Fail("expected a non-negative integer exponent, got " + Describe());
        if (e - pos_ > 4)
            Fail("expected an exponent of at most " + std::to_string(kMaxParseDegree) + ", got " +
                 Describe());
        int n = std::atoi(std::string(s_.substr(pos_, e - pos_)).c_str());
        if (n > kMaxParseDegree)
            Fail("expected an exponent of at most " + std::to_string(kMaxParseDegree) + ", got " +
                 std::to_string(n));
        if (long(base.Degree()) * n > kMaxParseDegree) {
            Fail("expected a polynomial of degree at most " + std::to_string(kMaxParseDegree) +
                 ", got degree " + std::to_string(base.Degree() * n));
        }
        pos_ = e;
        if (Peek() == '^')
            Fail("expected an operator other than a second '^' (write (a^b)^c), got '^'");
        (void)at;
        return base.Pow(n);
    }

    Poly3 Primary() {
        char ch = Peek();
        if (ch == '(') {
            ++pos_;
            Poly3 p = Expr();
            if (Peek() != ')') Fail("expected ')', got " + Describe());
            ++pos_;
            return p;
        }
        if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') return Number();
        if (ch == 'x' || ch == 'y' || ch == 'z') {
            // A variable must not run into further letters ("xy" is not x*y).
            if (pos_ + 1 < s_.size() &&
                (std::isalnum(static_cast<unsigned char>(s_[pos_ + 1])) || s_[pos_ + 1] == '_'))
                Fail("expected x, y, z, a number or '(', got " + Describe());
            ++pos_;
            Monomial m{ch == 'x' ? 1 : 0, ch == 'y' ? 1 : 0, ch == 'z' ? 1 : 0, 1};
            return Poly3(std::vector<Monomial>{m});
        }
        Fail("expected x, y, z, a number or '(', got " + Describe());
    }

    Poly3 Number() {
        size_t e = pos_;
        auto digits = [&] {
            size_t s = e;
            while (e < s_.size() && std::isdigit(static_cast<unsigned char>(s_[e]))) ++e;
            return e > s;
        };
        bool any = digits();
        if (e < s_.size() && s_[e] == '.') {
            ++e;
            any = digits() || any;
        }
        if (!any) Fail("expected a number, got " + Describe());
        if (e < s_.size() && (s_[e] == 'e' || s_[e] == 'E')) {
            size_t save = e++;
            if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
            if (!digits()) {
                pos_ = save;
                Fail("expected digits after the exponent 'e', got " + Describe());
            }
        }
        if (e < s_.size() && (std::isalpha(static_cast<unsigned char>(s_[e])) || s_[e] == '_')) {
            pos_ = e;
            Fail("expected an operator after a number (write 2*x), got " + Describe());
        }
        double v = std::strtod(std::string(s_.substr(pos_, e - pos_)).c_str(), nullptr);
        if (!std::isfinite(v)) Fail("expected a finite number, got " + Describe());
        pos_ = e;
        return Const(v);
    }
};

}  // namespace

std::variant<Poly3, PolyParseError> ParsePolyExpression(std::string_view text) {
    try {
        PolyParser parser(text);
        return parser.ParseAll();
    } catch (const ParseFail &f) {
        return f.err;
    }
}

}  // namespace zs
