// Internals of the SDL importer, shared by sdl_stream.cpp (token stream and directives),
// sdl_expr.cpp (expressions) and sdl_scene.cpp (objects, textures, camera, lights).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "importers/pov/pov_importer.h"
#include "importers/pov/sdl_function.h"
#include "importers/pov/sdl_lexer.h"

namespace zs::pov {

// ---- values ----------------------------------------------------------------------------------

// Floats, vectors (2 to 5 components) and colours share POV-Ray's 5-component representation:
// a float used where a vector is expected is promoted to every component.
struct Num {
    int n = 1;  // 1 = float, 2..5 = vector
    bool color = false;  // r g b filter transmit
    double c[5] = {0, 0, 0, 0, 0};
    static Num Float(double v) {
        Num r;
        r.c[0] = v;
        return r;
    }
    static Num Vec(double x, double y, double z) {
        Num r;
        r.n = 3;
        r.c[0] = x, r.c[1] = y, r.c[2] = z;
        return r;
    }
    double At(int i) const { return n == 1 ? c[0] : (i < n ? c[i] : 0.0); }
    Vec3 V3() const { return {At(0), At(1), At(2)}; }
};

// Appearance: what the native Material holds, plus what the importer had to approximate.
struct Texture {
    Material m;
    double filter = 0, transmit = 0;
    std::vector<std::string> approximations;  // "pattern pigment 'granite' (average colour)"
};

struct ObjectVal;
struct Array;
struct Value;

struct CameraVal {
    CameraDesc desc;
    std::vector<TransformOp> transforms;
};

struct MacroDef {
    std::string name;
    std::vector<std::string> params;
    int file = -1;             // the token vector it lives in
    size_t begin = 0, end = 0;  // body tokens [begin, end), end at its #end
    Token where;
};

// A colour map: entries (value, colour); a pigment map's entries hold pigments' colours.
struct ColorMap {
    std::vector<std::pair<double, Num>> entries;
};

struct Opaque {  // a block the importer reads but does not model (normal, interior, media, ...)
    std::string kind;
};

using ValueData =
    std::variant<std::monostate, Num, std::string, std::shared_ptr<Array>,
                 std::shared_ptr<ObjectVal>, Texture, CameraVal, std::shared_ptr<FunctionDef>,
                 std::vector<TransformOp>, ColorMap, Opaque, std::shared_ptr<MacroDef>>;

enum class VKind { None, Num, String, Array, Object, Texture, Camera, Function, Transform,
                   ColorMap, Opaque, Macro };

struct Value {
    ValueData d;
    // Texture values also say which part they came from, so `pigment { P }` can take a
    // pigment identifier and `finish { F }` a finish identifier.
    enum class TexPart { Texture, Pigment, Finish };
    TexPart part = TexPart::Texture;
    VKind Kind() const { return VKind(d.index()); }
    const char *KindName() const;
};

struct Array {
    std::vector<int> dims;
    std::vector<std::optional<Value>> items;  // row-major
};

// An object under construction: the desc plus what POV-Ray keeps beside it.
struct ObjectVal {
    ObjectDesc desc;
    std::optional<Texture> texture;  // the object's own texture, if any
    bool isLight = false;
    LightDesc light;
    std::vector<LightDesc> lights;  // light sources inside a CSG
    bool hadTextureBlock = false;   // a second texture { } layers on top
    std::string povKind;            // the SDL keyword it was written with (sphere, cylinder, ...)
};

// ---- the parser ------------------------------------------------------------------------------

class Parser {
  public:
    Parser(const PovImportOptions &opt, PovImportResult &result);
    void ParseFile(const std::string &path);
    void ParseText(std::string_view text, const std::string &name);

