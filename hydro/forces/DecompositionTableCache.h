// SPDX-License-Identifier: MIT
#pragma once
// The decomposition's transfer tables shared by the hulls of one model (issue 18: a fleet of
// identical distant ships). A table (DecompositionTransferTable) depends on the model, the sea's
// wave field, the speed it is built around and its settings, nothing else; each is 16 MB and
// 0.45 s of CPU for 128 components on the 70 m vessel. Hulls whose loads share one
// HeadTransverseDecomposition and ask for the same field, the same speed (to the last bit) and the
// same settings get the same table, built once; a table lives as long as a load holds it.
//
// Exact speeds, not "a table that covers this speed": which hull of a fleet asks first depends on
// the threads' timing, and a table centred on another hull's speed would give slightly different
// loads, so that the results would depend on the thread count. Equal speeds give the same table
// whichever hull builds it: a fleet started at rest, or at one speed along one heading, shares one
// table; a hull on its own gets the same table as without the cache. Thread-safe: the loads of
// several hulls may ask at once (HydroAction steps hulls in parallel); a table is built under the
// cache's lock, so that it is built once.
#include "hydro/forces/HeadTransverseDecomposition.h"

#include <memory>
#include <mutex>
#include <vector>

namespace hullwave {

class DecompositionTransferTable;

class DecompositionTableCache {
public:
  /// The table of `model` for `waves` around forward speed `speed` (m/s) with `settings`: a live
  /// one made for the same model, field, speed and settings, else a new one. Throws what
  /// DecompositionTransferTable throws.
  std::shared_ptr<const DecompositionTransferTable> table(const HeadTransverseDecomposition& model,
                                                          const std::shared_ptr<const WaveField>& waves,
                                                          double speed,
                                                          const DecompositionTableSettings& settings);
  /// Tables some load still holds, for tests.
  std::size_t liveTables() const;

private:
  struct Entry {
    const HeadTransverseDecomposition* model;
    std::weak_ptr<const WaveField> waves;
    double speed, accuracy, speedHalfWidth;
    std::weak_ptr<const DecompositionTransferTable> table;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

} // namespace hullwave
