#include "importers/native/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "core/format.h"

namespace zs {

namespace {

// yaml-cpp 0.7 (Debian 12) never returns from LoadAll, allocating all the while, when a document
// is only a stray flow indicator ("," or "{a: 1},"): the parser reports an empty document without
// consuming the token, forever (yaml-cpp issue 1040, fixed upstream in 2024 by pull request 1319,
// after 0.7). An event pass first: a document that starts where the previous one did is that
// loop, reported at the token.
void CheckDocumentsEnd(std::string_view text, const std::string &file) {
    struct Stuck {
        YAML::Mark mark;
    };
    struct Starts final : YAML::EventHandler {
        std::vector<YAML::Mark> marks;
        void OnDocumentStart(const YAML::Mark &m) override {
            if (!marks.empty() && m.pos == marks.back().pos) throw Stuck{m};
            marks.push_back(m);
        }
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
        void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t,
                      const std::string &) override {}
        void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                             YAML::EmitterStyle::value) override {}
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                        YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
    };
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    Starts starts;
    try {
        while (parser.HandleNextDocument(starts)) {
        }
    } catch (const Stuck &s) {
        const char c = s.mark.pos >= 0 && size_t(s.mark.pos) < text.size() ? text[s.mark.pos] : '?';
        throw SceneError(YamlLoc(file, s.mark), std::string("unexpected '") + c +
                                                    "' (expected a key, a value or a list item)");
    }
}

}  // namespace

FileLoc YamlLoc(const std::string &file, const YAML::Mark &m) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

YAML::Node LoadYamlDocument(std::string_view text, const std::string &file, const std::string &what,
                            const std::function<std::string(int)> &depthNote) {
    std::vector<YAML::Node> docs;
    try {
        CheckDocumentsEnd(text, file);
        docs = YAML::LoadAll(std::string(text));
    } catch (const YAML::DeepRecursion &e) {
        // yaml-cpp's own, fixed bound (it says only "bad file").
        std::string message = "maps and lists nested deeper than " + std::to_string(e.depth()) +
                              " levels, the YAML parser's limit";
        if (depthNote) message += " (" + depthNote(e.depth()) + ")";
        throw SceneError(YamlLoc(file, e.mark), message);
    } catch (const YAML::ParserException &e) {
        throw SceneError(YamlLoc(file, e.mark), e.msg);
    }
    if (docs.size() > 1)
        throw SceneError(YamlLoc(file, docs[1].Mark()),
                         what + " holds one YAML document; found " + std::to_string(docs.size()));
    return docs.empty() ? YAML::Node() : docs[0];
}

// ---- YamlReader ---------------------------------------------------------------------------------

namespace {

// A quoted scalar ("1") is a string, never a number: yaml-cpp tags it "!", an untagged plain
// scalar "?". Explicit !!int, !!float and !!bool tags are plain too.
bool IsPlain(const YAML::Node &n) {
    if (!n.IsScalar()) return false;
    const std::string &t = n.Tag();
    return t == "?" || t == "tag:yaml.org,2002:int" || t == "tag:yaml.org,2002:float" ||
           t == "tag:yaml.org,2002:bool";
}

}  // namespace

void YamlReader::Fail(const YAML::Node &n, const std::string &message) const {
    if (n.IsNull())
        for (const auto &[key, value] : emptyValues_)
            if (value.is(n)) throw SceneError(Loc(key), message);
    throw SceneError(Loc(n), message);
}

std::string YamlReader::JoinKeys(Keys keys) { return JoinKeys(std::vector<const char *>(keys)); }

std::string YamlReader::JoinKeys(const std::vector<const char *> &keys) {
    std::string s;
    for (const char *k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
    return s;
}

void YamlReader::NoteEmpty(const YAML::Node &key, const YAML::Node &value) const {
    if (value.IsNull()) emptyValues_.emplace_back(key, value);
}

std::string YamlReader::Describe(const YAML::Node &n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsMap()) return "a map";
    if (n.IsSequence()) return "a list of " + std::to_string(n.size());
    return "'" + n.Scalar() + "'";
}

FileLoc YamlReader::OffsetLoc(const YAML::Node &n, size_t offset) const {
    const YAML::Mark m = n.Mark();
    const std::string &value = n.Scalar();
    FileLoc loc = Loc(n);
    if (m.pos < 0 || static_cast<size_t>(m.pos) >= text_.size() || offset > value.size())
        return loc;
    std::string_view src = text_.substr(m.pos);
    bool oneLine = value.find('\n') == std::string::npos;
    if (oneLine && src.substr(0, value.size()) == value) {
        loc.column += static_cast<int>(offset);
        return loc;
    }
    if (oneLine && (src[0] == '"' || src[0] == '\'') && src.substr(1, value.size()) == value &&
        src.size() > value.size() + 1 && src[value.size() + 1] == src[0]) {
        loc.column += 1 + static_cast<int>(offset);
        return loc;
    }
    if (src[0] == '|') {
        // The k-th line of the value is the k-th line after the header, less the indentation.
        size_t lineStart = offset == 0 ? 0 : value.rfind('\n', offset - 1);
        lineStart = lineStart == std::string::npos || offset == 0 ? 0 : lineStart + 1;
        int k = static_cast<int>(std::count(value.begin(), value.begin() + lineStart, '\n'));
        size_t col = offset - lineStart;
        size_t eol = src.find('\n');
        if (eol == std::string_view::npos) return loc;
        std::string_view rest = src.substr(eol + 1);
        size_t indent = rest.find_first_not_of(' ');
        for (int i = 0; i < k; ++i) {
            size_t e = rest.find('\n');
            if (e == std::string_view::npos) return loc;
            rest = rest.substr(e + 1);
        }
        std::string_view valueLine =
            std::string_view(value).substr(lineStart, value.find('\n', lineStart) - lineStart);
        if (indent == std::string_view::npos || rest.size() < indent ||
            rest.substr(indent, valueLine.size()) != valueLine)
            return loc;
        return {file_, m.line + 2 + k, static_cast<int>(indent + col) + 1};
    }
    return loc;
}