    // ---- token stream (sdl_stream.cpp) ----
    Token Next();        // the next token after directives and macro calls
    Token Peek();
    // The next token as written, without running a directive or a macro (nullptr at the end
    // of a file or macro body): look-ahead that must not execute what follows.
    const Token *RawPeek() const;
    void Unget(Token t);
    bool AcceptPunct(std::string_view p);
    bool AcceptWord(std::string_view w);
    void ExpectPunct(std::string_view p, std::string_view what);
    Token ExpectIdentifier(std::string_view what);
    [[noreturn]] void Fail(const Token &at, const std::string &message) const;
    // Guards recursion (nested parentheses, objects, blocks): a depth limit, not a stack overflow.
    struct Nest {
        Parser &p;
        Nest(Parser &parser, const Token &at) : p(parser) {
            if (++p.nesting_ > p.opt_.maxNesting)
                p.Fail(at, "nested deeper than " + std::to_string(p.opt_.maxNesting) +
                               " levels (parentheses, vectors, objects, blocks or directives; " +
                               LimitNote("sdl_nesting", p.opt_.maxNesting) + ")");
        }
        ~Nest() { --p.nesting_; }
    };
    int nesting_ = 0;
    void Warn(const Token &at, const std::string &message);
    FileLoc Loc(const Token &t) const;

    // ---- symbols ----
    Value *Lookup(const std::string &name);
    void Declare(const std::string &name, Value v, bool local, const Token &at);

    // ---- expressions (sdl_expr.cpp) ----
    Value ParseExpr();                 // float / vector / colour / string
    Num ParseNum(std::string_view what);
    double ParseFloat(std::string_view what = "a float");
    // A float from a whole expression, comparisons, logic and ?: included (what POV-Ray reads
    // inside parentheses): directive conditions.
    double ParseCondition(std::string_view what);
    // A float inside < >, where '>' closes the list instead of comparing (poly, matrix).
    double ParseListFloat(std::string_view what);
    Vec3 ParseVector(std::string_view what = "a vector");
    Num ParseColor();                  // after `color`, `rgb`..., or an expression
    std::string ParseString(std::string_view what = "a string");
    bool ParseBool();                  // optional boolean after a flag keyword
    Value ParseRValue();  // what #declare and macro arguments accept
    std::shared_ptr<FunctionDef> ParseFunctionBody(std::vector<std::string> params, Token at);

    // ---- scene (sdl_scene.cpp) ----
    bool IsObjectStart(const Token &t);
    std::shared_ptr<ObjectVal> ParseObject(const Token &start);
    Texture ParseTextureBlock(const Token &kw, std::optional<Texture> base);
    // A pigment's contents without braces, up to `close` (consumed): pigment_map entries.
    Texture ParsePigmentBody(const Token &at, const char *close);
    Texture DefaultTexture() const { return defaultTexture_; }
    void ParseTopLevel(const Token &t);
    CameraVal ParseCamera(const Token &kw);
    std::vector<TransformOp> ParseTransformBlock(const Token &kw);
    bool ParseTransformModifier(const Token &t, std::vector<TransformOp> &ops);
    void AddObject(const ObjectVal &o, const Token &at);
    // Records what a texture approximates (and transparency, which is drawn opaque).
    void NoteTexture(const Texture &tex, const FileLoc &where);
    void Finish();

    // ---- the original's appearance (PovSource) ----
    // Records that the source from `start` (a block's keyword) to the last token taken is to be
    // replaced as `kind`. A block must end at its '}', in the file it starts in; anything else
    // makes the source unwritable (PovSource::problem), never a wrong edit.
    void RecordEdit(const Token &start, PovSourceEdit::Kind kind, bool block = true);

    const PovImportOptions &opt_;
    PovImportResult &result_;
    SceneDesc &scene_;

