// SPDX-License-Identifier: MIT
#pragma once
// The load columns of a scenario's outputs (timeseries.csv and summary.json's "loads"): the wind,
// current, drift, DP, first-order wave and radiation loads of the hull, each the sum of the loads
// of its LoadGroup (hydro/forces/LoadModel.h), as (X N, Y N, yaw moment N m) in world axes. The
// radiation column also holds the force of the step's implicit added mass and damping,
// -A a - B v with the Coriolis term (HydroLoads::radiation), which is no LoadModel.
#include "hydro/forces/LoadModel.h"

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace hullwave::scenario {

inline constexpr int kOutputLoadGroups = 6;
/// The columns' names, in their order in the outputs.
inline constexpr const char* kOutputLoadGroupNames[kOutputLoadGroups] = {"wind", "current",     "drift",
                                                                         "dp",   "first_order", "radiation"};

/// The output column of a load group: 0 wind, 1 current (with the hull's cross-flow drag and the
/// current's damping), 2 drift, 3 dp, 4 first_order (the head/transverse decomposition's wave
/// excitation), 5 radiation (the Cummins memory force); -1 for the groups the outputs leave out
/// (resistance, thrust, diffraction, ...).
int outputLoadColumn(LoadGroup group);

using LoadColumns = std::array<Eigen::Vector3d, kOutputLoadGroups>;

/// Each load's (F_x, F_y, M_z) added to its column, in the order of `models` (whose loads are
/// `loads`, index for index; extra entries of either are ignored), and `implicitRadiation` (the
/// step's -A a - B v, HydroLoads::radiation) added to the radiation column.
LoadColumns sumLoadColumns(const std::vector<std::shared_ptr<LoadModel>>& models, const std::vector<Wrench>& loads,
                           const Wrench& implicitRadiation);

} // namespace hullwave::scenario