void YamlReader::CheckKeys(const YAML::Node &map, const std::string &where, Keys allowed) const {
    CheckKeys(map, where, std::vector<const char *>(allowed));
}

void YamlReader::CheckKeys(const YAML::Node &map, const std::string &where,
                           const std::vector<const char *> &allowed) const {
    std::set<std::string> seen;
    for (const auto &kv : map) {
        NoteEmpty(kv.first, kv.second);
        std::string k = KeyName(kv.first);
        if (std::none_of(allowed.begin(), allowed.end(), [&](const char *a) { return k == a; }))
            Fail(kv.first,
                 "unknown key '" + k + "' in " + where + " (expected: " + JoinKeys(allowed) + ")");
        if (!seen.insert(k).second) Fail(kv.first, "duplicate key '" + k + "' in " + where);
    }
}

std::string YamlReader::KeyName(const YAML::Node &key) const {
    if (!key.IsScalar()) Fail(key, "expected a key name, got " + Describe(key));
    return key.Scalar();
}

void YamlReader::ExpectMap(const YAML::Node &n, const std::string &what) const {
    if (!n.IsMap()) Fail(n, "expected a map for " + what + ", got " + Describe(n));
}

void YamlReader::ExpectList(const YAML::Node &n, const std::string &what) const {
    if (!n.IsSequence()) Fail(n, "expected a list for " + what + ", got " + Describe(n));
}

std::vector<YAML::Node> YamlReader::Items(const YAML::Node &n, const std::string &what) const {
    std::vector<YAML::Node> items;
    if (n.IsScalar()) {
        items.push_back(n);
    } else if (n.IsSequence()) {
        for (const YAML::Node &i : n) {
            String(i, what);
            items.push_back(i);
        }
    } else {
        Fail(n, "expected " + what + " or a list of them, got " + Describe(n));
    }
    if (items.empty()) Fail(n, "expected at least one " + what);
    return items;
}

std::optional<double> YamlReader::Decimal(const YAML::Node &n) const {
    if (!IsPlain(n)) return std::nullopt;
    const std::string &s = n.Scalar();
    if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos)
        return std::nullopt;
    char *end = nullptr;
    errno = 0;
    double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return std::nullopt;
    if (!std::isfinite(v) || errno == ERANGE) Fail(n, "number '" + s + "' is out of range");
    return v;
}

double YamlReader::Number(const YAML::Node &n) const {
    if (auto v = Decimal(n)) return *v;
    Fail(n, "expected a number, got " + Describe(n));
}

int YamlReader::Integer(const YAML::Node &n) const {
    auto v = Decimal(n);
    if (!v || *v != std::floor(*v)) Fail(n, "expected an integer, got " + Describe(n));
    if (std::abs(*v) > 1e9) Fail(n, "integer " + n.Scalar() + " is out of range");
    return static_cast<int>(*v);
}

bool YamlReader::Bool(const YAML::Node &n) const {
    if (IsPlain(n)) {
        const std::string &s = n.Scalar();
        if (s == "true") return true;
        if (s == "false") return false;
    }
    Fail(n, "expected true or false, got " + Describe(n));
}

std::string YamlReader::String(const YAML::Node &n, const std::string &what) const {
    if (!n.IsScalar()) Fail(n, "expected " + what + ", got " + Describe(n));
    return n.Scalar();
}

std::vector<double> YamlReader::Numbers(const YAML::Node &n, size_t count) const {
    if (!n.IsSequence())
        Fail(n, "expected a list of " + std::to_string(count) + " numbers, got " + Describe(n));
    if (n.size() != count)
        Fail(n, "expected " + std::to_string(count) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> v;
    for (const YAML::Node &x : n) v.push_back(Number(x));
    return v;
}

Vec3 YamlReader::Vector(const YAML::Node &n) const {
    std::vector<double> v = Numbers(n, 3);
    return {v[0], v[1], v[2]};
}

RGB YamlReader::Color(const YAML::Node &n) const {
    if (n.IsScalar()) {
        double g = Number(n);
        return {g, g, g};
    }
    std::vector<double> v = Numbers(n, 3);
    return {v[0], v[1], v[2]};
}

double YamlReader::Positive(const YAML::Node &n, const std::string &what) const {
    double v = Number(n);
    if (!(v > 0)) Fail(n, what + " must be > 0, got " + FormatDouble(v));
    return v;
}

double YamlReader::NumberIn(const YAML::Node &n, const std::string &what, double lo,
                            double hi) const {
    double v = Number(n);
    if (!(v >= lo && v <= hi))
        Fail(n, what + " must be in " + FormatDouble(lo) + ".." + FormatDouble(hi) + ", got " +
                    FormatDouble(v));
    return v;
}

int YamlReader::IntIn(const YAML::Node &n, const std::string &what, int lo, int hi) const {
    int v = Integer(n);
    if (v < lo || v > hi)
        Fail(n, what + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                    std::to_string(v));
    return v;
}

}  // namespace zs
