// The SDL reader's top floor: the scene. Reads the top level (objects, camera, background,
// global_settings), the values #declare and macro arguments accept (any expression, object,
// texture, camera, transform, array or function), and assembles the scene model.
#pragma once

#include <string>
#include <string_view>

#include "importers/pov/sdl_object.h"

namespace zs::pov {

class Parser final : public ObjectReader {
  public:
    using ObjectReader::ObjectReader;
    void ParseFile(const std::string &path);
    void ParseText(std::string_view text, const std::string &name);

  protected:
    Value ReadDeclaredValue() final { return ParseRValue(); }
    void ResolveSceneNoise(PatternDesc &pat) final;

  private:
    void ParseTopLevel(const Token &t);
    Value ParseRValue();
    Value ParseArrayDecl(const Token &kw);
    void AddObject(const ObjectVal &o, const Token &at);
    void ReadSkySphere(const Token &kw);
    // sky_sphere { ... } after its keyword; what its pigments approximate into `approximations`.
    SkySphereDesc ParseSkySphere(const Token &kw, std::vector<std::string> &approximations);
    void ReadFog(const Token &kw);
    void ReadRainbow(const Token &kw);
    void Finish();

    bool sawCamera_ = false;
    int noiseGenerator_ = 0;
    int numberOfWaves_ = 10;  // global_settings { number_of_waves }
    std::string sceneName_;   // the file ParseText read  // global_settings { noise_generator }; 0:
                              // POV-Ray's default
};

}  // namespace zs::pov
