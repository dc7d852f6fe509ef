#include "exporters/pov/pov_exporter.h"
// Placeholder: implemented on the exporter branch.
