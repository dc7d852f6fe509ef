// Reading one YAML (or JSON) document with yaml-cpp 0.7, safely, and its values with located
// errors. Shared by the native scene importer and the campaign file (validate/campaign.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/model/scene.h"

namespace zs {

// The one document in `text`, or an undefined node for an empty file. Throws SceneError at
// "file:line:col" for a syntax error, for nesting past yaml-cpp's depth limit (followed by
// `depthNote(depth)` when given, in parentheses), and for a second document ("`what` holds one
// YAML document").
YAML::Node LoadYamlDocument(std::string_view text, const std::string &file, const std::string &what,
                            const std::function<std::string(int)> &depthNote = {});

// yaml-cpp's 0-based mark as a 1-based FileLoc (0: unknown).
FileLoc YamlLoc(const std::string &file, const YAML::Mark &mark);

// Typed values of one YAML file, each checked where it is written: every error is a SceneError at
// the value's file:line:col, in one style ("expected WHAT, got WHAT-IT-IS"; "NAME must be ...,
// got VALUE"). A map's keys are checked against the keys its reader knows, so a key that nothing
// reads is an error and a typo never passes silently (pbrt's and Mitsuba's rule). Used by the
// native scene reader, its blob and superquadric kinds, and the campaign file.
class YamlReader {
  public:
    using Keys = std::initializer_list<const char *>;

    // `text`, the file's text, only serves OffsetLoc; it must outlive the reader.
    explicit YamlReader(std::string file, std::string_view text = {})
        : file_(std::move(file)), text_(text) {}

    const std::string &File() const { return file_; }

    // ---- places and messages
    FileLoc Loc(const YAML::Node &n) const { return YamlLoc(file_, n.Mark()); }
    // A byte offset inside a scalar's value, as a place in the file: exact for single-line plain
    // and quoted scalars (without escapes) and for literal blocks ('|'); otherwise the scalar's
    // own place.
    FileLoc OffsetLoc(const YAML::Node &n, size_t offset) const;
    // At `n`; for an empty value (whose own mark is wherever the next token starts), at its key.
    [[noreturn]] void Fail(const YAML::Node &n, const std::string &message) const;
    // "nothing", "a map", "a list of 3", or the scalar in quotes.
    static std::string Describe(const YAML::Node &n);
    static std::string JoinKeys(Keys keys);  // "a, b, c"
    static std::string JoinKeys(const std::vector<const char *> &keys);
    // Remembers that `value` (if empty) is reported at `key`; CheckKeys does it for each entry.
    void NoteEmpty(const YAML::Node &key, const YAML::Node &value) const;

    // ---- maps and lists
    // Keys must be plain names, each once, and among `allowed`; `where` names the map in messages.
    void CheckKeys(const YAML::Node &map, const std::string &where, Keys allowed) const;
    void CheckKeys(const YAML::Node &map, const std::string &where,
                   const std::vector<const char *> &allowed) const;
    std::string KeyName(const YAML::Node &key) const;
    void ExpectMap(const YAML::Node &n, const std::string &what) const;
    void ExpectList(const YAML::Node &n, const std::string &what) const;
    // A scalar, or a list of at least one scalar.
    std::vector<YAML::Node> Items(const YAML::Node &n, const std::string &what) const;

    // ---- scalars
    // A plain decimal: quoted scalars are strings, and hex, inf and nan are not numbers here.
    double Number(const YAML::Node &n) const;
    int Integer(const YAML::Node &n) const;  // a whole number within ±1e9
    bool Bool(const YAML::Node &n) const;    // true or false
    std::string String(const YAML::Node &n, const std::string &what = "a string") const;
    std::vector<double> Numbers(const YAML::Node &n, size_t count) const;
    Vec3 Vector(const YAML::Node &n) const;  // [x, y, z]
    RGB Color(const YAML::Node &n) const;    // [r, g, b], or one number for a grey
    double Positive(const YAML::Node &n, const std::string &what) const;  // finite and > 0
    double NumberIn(const YAML::Node &n, const std::string &what, double lo, double hi) const;
    int IntIn(const YAML::Node &n, const std::string &what, int lo, int hi) const;

  private:
    std::optional<double> Decimal(const YAML::Node &n) const;

    std::string file_;
    std::string_view text_;
    // The empty values met by CheckKeys, with their keys: where Fail reports them.
    mutable std::vector<std::pair<YAML::Node, YAML::Node>> emptyValues_;
};

}  // namespace zs
