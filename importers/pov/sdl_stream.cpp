// The directive interpreter: a stack of frames (files, include files, macro bodies) over token
// vectors. #while and #for jump back by index; macro bodies are re-read with their parameters
// bound in a new scope; #if branches not taken are skipped by directive nesting without being
// evaluated. POV-Ray's scoping is dynamic: a macro sees its callers' locals.
#include "importers/pov/sdl_stream.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace zs::pov {

namespace fs = std::filesystem;
// POV-Ray's EPSILON: #for ends and #case values compare with this tolerance.
constexpr double kPovEpsilon = 1e-10;

const char *Value::KindName() const {
    switch (Kind()) {
        case VKind::None:
            return "nothing";
        case VKind::Num: {
            const Num &n = std::get<Num>(d);
            return n.color ? "a colour" : n.n == 1 ? "a float" : "a vector";
        }
        case VKind::String:
            return "a string";
        case VKind::Array:
            return "an array";
        case VKind::Object:
            return "an object";
        case VKind::Texture:
            return part == TexPart::Pigment  ? "a pigment"
                   : part == TexPart::Finish ? "a finish"
                   : part == TexPart::Normal ? "a normal"
                                             : "a texture";
        case VKind::Camera:
            return "a camera";
        case VKind::Function:
            return "a function";
        case VKind::Transform:
            return "a transform";
        case VKind::ColorMap:
            return "a colour map";
        case VKind::Opaque:
            return "a block";
        case VKind::Macro:
            return "a macro";
        case VKind::Interior:
            return "an interior";
    }
    return "a value";
}

TokenStream::TokenStream(const PovImportOptions &opt, PovImportResult &result)
    : opt_(opt), result_(result), scene_(result.scene) {
    scopes_.emplace_back();  // the global scope
    libraryPaths_ = PovLibraryPaths();
}

// ---- files -------------------------------------------------------------------------------------

int TokenStream::AddFile(const std::string &path, std::string_view text) {
    File f;
    f.path = path;
    f.text = std::string(text);
    int index = int(files_.size());
    LexError err;
    if (!Tokenize(text, index, f.tokens, err)) {
        files_.push_back(std::move(f));
        Token at;
        at.file = index;
        at.line = err.line;
        at.column = err.column;
        Fail(at, err.message);
    }
    files_.push_back(std::move(f));
    return index;
}

bool ReadWholeFile(const std::string &path, std::string &out) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
}

void TokenStream::OpenText(std::string_view text, const std::string &name) {
    int index = AddFile(name, text);
    Frame fr;
    fr.file = index;
    fr.end = files_[index].tokens.size() - 1;  // stop before End
    frames_.push_back(std::move(fr));
    scene_.path = name;
}

}  // namespace zs::pov

namespace zs {
std::vector<std::string> PovLibraryPaths() {
    using pov::ReadWholeFile;
    std::vector<std::string> paths;
    std::vector<std::string> inis;
    if (const char *home = std::getenv("HOME"))
        inis.push_back(std::string(home) + "/.povray/3.7/povray.ini");
    inis.push_back("/etc/povray/3.7/povray.ini");
    for (const std::string &ini : inis) {
        std::string text;
        if (!ReadWholeFile(ini, text)) continue;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            size_t semi = line.find(';');
            if (semi != std::string::npos) line.resize(semi);
            size_t eq = line.find('=');
            if (eq == std::string::npos) continue;
            std::string key = line.substr(0, eq), val = line.substr(eq + 1);
            auto trim = [](std::string s) {
                size_t a = s.find_first_not_of(" \t\r\""), b = s.find_last_not_of(" \t\r\"");
                return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
            };
            key = trim(key);
            val = trim(val);
            for (char &c : key) c = char(std::tolower((unsigned char)c));
            if (key == "library_path" && !val.empty()) paths.push_back(val);
        }
        break;  // POV-Ray reads the first ini it finds
    }
    if (paths.empty()) paths.push_back("/usr/share/povray-3.7/include");
    return paths;
}
}  // namespace zs

