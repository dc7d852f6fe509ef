// The SDL reader's third floor: textures (pigment, finish, normal, texture, material, their maps
// and #default) and transforms. A texture is read into the native Material plus a note for each
// part it approximates; the notes are kept with the texture and reach the result only when an
// object uses it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "importers/pov/sdl_expr.h"

namespace zs::pov {

// The ops that undo `ops`: POV-Ray's `transform { ... inverse }` and the space a later
// clipped_by/bounded_by object is written in.
std::vector<TransformOp> InverseOps(const std::vector<TransformOp> &ops);

class TextureReader : public ExprReader {
  public:
    TextureReader(const PovImportOptions &opt, PovImportResult &result);

    // texture, pigment, finish or material { ... } after its keyword `kw`, over `base` (the
    // default texture when there is none).
    Texture ParseTextureBlock(const Token &kw, std::optional<Texture> base);
    // `texture { } texture { }`: `top` laid over `below` (its layers over below's), as POV-Ray
    // layers a later texture over an earlier one; `at` locates the too-many-layers error.
    Texture LayerOver(Texture top, const Texture &below, const Token &at);
    // Moves every pattern of the texture by t (core/model/material.h MovePatterns).
    static void TransformPatterns(Texture &tex, const Transform &t);
    // uv_mapping on a texture or an object: every layer's pigment at the texture coordinates.
    static void UvMapPigments(Texture &tex);
    // A pigment's contents without braces, up to `close` (consumed): pigment_map entries.
    Texture ParsePigmentBody(const Token &at, const char *close);
    // color_map, colour_map or pigment_map { ... } after its keyword `kw`; a pigment map's
    // entries hold their pigments' colours.
    // An average pigment's map (`average`) may leave its weights out (1).
    ColorMap ParseColorMap(const Token &kw, bool average = false);
    Texture DefaultTexture() const { return defaultTexture_; }
    std::vector<TransformOp> ParseTransformBlock(const Token &kw);
    // Reads a transform modifier (translate, rotate, scale, matrix, transform) starting at `t`
    // into `ops`; false, reading nothing, if `t` starts none.
    bool ParseTransformModifier(const Token &t, std::vector<TransformOp> &ops);
    // The material of an object with texture `tex` and interior `interior` (the texture's own,
    // from material { } or finish { ior }, where the object has none); records in the result
    // what the texture approximates.
    Material ObjectMaterial(const Texture &tex, const std::optional<InteriorVal> &interior);
    // interior { ... } after its keyword, over `base`.
    InteriorVal ParseInterior(const Token &kw, std::optional<InteriorVal> base);
    // Notes on `tex` that `what`, written at `at`, is approximated.
    void NoteApproximation(Texture &tex, const Token &at, const std::string &what) const;

  protected:
    void ReadDefault(const Token &t) final;  // #default { texture, pigment, finish, normal }
    void ReadFunctionPigment(const Token &kw, FunctionDef &fn) final;
    // global_settings { assumed_gamma } as read so far: image maps are decoded into the
    // working space in force where they are read, as POV-Ray decodes them.
    bool sawAssumedGamma_ = false;
    double assumedGamma_ = 1;

  private:
    friend struct TextureBuilder;
    Texture defaultTexture_;
    // image_map files read so far, by path and decoding.
    std::map<std::string, std::shared_ptr<const ImagePixels>> images_;
    bool droppedTranslate_ = false;  // the import-drop-transform mutant (core/mutation.h)
};

}  // namespace zs::pov
