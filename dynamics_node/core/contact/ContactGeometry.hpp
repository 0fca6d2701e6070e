#pragma once

#include <memory>

#include "dynamics_node/core/contact/SideContact.hpp"
#include "dynamics_node/core/contact/WheelRailSide.hpp"
#include "dynamics_node/core/contact/WheelsetTrackParams.hpp"
#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::contact {

/// Rigid-contact solution of a wheelset on the track at one lateral displacement.
struct RigidContact {
  double y_mm = 0.0;         ///< wheelset lateral displacement, + to the left (track frame)
  double roll_rad = 0.0;     ///< wheelset roll, + left side up (rotation about track x)
  double dz_mm = 0.0;        ///< vertical shift of the wheelset centre from its nominal height r0
  SideContacts left, right;  ///< slots of each wheel, at the solved pose (clearances ≈ −dz)
  int primaryLeft = 0, primaryRight = 0;  ///< slot that touches
  int pointsLeft = 1, pointsRight = 1;    ///< 2: both slots touch (two-point contact)

  const SideContact& leftContact() const { return left.slot[primaryLeft]; }
  const SideContact& rightContact() const { return right.slot[primaryRight]; }
  /// Rolling radius difference r_left − r_right [mm].
  double deltaR_mm() const { return leftContact().radius_mm - rightContact().radius_mm; }
};

/// Contact geometry of a wheelset on a straight track from the real profiles (docs/contact.md).
///
/// Track frame: x along the track, y to the LEFT, z up. Both wheels touch their rails when the
/// wheelset is rigid and the rails are rigid: for a lateral displacement y the roll φ and the
/// vertical shift dz follow from min gap(left) = min gap(right) = −dz. Yaw is not a table input
/// (its effect on the cross-section geometry is second order for the small yaw angles of tangent
/// track; see docs/contact.md §3). Holds references to the profiles.
class ContactGeometry {
 public:
  ContactGeometry(const profiles::Profile& leftWheel, const profiles::Profile& leftRail,
                  const profiles::Profile& rightWheel, const profiles::Profile& rightRail,
                  const WheelsetTrackParams& params);

  /// Slots of both wheels at a pose with the wheelset centre at its nominal height.
  SideContacts left(double y_mm, double roll_rad) const { return left_.contacts(y_mm, roll_rad); }
  SideContacts right(double y_mm, double roll_rad) const {
    return right_.contacts(-y_mm, -roll_rad);
  }

  /// Rigid two-wheel contact at lateral displacement y.
  RigidContact solveRigid(double y_mm) const;

  /// Equivalent conicity for a lateral amplitude [mm] by harmonic linearisation of Δr(y)
  /// (EN 15302): λe = 1/(2πŷ) ∫₀^{2π} Δr(ŷ sinθ) sinθ dθ, i.e. Δr ≈ 2 λe y in the first
  /// harmonic, integrated with `samples` midpoints over the half period (Δr may jump).
  double equivalentConicity(double amplitude_mm, int samples = 400) const;

  const WheelsetTrackParams& params() const { return p_; }
  double leftRailOffset_mm() const { return left_.railOffset_mm(); }
  double rightRailOffset_mm() const { return right_.railOffset_mm(); }
  /// The profiles it was built from (for the contact table's cache key).
  const profiles::Profile& leftWheel() const { return left_.wheel(); }
  const profiles::Profile& leftRail() const { return left_.rail(); }
  const profiles::Profile& rightWheel() const { return right_.wheel(); }
  const profiles::Profile& rightRail() const { return right_.rail(); }

 private:
  WheelsetTrackParams p_;
  WheelRailSide left_, right_;
};

}  // namespace railcosim::dynamics::contact