namespace zs::pov {

std::string TokenStream::ResolveFile(const Token &at, const std::string &name,
                                     const std::string &what) {
    const std::string refused = what == "include file" ? "cannot include" : "cannot read " + what;
    // POV-Ray: the scene's folder (and the current include's), then the library paths.
    std::vector<std::string> dirs;
    fs::path scenePath(files_.front().path);
    dirs.push_back(scenePath.parent_path().string());
    if (at.file >= 0) {
        std::string here = fs::path(files_[at.file].path).parent_path().string();
        if (here != dirs.front()) dirs.push_back(here);
    }
    for (const std::string &d : opt_.includePaths) dirs.push_back(d);
    for (const std::string &d : libraryPaths_) dirs.push_back(d);
    fs::path n(name);
    std::error_code ec;
    // Only files inside a search folder are read (POV-Ray's read restrictions): an absolute
    // name, `..` or a symbolic link must still resolve to a place inside one.
    auto inside = [&](const fs::path &file, const std::string &d) {
        std::error_code e;
        fs::path f = fs::weakly_canonical(file, e);
        if (e) return false;
        fs::path dir = fs::weakly_canonical(d.empty() ? "." : d, e);
        if (e) return false;
        fs::path rel = f.lexically_relative(dir);
        return !rel.empty() && *rel.begin() != ".." && rel != ".";
    };
    if (n.is_absolute()) {
        for (const std::string &d : dirs)
            if (inside(n, d) && fs::is_regular_file(n, ec)) return n.string();
        Fail(at, refused + " '" + name +
                     "': absolute paths outside the include search path are refused");
    }
    bool escaped = false;
    for (const std::string &d : dirs) {
        fs::path p = (d.empty() ? fs::path(".") : fs::path(d)) / n;
        if (!fs::is_regular_file(p, ec)) continue;
        for (const std::string &root : dirs)
            if (inside(p, root)) return p.string();
        escaped = true;
    }
    if (escaped)
        Fail(at, refused + " '" + name +
                     "': it resolves outside the include search path ("
                     "'..' or a symbolic link leaving the scene's folder, -L folders and POV-Ray's "
                     "library paths is refused)");
    std::string searched;
    for (const std::string &d : dirs)
        searched += (searched.empty() ? "" : ", ") + (d.empty() ? "." : d);
    Fail(at, "cannot find " + what + " '" + name + "' (searched " + searched + ")");
}

void TokenStream::IncludeFile(const Token &at, const std::string &name) {
    int depth = 0;
    for (const Frame &f : frames_) depth += f.isInclude;
    if (depth >= opt_.maxIncludeDepth)
        Fail(at, "#include nested deeper than " + std::to_string(opt_.maxIncludeDepth) +
                     " files (an include cycle?; " +
                     LimitNote("sdl_include_depth", opt_.maxIncludeDepth) + ")");
    std::string path = ResolveFile(at, name, "include file");
    std::string text;
    if (!ReadWholeFile(path, text)) Fail(at, "cannot read include file '" + path + "'");
    // Each include is tokenized once and re-used (shapes.inc is included by many files).
    int index = -1;
    for (size_t i = 0; i < files_.size(); ++i)
        if (files_[i].path == path) index = int(i);
    if (index < 0) {
        index = AddFile(path, text);
        files_[index].includeName = name;
    }
    Frame fr;
    fr.file = index;
    fr.end = files_[index].tokens.size() - 1;
    fr.isInclude = true;
    fr.ownsScope = true;
    fr.caller = at;
    frames_.push_back(std::move(fr));
    scopes_.emplace_back();  // #local in an include file is local to it
}

void TokenStream::PopFrame() {
    Frame &f = frames_.back();
    if (!f.conds.empty()) {
        const Cond &c = f.conds.back();
        Fail(c.where, "#" + c.where.text + " is not closed by #end before the end of " +
                          (f.isMacro ? "macro " + f.macroName : std::string("the file")));
    }
    if (f.ownsScope) scopes_.pop_back();
    if (f.isMacro) --macroDepth_;
    frames_.pop_back();
}

// ---- messages ----------------------------------------------------------------------------------

FileLoc TokenStream::Loc(const Token &t) const {
    FileLoc loc;
    if (t.file >= 0 && t.file < int(files_.size())) loc.file = files_[t.file].path;
    loc.line = t.line;
    loc.column = t.column;
    return loc;
}

std::string TokenStream::Chain() const {
    std::string s;
    // Deep recursion: the innermost and outermost calls, the middle counted.
    const size_t n = frames_.size() - 1, keep = 6;
    for (size_t i = frames_.size(); i-- > 1;) {
        size_t fromTop = frames_.size() - 1 - i;
        if (n > 2 * keep && fromTop == keep)
            s += "\n  ... " + std::to_string(n - 2 * keep) + " more";
        if (n > 2 * keep && fromTop >= keep && fromTop < n - keep) continue;
        const Frame &f = frames_[i];
        std::string where = Loc(f.caller).ToString();
        if (f.isMacro)
            s += "\n  in macro " + f.macroName + " called at " + where;
        else if (f.isInclude)
            s += "\n  included from " + where;
    }
    return s;
}

void TokenStream::Fail(const Token &at, const std::string &message) const {
    throw SceneError(Loc(at), message + Chain());
}

void TokenStream::Warn(const Token &at, const std::string &message) {
    result_.warnings.push_back(Loc(at).ToString() + ": warning: " + message);
}

// ---- the token stream --------------------------------------------------------------------------

const Token &TokenStream::RawNext() {
    Frame &f = frames_.back();
    if (f.pos >= f.end) {
        const Token &last = files_[f.file].tokens[f.end];
        Fail(last, f.isMacro ? "unexpected end of macro " + f.macroName
                             : std::string("unexpected end of file inside a directive"));
    }
    return files_[f.file].tokens[f.pos++];
}

Token TokenStream::Next() {
    Token t = NextToken();
    // The tokens returned, for RecordEdit: a short history is enough (Unget undoes a read-ahead
    // of a few tokens at most).
    if (taken_.size() >= 256) taken_.erase(taken_.begin(), taken_.begin() + 128);
    taken_.push_back({t.file, t.end, t.IsPunct("}")});
    return t;
}

Token TokenStream::NextToken() {
    while (true) {
        if (!pushback_.empty()) {
            Token t = std::move(pushback_.back());
            pushback_.pop_back();
            return t;
        }
        Frame &f = frames_.back();
        if (f.pos >= f.end) {
            if (frames_.size() == 1) {
                if (!f.conds.empty()) PopFrame();  // reports the unclosed directive
                return files_[f.file].tokens[f.end];
            }
            PopFrame();
            continue;
        }
        const Token &t = files_[f.file].tokens[f.pos++];
        if (++tokensRead_ > opt_.maxTokens)
            Fail(t, "more than " + std::to_string(opt_.maxTokens) +
                        " tokens read (a runaway loop or recursion?; " +
                        LimitNote("sdl_tokens", opt_.maxTokens) + ")");
        if (t.kind == TokKind::Directive) {
            Token d = t;
            // A directive met while reading another's arguments runs inside it: `#debug
            // concat(" ", #end ...)` in a #while loops back into the #debug, a recursion one
            // level deeper per turn. So it counts as nesting, and the nesting limit stops it
            // before the stack runs out (PovSdl.DirectivesInsideDirectiveArgumentsAreNesting).
            Nest guard(*this, d);
            HandleDirective(d);
            continue;
        }
        if (t.kind == TokKind::Identifier) {
            Value *v = Lookup(t.text);
            if (v && v->Kind() == VKind::Macro) {
                Token name = t;
                std::shared_ptr<MacroDef> m = std::get<std::shared_ptr<MacroDef>>(v->d);
                CallMacro(name, *m);
                continue;
            }
        }
        return t;
    }
}

Token TokenStream::Peek() {
    Token t = Next();
    Unget(t);
    return t;
}

void TokenStream::Unget(Token t) {
    if (!taken_.empty()) taken_.pop_back();
    pushback_.push_back(std::move(t));
}

void TokenStream::RecordEdit(const Token &start, PovSourceEdit::Kind kind, bool block) {
    if (!sourceProblem_.empty()) return;
    const Taken last = taken_.empty() ? Taken{} : taken_.back();
    if (start.file < 0 || last.file != start.file || last.end <= start.begin ||
        (block && !last.closeBrace)) {
        sourceProblem_ = Loc(start).ToString() + ": the '" + start.text +
                         "' here does not end in the file it starts in (a macro or an include "
                         "splits it), so the scene cannot be written back with it replaced";
        return;
    }
    files_[size_t(start.file)].edits.push_back({kind, start.begin, last.end});
}

void TokenStream::BuildSource() {
    PovSource &src = result_.source;
    src = PovSource{};
    src.problem = sourceProblem_;
    for (size_t i = 0; i < files_.size(); ++i) {
        File &f = files_[i];
        std::sort(f.edits.begin(), f.edits.end(),
                  [](const PovSourceEdit &a, const PovSourceEdit &b) {
                      return a.begin != b.begin ? a.begin < b.begin : a.end > b.end;
                  });
        // The same place read twice (a macro called twice, an object declared once and used
        // twice) is one edit; two different edits of one place, or overlapping ones, are a
        // problem.
        std::vector<PovSourceEdit> kept;
        for (const PovSourceEdit &e : f.edits) {
            if (!kept.empty() && kept.back().begin == e.begin && kept.back().end == e.end &&
                kept.back().kind == e.kind)
                continue;
            if (!kept.empty() && e.begin < kept.back().end && src.problem.empty())
                src.problem = f.path + ": two replacements of one place of the source (bytes " +
                              std::to_string(e.begin) + "..." + std::to_string(e.end) + ")";
            kept.push_back(e);
        }
        if (i > 0 && kept.empty()) continue;
        if (i > 0 && src.problem.empty()) {
            const fs::path name(f.includeName);
            bool escapes = name.is_absolute();
            for (const auto &part : name) escapes = escapes || part == "..";
            if (escapes)
                src.problem = f.path + ": an include named '" + f.includeName +
                              "' (absolute, or with '..') has to be replaced, and a replacement "
                              "cannot take its place";
        }
        src.files.push_back({f.path, f.includeName, f.text, std::move(kept)});
    }
}

const Token *TokenStream::RawPeek() const {
    if (!pushback_.empty()) return &pushback_.back();
    const Frame &f = frames_.back();
    if (f.pos >= f.end) return nullptr;
    return &files_[f.file].tokens[f.pos];
}

bool TokenStream::AcceptPunct(std::string_view p) {
    Token t = Next();
    if (t.IsPunct(p)) return true;
    Unget(std::move(t));
    return false;
}

bool TokenStream::AcceptWord(std::string_view w) {
    Token t = Next();
    if (t.IsWord(w)) return true;
    Unget(std::move(t));
    return false;
}

namespace {
std::string Describe(const Token &t) {
    switch (t.kind) {
        case TokKind::End:
            return "the end of the file";
        case TokKind::String:
            return "string \"" + t.text + "\"";
        case TokKind::Directive:
            return "#" + t.text;
        default:
            return "'" + t.text + "'";
    }
}
}  // namespace

void TokenStream::ExpectPunct(std::string_view p, std::string_view what) {
    Token t = Next();
    if (!t.IsPunct(p))
        Fail(t, "expected '" + std::string(p) + "' " + std::string(what) + ", got " + Describe(t));
}

void TokenStream::SkipBlock(const Token &kw) {
    ExpectPunct("{", "after " + kw.text);
    SkipBlockBody(kw);
}

void TokenStream::SkipBlockBody(const Token &kw) {
    int depth = 0;
    while (true) {
        Token x = Next();
        if (x.kind == TokKind::End) Fail(kw, kw.text + " block not closed");
        if (x.IsPunct("{")) ++depth;
        if (x.IsPunct("}") && depth-- == 0) return;
    }
}

Token TokenStream::ExpectIdentifier(std::string_view what) {
    Token t = Next();
    if (t.kind != TokKind::Identifier)
        Fail(t, "expected " + std::string(what) + ", got " + Describe(t));
    return t;
}

// ---- symbols -----------------------------------------------------------------------------------

Value *TokenStream::Lookup(const std::string &name) {
    for (size_t i = scopes_.size(); i-- > 0;) {
        auto it = scopes_[i].find(name);
        if (it != scopes_[i].end()) return &it->second;
    }
    return nullptr;
}

void TokenStream::Declare(const std::string &name, Value v, bool local, const Token &at) {
    if (IsReservedWord(name)) Fail(at, "'" + name + "' is a reserved word and cannot be declared");
    if (local) {
        scopes_.back()[name] = v;
        WriteThrough(scopes_.size() - 1, name, v);
        return;
    }
    // #declare changes the innermost existing identifier, else creates a global one.
    for (size_t i = scopes_.size(); i-- > 0;) {
        auto it = scopes_[i].find(name);
        if (it != scopes_[i].end()) {
            it->second = v;
            WriteThrough(i, name, v);
            return;
        }
    }
    scopes_.front()[name] = std::move(v);
}

// An assignment to a by-reference macro parameter also assigns what the caller passed (and, if
// that is a parameter passed by reference in turn, its caller's identifier).
void TokenStream::WriteThrough(size_t scope, std::string name, const Value &v) {
    for (size_t hops = 0; hops < frames_.size(); ++hops) {
        const Frame *owner = nullptr;
        for (const Frame &f : frames_)
            if (f.isMacro && f.scope == scope) owner = &f;
        if (!owner) return;
        auto ref = owner->byRef.find(name);
        if (ref == owner->byRef.end()) return;
        auto target = scopes_[ref->second.first].find(ref->second.second);
        if (target == scopes_[ref->second.first].end()) return;
        target->second = v;
        scope = ref->second.first;
        name = ref->second.second;
    }
}

// ---- directives --------------------------------------------------------------------------------

namespace {
bool OpensBlock(const std::string &d) {
    return d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" ||
           d == "switch" || d == "macro";
}
}  // namespace

// Skips raw tokens to the #end closing the current block (or, with stopAtElse, to an #else or
// #elseif of this block, or a #case/#range/#else of a #switch). Returns the directive found.
void TokenStream::SkipToBranchEnd(const Token &from, bool stopAtElse, std::string *found) {
    int depth = 0;
    Frame &f = frames_.back();
    while (true) {
        if (f.pos >= f.end)
            Fail(from, "#" + from.text + " is not closed by #end before the end of " +
                           (f.isMacro ? "macro " + f.macroName : std::string("the file")));
        const Token &t = files_[f.file].tokens[f.pos++];
        if (t.kind != TokKind::Directive) continue;
        if (OpensBlock(t.text)) {
            ++depth;
        } else if (t.text == "end") {
            if (depth == 0) {
                *found = "end";
                return;
            }
            --depth;
        } else if (depth == 0 && stopAtElse &&
                   (t.text == "else" || t.text == "elseif" || t.text == "case" ||
                    t.text == "range")) {
            *found = t.text;
            return;
        }
    }
}

namespace {
bool Truth(double v) { return std::fabs(v) > 1e-10; }  // POV-Ray's "true" test on floats
}  // namespace

double TokenStream::DirectiveCondition(const std::string &d) {
    ExpectPunct("(", "after #" + d);
    double v = ReadCondition("a condition");
    ExpectPunct(")", "closing the condition of #" + d);
    return v;
}

// #if (and its #elseif and #else): skips to the first branch whose condition holds.
void TokenStream::DirectiveIf(const Token &t, const std::string &d) {
    double v = DirectiveCondition(d);
    Cond c(Cond::Kind::If);
    c.where = t;
    while (!Truth(v)) {
        std::string found;
        SkipToBranchEnd(t, true, &found);
        if (found == "end") return;
        if (found == "else") {
            c.kind = Cond::Kind::Else;
            break;
        }
        if (found == "elseif") {
            v = DirectiveCondition(d);
            continue;
        }
        Fail(t, "#" + found + " inside #if");
    }
    frames_.back().conds.push_back(c);
}

// #ifdef and #ifndef, of a name or an array element.
void TokenStream::DirectiveIfdef(const Token &t, const std::string &d) {
    ExpectPunct("(", "after #" + d);
    Token name = RawNext();  // not expanded: the name of a macro is tested, not called
    if (name.kind != TokKind::Identifier) Fail(name, "expected an identifier in #" + d);
    bool defined = Lookup(name.text) != nullptr;
    if (defined && AcceptPunct("[")) {  // an array element
        Value *v = Lookup(name.text);
        std::vector<int> idx;
        do {
            idx.push_back(int(ReadCondition("an array index")));
            ExpectPunct("]", "closing the index");
        } while (AcceptPunct("["));
        defined = false;
        if (v->Kind() == VKind::Array) {
            const Array &a = *std::get<std::shared_ptr<Array>>(v->d);
            if (idx.size() == a.dims.size()) {
                size_t flat = 0;
                bool ok = true;
                for (size_t i = 0; i < idx.size(); ++i) {
                    ok = ok && idx[i] >= 0 && idx[i] < a.dims[i];
                    flat = flat * a.dims[i] + idx[i];
                }
                defined = ok && a.items[flat].has_value();
            }
        }
    }
    ExpectPunct(")", "closing #" + d);
    bool take = d == "ifdef" ? defined : !defined;
    Cond c(Cond::Kind::If);
    c.where = t;
    if (!take) {
        std::string found;
        SkipToBranchEnd(t, true, &found);
        while (found == "elseif") {
            if (Truth(DirectiveCondition(d))) break;
            SkipToBranchEnd(t, true, &found);
        }
        if (found == "end") return;
        if (found == "else") c.kind = Cond::Kind::Else;
    }
    frames_.back().conds.push_back(c);
}

// #else or #elseif reached while reading a taken branch: the rest of the #if is skipped.
void TokenStream::DirectiveElse(const Token &t, const std::string &d) {
    Frame &f = frames_.back();
    if (f.conds.empty()) Fail(t, "#" + d + " without #if");
    Cond &c = f.conds.back();
    if (c.kind == Cond::Kind::If) {
        // The taken branch ends here: skip the rest of the #if.
        std::string found;
        while (true) {
            SkipToBranchEnd(t, false, &found);
            if (found == "end") break;
        }
        frames_.back().conds.pop_back();
    } else if (c.kind == Cond::Kind::Switch && d == "else") {
        // Falling through from a matched #case into #else.
    } else {
        Fail(t, "#" + d + " here is not part of an #if");
    }
}

void TokenStream::DirectiveWhile(const Token &t, const std::string &d) {
    Frame &f = frames_.back();
    Cond c(Cond::Kind::While);
    c.where = t;
    c.condPos = f.pos;
    if (Truth(DirectiveCondition(d))) {
        frames_.back().conds.push_back(c);
    } else {
        std::string found;
        SkipToBranchEnd(t, false, &found);
    }
}

void TokenStream::DirectiveFor(const Token &t) {
    ExpectPunct("(", "after #for");
    Token var = Next();
    if (var.kind != TokKind::Identifier) Fail(var, "expected the loop variable of #for");
    ExpectPunct(",", "after the loop variable");
    double start = ReadCondition("the start value");
    ExpectPunct(",", "after the start value");
    double end = ReadCondition("the end value");
    double step = 1;
    if (AcceptPunct(",")) step = ReadCondition("the step");
    ExpectPunct(")", "closing #for");
    if (step == 0) Fail(t, "#for with a step of 0 never ends");
    Cond c(Cond::Kind::For);
    c.where = t;
    c.forVar = var.text;
    c.forEnd = end;
    c.forStep = step;
    c.condPos = frames_.back().pos;
    Declare(var.text, Value{Num::Float(start)}, Lookup(var.text) == nullptr, var);
    if (step > 0 ? start <= end + kPovEpsilon : start >= end - kPovEpsilon) {
        frames_.back().conds.push_back(c);
    } else {
        std::string found;
        SkipToBranchEnd(t, false, &found);
    }
}

// #switch: finds the first #case or #range that matches (or #else).
void TokenStream::DirectiveSwitch(const Token &t, const std::string &d) {
    double v = DirectiveCondition(d);
    Cond c(Cond::Kind::Switch);
    c.where = t;
    c.switchValue = v;
    frames_.back().conds.push_back(c);
    // Find the first clause that matches.
    while (true) {
        std::string found;
        SkipToBranchEnd(t, true, &found);
        if (found == "end") {
            frames_.back().conds.pop_back();
            break;
        }
        if (found == "else") {
            frames_.back().conds.back().matched = true;
            break;
        }
        bool match = false;
        if (found == "case") {
            match = std::fabs(DirectiveCondition(d) - v) < kPovEpsilon;
        } else if (found == "range") {
            ExpectPunct("(", "after #range");
            double lo = ReadCondition("the low end");
            ExpectPunct(",", "between the ends of #range");
            double hi = ReadCondition("the high end");
            ExpectPunct(")", "closing #range");
            match = v >= lo && v <= hi;
        } else {
            Fail(t, "#elseif inside #switch");
        }
        if (match) {
            frames_.back().conds.back().matched = true;
            break;
        }
    }
}

// #case or #range reached while reading a matched clause: POV-Ray falls through.
void TokenStream::DirectiveCase(const Token &t, const std::string &d) {
    Frame &f = frames_.back();
    // Reached while reading a matched clause: POV-Ray falls through.
    if (f.conds.empty() || f.conds.back().kind != Cond::Kind::Switch)
        Fail(t, "#" + d + " outside #switch");
    if (d == "case") {
        DirectiveCondition(d);
    } else {
        ExpectPunct("(", "after #range");
        ReadCondition("the low end");
        ExpectPunct(",", "between the ends of #range");
        ReadCondition("the high end");
        ExpectPunct(")", "closing #range");
    }
}

// #break: leaves the innermost #switch, #while or #for.
void TokenStream::DirectiveBreak(const Token &t) {
    Frame &f = frames_.back();
    // Leaves the innermost #switch, #while or #for.
    int k = int(f.conds.size()) - 1;
    while (k >= 0 && f.conds[k].kind != Cond::Kind::Switch &&
           f.conds[k].kind != Cond::Kind::While && f.conds[k].kind != Cond::Kind::For)
        --k;
    if (k < 0) Fail(t, "#break outside #switch, #while or #for");
    int above = int(f.conds.size()) - 1 - k;
    for (int i = 0; i <= above; ++i) {
        std::string found;
        SkipToBranchEnd(t, false, &found);
    }
    frames_.back().conds.erase(frames_.back().conds.begin() + k, frames_.back().conds.end());
}

// #macro: records the body and skips it; macros are global, as POV-Ray keeps them.
void TokenStream::DirectiveMacro(const Token &t) {
    Token name = RawNext();
    if (name.kind != TokKind::Identifier) Fail(name, "expected the macro's name");
    auto m = std::make_shared<MacroDef>();
    m->name = name.text;
    m->where = name;
    if (!RawNext().IsPunct("(")) Fail(name, "expected '(' after the macro's name");
    while (true) {
        Token p = RawNext();
        if (p.IsPunct(")")) break;
        if (p.kind != TokKind::Identifier) Fail(p, "expected a parameter name");
        m->params.push_back(p.text);
        Token sep = RawNext();
        if (sep.IsPunct(")")) break;
        if (!sep.IsPunct(",")) Fail(sep, "expected ',' or ')' in the parameter list");
    }
    m->file = frames_.back().file;
    m->begin = frames_.back().pos;
    std::string found;
    SkipToBranchEnd(t, false, &found);
    m->end = frames_.back().pos - 1;  // the #end itself is not part of the body
    // Macros are global, as POV-Ray keeps them.
    Value v;
    v.d = m;
    scopes_.front()[m->name] = std::move(v);
}

bool TokenStream::HandleDirective(const Token &t) {
    const std::string &d = t.text;
    if (d == "include") {
        std::string name = ReadString("the include file's name");
        IncludeFile(t, name);
    } else if (d == "declare" || d == "local") {
        ParseDeclare(t, d == "local");
    } else if (d == "undef") {
        Token name = RawNext();
        if (name.kind != TokKind::Identifier) Fail(name, "expected an identifier after #undef");
        for (size_t i = scopes_.size(); i-- > 0;)
            if (scopes_[i].erase(name.text)) break;
    } else if (d == "if") {
        DirectiveIf(t, d);
    } else if (d == "ifdef" || d == "ifndef") {
        DirectiveIfdef(t, d);
    } else if (d == "else" || d == "elseif") {
        DirectiveElse(t, d);
    } else if (d == "while") {
        DirectiveWhile(t, d);
    } else if (d == "for") {
        DirectiveFor(t);
    } else if (d == "switch") {
        DirectiveSwitch(t, d);
    } else if (d == "case" || d == "range") {
        DirectiveCase(t, d);
    } else if (d == "break") {
        DirectiveBreak(t);
    } else if (d == "end") {
        EndDirective(t);
    } else if (d == "macro") {
        DirectiveMacro(t);
    } else if (d == "version") {
        languageVersion_ = ReadFloat("a version number");
        AcceptPunct(";");
    } else if (d == "debug" || d == "warning" || d == "render" || d == "statistics") {
        std::string s = ReadString("a message");
        if (d == "warning") Warn(t, s);
        if (opt_.debugOut)
            opt_.debugOut(s);
        else
            std::fputs(s.c_str(), stderr);
    } else if (d == "error") {
        std::string s = ReadString("a message");
        Fail(t, "#error: " + s);
    } else if (d == "default") {
        ReadDefault(t);
    } else if (d == "fopen" || d == "fclose" || d == "read" || d == "write" || d == "append") {
        Fail(t, "#" + d +
                    ": file input and output are refused (POV-Ray's I/O restrictions; "
                    "zeroset reads only the scene and its includes)");
    } else {
        Fail(t, "unknown directive #" + d);
    }
    return true;
}

void TokenStream::EndDirective(const Token &t) {
    Frame &f = frames_.back();
    if (f.conds.empty()) Fail(t, "#end without #if, #while, #for, #switch or #macro");
    Cond &c = f.conds.back();
    switch (c.kind) {
        case Cond::Kind::If:
        case Cond::Kind::Else:
        case Cond::Kind::Switch:
        case Cond::Kind::Case:
            f.conds.pop_back();
            break;
        case Cond::Kind::While: {
            if (++c.iterations > opt_.maxLoopIterations)
                Fail(c.where, "#while ran more than " + std::to_string(opt_.maxLoopIterations) +
                                  " times (a runaway loop?; " +
                                  LimitNote("sdl_loop", opt_.maxLoopIterations) + ")");
            Cond keep = c;
            f.conds.pop_back();
            f.pos = keep.condPos;
            ExpectPunct("(", "after #while");
            double v = ReadCondition("a condition");
            ExpectPunct(")", "closing the condition of #while");
            if (Truth(v)) {
                frames_.back().conds.push_back(keep);
            } else {
                std::string found;
                SkipToBranchEnd(keep.where, false, &found);
            }
            break;
        }
        case Cond::Kind::For: {
            if (++c.iterations > opt_.maxLoopIterations)
                Fail(c.where, "#for ran more than " + std::to_string(opt_.maxLoopIterations) +
                                  " times (a runaway loop?; " +
                                  LimitNote("sdl_loop", opt_.maxLoopIterations) + ")");
            Value *v = Lookup(c.forVar);
            if (!v || v->Kind() != VKind::Num)
                Fail(c.where, "the #for variable " + c.forVar + " was changed to a non-float");
            double next = std::get<Num>(v->d).c[0] + c.forStep;
            std::get<Num>(v->d).c[0] = next;
            if (c.forStep > 0 ? next <= c.forEnd + kPovEpsilon : next >= c.forEnd - kPovEpsilon)
                f.pos = c.condPos;
            else
                f.conds.pop_back();
            break;
        }
    }
}

void TokenStream::CallMacro(const Token &nameTok, const MacroDef &m) {
    if (macroDepth_ >= opt_.maxMacroDepth)
        Fail(nameTok, "macro calls nested deeper than " + std::to_string(opt_.maxMacroDepth) +
                          " (runaway recursion in " + m.name + "?; " +
                          LimitNote("sdl_macro_depth", opt_.maxMacroDepth) + ")");
    ExpectPunct("(", "after the macro name " + m.name);
    std::map<std::string, Value> args;
    std::map<std::string, std::pair<size_t, std::string>> byRef;
    size_t count = 0;
    if (!AcceptPunct(")")) {
        while (true) {
            Token start = Peek();
            // A lone identifier (followed by ',' or ')') is passed by reference.
            if (start.kind == TokKind::Identifier && count < m.params.size() &&
                pushback_.size() == 1) {
                const Frame &f = frames_.back();
                const Token *after = f.pos < f.end ? &files_[f.file].tokens[f.pos] : nullptr;
                if (after && (after->IsPunct(",") || after->IsPunct(")")))
                    for (size_t i = scopes_.size(); i-- > 0;)
                        if (scopes_[i].count(start.text)) {
                            byRef[m.params[count]] = {i, start.text};
                            break;
                        }
            }
            Value v = ReadDeclaredValue();
            if (count < m.params.size()) args[m.params[count]] = std::move(v);
            ++count;
            if (AcceptPunct(")")) break;
            ExpectPunct(",", "between the arguments of " + m.name);
        }
    }
    if (count != m.params.size())
        Fail(nameTok, "macro " + m.name + " expects " + std::to_string(m.params.size()) +
                          " argument" + (m.params.size() == 1 ? "" : "s") + ", got " +
                          std::to_string(count) + " (declared at " + Loc(m.where).ToString() + ")");
    Frame fr;
    fr.file = m.file;
    fr.pos = m.begin;
    fr.end = m.end;
    fr.isMacro = true;
    fr.ownsScope = true;
    fr.caller = nameTok;
    fr.macroName = m.name;
    fr.scope = scopes_.size();
    fr.byRef = std::move(byRef);
    // Tokens read ahead of the call belong after the macro's expansion.
    if (!pushback_.empty()) Fail(nameTok, "internal: tokens read ahead of a macro call");
    frames_.push_back(std::move(fr));
    scopes_.push_back(std::move(args));
    ++macroDepth_;
}

void TokenStream::ParseDeclare(const Token &t, bool local) {
    Token name = RawNext();
    if (name.kind != TokKind::Identifier)
        Fail(name, "expected an identifier after #" + t.text + ", got '" + name.text + "'");
    if (name.text == "deprecated") {
        // #declare deprecated [once] "message" Name = ...: POV-Ray warns when Name is used.
        Token n = RawNext();
        if (n.IsWord("once")) n = RawNext();
        if (n.kind != TokKind::String) Fail(n, "expected the deprecation message");
        name = RawNext();
        if (name.kind != TokKind::Identifier)
            Fail(name, "expected an identifier after the message");
    }
    std::vector<int> index;
    Token eq = RawNext();
    while (eq.IsPunct("[")) {
        index.push_back(int(std::floor(ReadCondition("an array index"))));
        ExpectPunct("]", "closing the array index");
        eq = Next();
    }
    if (!eq.IsPunct("=")) Fail(eq, "expected '=' after #" + t.text + " " + name.text);
    Value v = ReadDeclaredValue();
    // The optional ';': looked for without running directives, so that a following #declare is
    // not executed before this one (POV-Ray's Ok_To_Declare = false around it).
    if (const Token *n = RawPeek(); n && n->IsPunct(";")) Next();
    if (index.empty()) {
        Declare(name.text, std::move(v), local, name);
        return;
    }
    Value *arr = Lookup(name.text);
    if (!arr || arr->Kind() != VKind::Array) Fail(name, name.text + " is not an array");
    Array &a = *std::get<std::shared_ptr<Array>>(arr->d);
    if (index.size() != a.dims.size())
        Fail(name, name.text + " has " + std::to_string(a.dims.size()) + " dimension(s), got " +
                       std::to_string(index.size()) + " index(es)");
    size_t flat = 0;
    for (size_t i = 0; i < index.size(); ++i) {
        if (index[i] < 0 || index[i] >= a.dims[i])
            Fail(name, "array index " + std::to_string(index[i]) + " out of range [0, " +
                           std::to_string(a.dims[i] - 1) + "] for " + name.text);
        flat = flat * a.dims[i] + index[i];
    }
    a.items[flat] = std::move(v);
}

}  // namespace zs::pov
