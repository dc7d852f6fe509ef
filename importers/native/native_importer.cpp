#include "importers/native/native_importer.h"
// Placeholder: implemented on the scene branch.
