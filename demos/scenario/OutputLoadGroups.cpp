// SPDX-License-Identifier: MIT
#include "demos/scenario/OutputLoadGroups.h"

namespace hullwave::scenario {

int outputLoadColumn(LoadGroup group) {
  switch (group) {
  case LoadGroup::Wind:
    return 0;
  case LoadGroup::Current:
    return 1;
  case LoadGroup::Drift:
    return 2;
  case LoadGroup::DynamicPositioning:
    return 3;
  case LoadGroup::FirstOrderWave:
    return 4;
  case LoadGroup::Radiation:
    return 5;
  default:
    return -1;
  }
}

LoadColumns sumLoadColumns(const std::vector<std::shared_ptr<LoadModel>>& models, const std::vector<Wrench>& loads,
                           const Wrench& implicitRadiation) {
  LoadColumns columns;
  columns.fill(Eigen::Vector3d::Zero());
  columns[std::size_t(outputLoadColumn(LoadGroup::Radiation))] =
      Eigen::Vector3d(implicitRadiation.force.x(), implicitRadiation.force.y(), implicitRadiation.moment.z());
  for (std::size_t i = 0; i < models.size() && i < loads.size(); ++i)
    if (const int k = outputLoadColumn(models[i]->group()); k >= 0)
      columns[k] += Eigen::Vector3d(loads[i].force.x(), loads[i].force.y(), loads[i].moment.z());
  return columns;
}

} // namespace hullwave::scenario
