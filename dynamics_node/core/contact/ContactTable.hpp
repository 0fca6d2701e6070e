#pragma once

#include <array>
#include <vector>

#include "dynamics_node/core/contact/ContactGeometry.hpp"
#include "dynamics_node/core/contact/HertzContact.hpp"
#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

namespace railcosim::dynamics::contact {

/// Which wheel of a wheelset.
enum class Side { Left = 0, Right = 1 };

/// Grid of a contact table: wheelset lateral displacement y and roll relative to the track.
struct ContactTableGrid {
  double yMax_mm = 15.0;  ///< table covers −yMax … +yMax
  double yStep_mm = 0.1;
  double rollMax_rad = 0.02;  ///< table covers −rollMax … +rollMax
  int rollNodes = 21;         ///< odd, so that roll 0 is a node
  void validate() const;
};

/// Interpolated data of one contact slot (tread or flange) of one wheel, SI units. Positions are
/// in the side's outward frame relative to the wheelset centre (Y towards this side's field
/// side, Z up; see SideContact) at the nominal wheelset height.
struct SlotState {
  bool filled = false;       ///< false: skipped by lookup(), only clearance and weight are set
  double clearance_m = 0.0;  ///< vertical gap at nominal height (< 0: overlap)
  double weight =
      0.0;  ///< 1: true contact point, 0: boundary minimum (no force), linear in between
  double yContact_m = 0.0, zContact_m = 0.0;
  double gamma_rad = 0.0;  ///< contact angle (normal on the wheel tilts to the track centre)
  double radius_m = 0.0;   ///< rolling radius
  double sWheel_m = 0.0, sRail_m = 0.0;  ///< positions on the profiles (field side +)
  double stiffness = 0.0;                ///< Hertz N = stiffness·δn^(3/2) [N/m^1.5]
  double aCoef = 0.0, bCoef = 0.0;       ///< a = aCoef·N^(1/3), b = bCoef·N^(1/3) [m/N^(1/3)]
  KalkerCoefficientSet kalker;           ///< at this slot's a/b and the table's ν
  double curvatureSumA_1pm = 0.0, curvatureSumB_1pm = 0.0;
};

/// A ContactTable's tabulated data as plain values: what ContactTable::data() exports and
/// ContactTable(ContactTableData) takes back, bit for bit (the start-up cache,
/// dynamics_node/io/ContactTableCache). The three arrays hold values, y slopes and roll slopes
/// node by node (side, roll, y, slot, quantity), `quantities` doubles per slot.
struct ContactTableData {
  ContactTableGrid grid;
  ElasticMaterial material;
  double r0_m = 0.0;
  int yNodes = 0, rollNodes = 0, quantities = 0;
  double yMin_m = 0.0, yStep_m = 0.0, rollMin_rad = 0.0, rollStep_rad = 0.0;
  std::vector<double> value, slope, rollSlope;
};

/// Precomputed contact geometry + Hertz constants over (y, roll) for both wheels, for fast and
/// smooth lookup in the time integration (docs/contact.md §3).
///
/// Built once from a ContactGeometry (exact profiles) and the material. Each side is tabulated
/// in its own outward frame: lookup(Left, y, φ) and lookup(Right, y, φ) take the wheelset pose
/// in the track frame (y to the left, roll + left side up) and mirror it internally. For track
/// irregularities pass y relative to that side's rail (y_wheelset − y_rail) and add the vertical
/// offset yourself: gap = clearance + (z_wheelset − z_rail).
///
/// Table abscissae: the lateral position of the wheel bottom, y + r0·sin(roll), and roll; in
/// these the contact point depends on roll only through the small wheel tilt, so contact-point
/// jumps run almost parallel to the roll axis.
/// Interpolation: monotone piecewise-cubic Hermite (Fritsch & Carlson 1980) in y and in roll
/// (node slopes from the neighbours, zero at local extrema), so the data is C¹ where the
/// geometry is smooth and contact-point jumps do not overshoot. The roll slopes are blended
/// linearly in y. lookup() does not allocate and skips slots whose gap exceeds `skipAbove_m`.
class ContactTable {
 public:
  static constexpr int kSlots = 2;
  /// Version of the table's algorithm, part of its cache key (ContactTableKey). Bump it whenever
  /// a change to this class, ContactGeometry, WheelRailSide, HertzContact, KalkerCoefficients or
  /// the profiles changes the tabulated numbers. (The key also carries a build-time digest of
  /// those sources, which catches a forgotten bump; the version states the intent.)
  static constexpr int kAlgorithmVersion = 1;

  ContactTable(const ContactGeometry& geometry, const ElasticMaterial& material,
               const ContactTableGrid& grid = {});
  /// A table from exported data (ContactTable::data()); lookups are bit-identical to the table
  /// it came from. Throws std::invalid_argument if the sizes or the grid do not fit together.
  explicit ContactTable(ContactTableData data);

  /// The tabulated data, exactly (for the start-up cache).
  ContactTableData data() const;

  /// Slot data of one wheel. Slots whose interpolated clearance (plus gapOffset_m) exceeds
  /// skipAbove_m only get clearance and weight filled in. forcesOnly: the profile positions
  /// (sWheel, sRail) and curvature sums, which the force law does not use, are left at 0
  /// (WheelRailContact: 4 of the 16 interpolations per slot saved in every right-hand side).
  void lookup(Side side, double y_m, double roll_rad, std::array<SlotState, kSlots>& out,
              double gapOffset_m = 0.0, double skipAbove_m = 1e30, bool forcesOnly = false) const;

  const ContactTableGrid& grid() const { return grid_; }
  const ElasticMaterial& material() const { return material_; }
  double r0_m() const { return r0_m_; }
  int yNodes() const { return nY_; }

 private:
  enum Q : int {
    kClearance = 0,
    kWeight,
    kY,
    kZ,
    kGamma,
    kRadius,
    kSWheel,
    kSRail,
    kStiffness,
    kACoef,
    kBCoef,
    kC11,
    kC22,
    kC23,
    kC33,
    kCurvA,
    kCurvB,
    kNQ
  };
  std::size_t index(int side, int roll, int y, int slot) const {
    return ((static_cast<std::size_t>(side) * rollN_ + roll) * nY_ + y) * (kSlots * kNQ) +
           static_cast<std::size_t>(slot) * kNQ;
  }
  void fillNode(int side, int roll, int y, const SideContacts& sc);
  void computeSlopes();

  ContactTableGrid grid_;
  ElasticMaterial material_;
  double r0_m_ = 0.0;
  int nY_ = 0, rollN_ = 0;
  double yMin_m_ = 0.0, yStep_m_ = 0.0, rollMin_ = 0.0, rollStep_ = 0.0;
  // slope_: d/dy times the y step; rollSlope_: d/droll times the roll step (Hermite form).
  std::vector<double> value_, slope_, rollSlope_;
};

}  // namespace railcosim::dynamics::contact
