#include "coupling/case_parameters.h"

#include "core/invalid_parameter.h"

#include <algorithm>

namespace pdamp::coupling
{
  void CaseParameters::validate() const
  {
    beam.validate();
    cavity.validate();
    particles.validate();
    material.validate();
    structure.validate();
    solid.validate();
    drive.validate();
    time.validate();
    steady.validate();
    sweep.validate();
    impact.validate();
    shake.validate();
    characterize.validate();

    // A sphere must fit the cavity; whether `count` of them fit is the fill's question (dem/).
    const double smallest = std::min({cavity.length, cavity.width, cavity.height});
    if (particles.count > 0 && !(particles.diameter < smallest))
      reject_parameter("particles/diameter", particles.diameter,
                       "must be smaller than the cavity's smallest inside dimension");
    if (!(drive.location < beam.length))
      reject_parameter("drive/location", drive.location, "must lie on the beam, below beam/length");
    if (!(cavity.setback < beam.length))
      reject_parameter("cavity/setback", cavity.setback, "must lie on the beam, below beam/length");
  }
} // namespace pdamp::coupling
