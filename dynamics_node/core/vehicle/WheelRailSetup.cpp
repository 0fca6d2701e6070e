#include "dynamics_node/core/vehicle/WheelRailSetup.hpp"

#include "dynamics_node/core/profiles/ProfileCatalog.hpp"

namespace railcosim::dynamics::vehicle {

WheelRailSetup::WheelRailSetup(const WheelRailSpec& spec,
                               const contact::ContactTableSource* tableSource)
    : spec_(spec) {
  wheel_ = profiles::ProfileCatalog::wheel(spec.wheelProfile);
  rail_ = profiles::ProfileCatalog::rail(spec.railProfile);
  contact::WheelsetTrackParams p;
  p.gauge_mm = spec.gauge_mm;
  p.flangeBack_mm = spec.flangeBack_mm;
  p.r0_mm = spec.r0_mm;
  p.inclination_rad = spec.inclination_rad;
  p.validate();
  geometry_ = std::make_unique<contact::ContactGeometry>(*wheel_, *rail_, *wheel_, *rail_, p);
  const contact::ElasticMaterial material;
  const contact::ContactTableGrid grid;
  table_ = tableSource ? tableSource->table(*geometry_, material, grid)
                       : std::make_unique<contact::ContactTable>(*geometry_, material, grid);
  contact::ContactForceParams fp;
  fp.friction = spec.friction;
  fp.model = spec.creepModel;
  contact_ = std::make_unique<contact::WheelRailContact>(*table_, fp);
}

}  // namespace railcosim::dynamics::vehicle