  private:
    friend class ExprParser;
    // Reading one object (sdl_scene.cpp): ParseObject reads the kind's head (ReadKindHead: one
    // Read* per kind, right after the '{'), the modifiers every kind shares, then the kind's
    // finish (FinishKind: the Finish* beside each Read* that needs one).
    struct ObjectRead;
    bool ReadObjectRef(ObjectRead &read);
    void ReadLightSource(ObjectRead &read);
    void ReadSphere(ObjectRead &read);
    void ReadBox(ObjectRead &read);
    void ReadPlane(ObjectRead &read);
    void ReadCylinderOrCone(ObjectRead &read);
    void FinishCylinderOrCone(ObjectRead &read);
    void ReadMesh(ObjectRead &read);
    void FinishMesh(ObjectRead &read);
    void ReadMesh2(ObjectRead &read);
    void FinishMesh2(ObjectRead &read);
    void ReadDisc(ObjectRead &read);
    void FinishDisc(ObjectRead &read);
    void ReadTorus(ObjectRead &read);
    void ReadQuadric(ObjectRead &read);
    void ReadPoly(ObjectRead &read);
    void ReadPolynomial(ObjectRead &read);
    void ReadSuperellipsoid(ObjectRead &read);
    void ReadBlob(ObjectRead &read);
    void ReadIsosurface(ObjectRead &read);
    bool FinishIsosurface(ObjectRead &read);
    void ReadCsg(ObjectRead &read);
    void FinishCsg(ObjectRead &read);
    bool ReadKindHead(ObjectRead &read);
    bool FinishKind(ObjectRead &read);
    void ReadModifiers(ObjectRead &read);
    struct Cond {
        enum class Kind { If, Else, While, For, Switch, Case };
        explicit Cond(Kind k) : kind(k) {}
        Kind kind;
        size_t condPos = 0;  // While: where the condition starts; For: the body start
        std::string forVar;
        double forEnd = 0, forStep = 1;
        long long iterations = 0;
        double switchValue = 0;
        bool matched = false;
        Token where;
    };
    struct Frame {
        int file = -1;
        size_t pos = 0, end = 0;
        bool isMacro = false, isInclude = false, ownsScope = false;
        Token caller;             // the #include or the macro call that opened it
        std::string macroName;
        std::vector<Cond> conds;
        // A macro's parameters given a bare identifier: POV-Ray passes those by reference, so
        // assigning the parameter assigns the caller's identifier (parameter -> scope, name).
        size_t scope = 0;
        std::map<std::string, std::pair<size_t, std::string>> byRef;
    };
    struct File {
        std::string path;
        std::string includeName;  // as the first #include of it named it
        std::string text;
        std::vector<Token> tokens;
        std::vector<PovSourceEdit> edits;
    };
    // The tokens Next() returned, newest last (Unget takes the newest back): the end of a block
    // just read, for RecordEdit.
    struct Taken {
        int file = -1;
        size_t end = 0;
        bool closeBrace = false;
    };
    std::vector<Taken> taken_;
    std::string sourceProblem_;
    void BuildSource();

    const Token &RawNext();  // without directives or macros
    Token NextToken();       // Next() without the record of what was taken
    bool HandleDirective(const Token &t);
    // One function per directive family; `d` is the directive's name as written.
    double DirectiveCondition(const std::string &d);  // "( condition )" after #d
    void DirectiveIf(const Token &t, const std::string &d);
    void DirectiveIfdef(const Token &t, const std::string &d);
    void DirectiveElse(const Token &t, const std::string &d);
    void DirectiveWhile(const Token &t, const std::string &d);
    void DirectiveFor(const Token &t);
    void DirectiveSwitch(const Token &t, const std::string &d);
    void DirectiveCase(const Token &t, const std::string &d);
    void DirectiveBreak(const Token &t);
    void DirectiveMacro(const Token &t);
    void SkipToBranchEnd(const Token &from, bool stopAtElse, std::string *found);
    void IncludeFile(const Token &at, const std::string &name);
    void CallMacro(const Token &nameTok, const MacroDef &m);
    void EndDirective(const Token &t);
    std::string ResolveInclude(const Token &at, const std::string &name);
    void PopFrame();
    void WriteThrough(size_t scope, std::string name, const Value &v);
    void ParseDeclare(const Token &t, bool local);
    void ParseDefault(const Token &t);
    Value ParseArrayDecl(const Token &kw);
    std::string Chain() const;
    int AddFile(const std::string &path, std::string_view text);

    std::vector<File> files_;
    std::vector<Frame> frames_;
    std::vector<Token> pushback_;
    std::vector<std::map<std::string, Value>> scopes_;
    long long tokensRead_ = 0;
    int macroDepth_ = 0;
    Texture defaultTexture_;
    std::vector<std::string> libraryPaths_;
    bool sawCamera_ = false;
    bool droppedTranslate_ = false;  // the import-drop-transform mutant (core/mutation.h)
    std::vector<uint32_t> randStreams_;  // seed() streams, read by rand()
    friend struct SceneBuilder;
};

// Helpers shared across the parser's files.
std::string FormatNumber(double v);
bool IsReservedWord(std::string_view w);

}  // namespace zs::pov
