#pragma once

#include "dynamics_node/core/contact/SideContact.hpp"
#include "dynamics_node/core/contact/WheelsetTrackParams.hpp"
#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::contact {

/// Contact geometry of one wheel on its rail, computed from the exact profile curves.
///
/// Works in the side's outward frame (SideContact), so the left and the right wheel use the same
/// code: the left side sees the wheelset lateral displacement y and roll φ as (y, φ), the right
/// side as (−y, −φ). The rail is rotated by the inclination so that its top faces the track
/// centre and placed so that the gauge point (gaugeDepth below the top, track-centre side) is at
/// gauge/2. The wheel profile is placed with its taping line at tapingHalfSpan from the wheelset
/// centre and rotated with the wheelset roll.
///
/// contacts() searches the vertical gap g(S) = Z_wheel(S) − Z_rail(Y_wheel(S)) on a grid over the
/// wheel and refines each minimum by solving dg/dS = 0 (tangent wheel and rail) with Brent's
/// method on the analytic derivative, so results are smooth functions of the pose with no grid
/// noise. Holds references to the profiles: they must outlive this object.
class WheelRailSide {
 public:
  WheelRailSide(const profiles::Profile& wheel, const profiles::Profile& rail,
                const WheelsetTrackParams& params);

  /// Both slots for the wheelset lateral displacement and roll seen by this side (outward).
  SideContacts contacts(double yOut_mm, double rollOut_rad) const;

  /// Lateral position of the rail top centre from the track centre line [mm].
  double railOffset_mm() const { return railY_; }

  const profiles::Profile& wheel() const { return wheel_; }
  const profiles::Profile& rail() const { return rail_; }

 private:
  struct GapSample {
    bool valid = false;
    double g = 0.0, dg = 0.0, u = 0.0;
  };
  GapSample gap(double s, double yOut, double c, double sn, double uGuess) const;
  SideContact describe(double s, double u, double c, double sn, double g, bool active) const;

  const profiles::Profile& wheel_;
  const profiles::Profile& rail_;
  WheelsetTrackParams p_;
  double ct_ = 1.0, st_ = 0.0;  // rail inclination rotation
  double railY_ = 0.0;          // rail origin Y (outward)
  double sMin_ = 0.0, sMax_ = 0.0;
};

}  // namespace railcosim::dynamics::contact
