#include "openfoam_fluid_node/foam/RailcosimCarMotion.H"

#include "addToRunTimeSelectionTable.H"
#include "openfoam_fluid_node/foam/RailcosimCoupling.H"
#include "openfoam_fluid_node/foam/RailcosimNominalPath.H"
#include "Time.H"

namespace Foam
{
namespace solidBodyMotionFunctions
{
defineTypeNameAndDebug(RailcosimCarMotion, 0);
addToRunTimeSelectionTable(solidBodyMotionFunction, RailcosimCarMotion, dictionary);
} // namespace solidBodyMotionFunctions
} // namespace Foam

Foam::solidBodyMotionFunctions::RailcosimCarMotion::RailcosimCarMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    solidBodyMotionFunction(SBMFCoeffs, runTime)
{
    read(SBMFCoeffs);
}

bool Foam::solidBodyMotionFunctions::RailcosimCarMotion::read(const dictionary& SBMFCoeffs)
{
    solidBodyMotionFunction::read(SBMFCoeffs);
    coupling_ = SBMFCoeffs_.get<word>("coupling");
    car_ = SBMFCoeffs_.get<label>("car");
    centreOfGravity_ = SBMFCoeffs_.get<point>("centreOfGravity");
    nominalVelocity_ = SBMFCoeffs_.lookupOrDefault<vector>("nominalVelocity", Zero);
    rampTime_ = SBMFCoeffs_.lookupOrDefault<scalar>("rampTime", 0);
    planeXZ_ = SBMFCoeffs_.lookupOrDefault<bool>("planeXZ", false);
    if (car_ < 0)
    {
        FatalIOErrorInFunction(SBMFCoeffs_) << "railcosimCar: car must be >= 0, not " << car_
            << exit(FatalIOError, 2);
    }
    return true;
}

Foam::septernion Foam::solidBodyMotionFunctions::RailcosimCarMotion::transformation() const
{
    const label id = time_.functionObjects().findObjectID(coupling_);
    const functionObjects::RailcosimCoupling* coupling = id < 0 ? nullptr
        : dynamic_cast<const functionObjects::RailcosimCoupling*>
          (&time_.functionObjects()[id]);
    if (!coupling)
    {
        FatalErrorInFunction << "railcosimCar: no railcosimCoupling function object named "
            << coupling_ << exit(FatalError, 2);
    }
    vector d(Zero);
    vector angles(Zero);
    const List<scalar>& k = coupling->kinematics();
    if (k.size())
    {
        if (k.size() < 18*(car_ + 1))
        {
            FatalErrorInFunction << "railcosimCar: car " << car_ << " is not in the "
                << k.size()/18 << " bodies of the applied kinematics" << exit(FatalError);
        }
        d = vector(k[18*car_], k[18*car_ + 1], k[18*car_ + 2]);
        angles = vector(k[18*car_ + 3], k[18*car_ + 4], k[18*car_ + 5]);
        if (planeXZ_)
        {
            d.y() = 0;
            angles.x() = 0;
            angles.z() = 0;
        }
    }
    const point c = centreOfGravity_
        + nominalVelocity_*railcosim::rampedDistance(time_.value(), rampTime_);
    const quaternion R(quaternion::XYZ, angles);
    // Right to left: to the CG at t = 0, rotate, to the displaced CG at t.
    return septernion(-(c + d))*R*septernion(centreOfGravity_);
}
