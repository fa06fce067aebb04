#pragma once
// uavsim.export and uavsim.import_threats: thin calls of the geo library's public functions
// (src/geo: export.h, threat_import.h, run_record.h).
#include <pybind11/pybind11.h>

namespace uav::python {

/// Adds export and import_threats to the module.
void bindGeo(pybind11::module_& m);

}  // namespace uav::python
