// rotorlab/velocity_source.hpp — the one interface through which every component induces velocity.
//
// Wake models, lifting surfaces (bound vortices and their unreleased near lattice) and bodies
// (panel vortex rings) are all VelocitySources. At the control points of component c the kernel
// composes the onset velocity
//     u_onset = V∞ + u_wake + Σ_bodies u_b + Σ_surfaces u_s    (excluding c itself),
// because c's own solver already includes its self-influence. Vorticity lives in one place only
// (on a surface until it is released, in the wake afterwards), so nothing is counted twice.
#pragma once
#include <rotorlab/export.hpp>
#include <rotorlab/types.hpp>

namespace rotorlab {

class ROTORLAB_VISIBLE VelocitySource {
 public:
  virtual ~VelocitySource() = default;
  /// ADDS the velocity induced at `points` (3×N, global [m]) into `out` (3×N [m/s]).
  /// Must be thread-safe (const, no mutable state) and must not reset `out`.
  virtual void add_induced_velocity(PointsIn points, PointsOut out) const = 0;
  /// false (default): the kernel splits the points into one contiguous block per OpenMP thread
  /// and calls add_induced_velocity on each concurrently. true: the source wants every point in
  /// one call, because it evaluates them with the kernel's parallel fast summation itself. A
  /// source whose algorithm depends on the number of points in a call (direct sum below a size,
  /// fast summation above) must say true, or its results would depend on the thread count.
  virtual bool batch_evaluation() const { return false; }
};

}  // namespace rotorlab
