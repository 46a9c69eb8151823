#pragma once
// Included first by the node families' sources (before Eigen and the BT headers):
// bt::detail::make_port<Eigen::Vector3d> value-initialises with T{} (Eigen leaves it
// uninitialised): GCC 12 flags it at -O3. Reported to the BT engine's owner.
#if defined(__GNUC__) && !defined(__clang__)  // a GCC warning; Clang has no such group
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
