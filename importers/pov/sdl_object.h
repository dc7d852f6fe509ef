// The SDL reader's fourth floor: objects, one reader per kind, as pbrt reads each shape in its
// own Create(). ParseObject reads the kind's head (the Read* for the kind, right after its '{'),
// the modifiers every kind shares (ReadModifiers), then the kind's finish (the Finish* beside
// its Read*, for the kinds that need one). What a kind carries from head to finish is in
// ObjectRead. Light sources and the camera are read here too.
#pragma once

#include <memory>

#include "importers/pov/sdl_texture.h"

namespace zs::pov {

class ObjectReader : public TextureReader {
  public:
    using TextureReader::TextureReader;

    bool IsObjectStart(const Token &t);
    // The object that starts at the keyword `start`; nullptr for a kind zeroset leaves out
    // (recorded in the result's skipped list).
    std::shared_ptr<ObjectVal> ParseObject(const Token &start);
    CameraVal ParseCamera(const Token &kw);

  private:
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
    void ReadObjectTexture(ObjectRead &read, const Token &t);
};

}  // namespace zs::pov
