#include "openfoam_fluid_node/foam/RailcosimLoads.H"

#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "fvMesh.H"
#include "openfoam_fluid_node/foam/RailcosimNominalPath.H"

namespace Foam
{
namespace functionObjects
{
defineTypeNameAndDebug(RailcosimLoads, 0);
addToRunTimeSelectionTable(functionObject, RailcosimLoads, dictionary);
} // namespace functionObjects
} // namespace Foam

Foam::functionObjects::RailcosimLoads::RailcosimLoads
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict)
{
    read(dict);
}

bool Foam::functionObjects::RailcosimLoads::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    const dictionary& carsDict = dict.subDict("cars");
    const wordList carNames = carsDict.toc();
    if (carNames.empty())
    {
        FatalIOErrorInFunction(dict) << "railcosimLoads " << name()
            << ": 'cars' must name at least one car" << exit(FatalIOError);
    }
    // toc() keeps the dictionary order, which is the car index order of the contract.
    names_ = carNames;
    centres0_.setSize(names_.size());
    velocities_.setSize(names_.size());
    rampTimes_.setSize(names_.size());
    planeXZ_.setSize(names_.size());
    moving_.setSize(names_.size());
    integrators_.clear();
    integrators_.setSize(names_.size());
    forAll(names_, i)
    {
        const dictionary& carDict = carsDict.subDict(names_[i]);
        centres0_[i] = carDict.get<point>("centreOfGravity");
        velocities_[i] = carDict.lookupOrDefault<vector>("nominalVelocity", Zero);
        rampTimes_[i] = carDict.lookupOrDefault<scalar>("rampTime", 0);
        planeXZ_[i] = carDict.lookupOrDefault<bool>("planeXZ", false);
        moving_[i] = carDict.lookupOrDefault<bool>("moving", false);

        const wordRes patches = carDict.get<wordRes>("patches");
        if (mesh_.boundaryMesh().patchSet(patches).empty())
        {
            FatalIOErrorInFunction(carDict) << "railcosimLoads " << name() << ": car "
                << names_[i] << ": 'patches' " << patches
                << " match no patch of the mesh" << exit(FatalIOError);
        }

        // One forces integrator per car: the car's patches, the case's p/U/rho, moment about 0.
        dictionary fDict;
        fDict.add("patches", patches);
        for (const word key : {"p", "U", "rho", "rhoInf", "pRef", "porosity"})
        {
            if (dict.found(key)) fDict.add(dict.lookupEntry(key, keyType::LITERAL), false);
        }
        fDict.add("CofR", point::zero);
        fDict.add("log", false);
        integrators_.set(i, new forces(name() + "_" + names_[i], obr_, fDict));
    }
    centres_ = centres0_;
    force_ = vectorField(names_.size(), Zero);
    moment_ = vectorField(names_.size(), Zero);
    if (Pstream::master() && !file_.valid())
    {
        const fileName dir = time_.globalPath()/"postProcessing"/name();
        mkDir(dir);
        file_.reset(new OFstream(dir/"loads.dat"));
        file_() << "# time car Fx Fy Fz [N] Mx My Mz [N m] (mesh frame, moment about the CG)"
                << nl;
        file_().precision(12);
    }
    return true;
}

void Foam::functionObjects::RailcosimLoads::integrate()
{
    forAll(integrators_, i)
    {
        integrators_[i].calcForcesMoment();
        force_[i] = integrators_[i].forceEff();
        // forceEff/momentEff are already reduced over all ranks.
        moment_[i] = integrators_[i].momentEff() - (centres_[i] ^ force_[i]);
    }
}

void Foam::functionObjects::RailcosimLoads::integrateAt
(
    const scalar t,
    const List<scalar>& kinematics
)
{
    forAll(names_, i)
    {
        if (!moving_[i]) continue;  // a car whose mesh does not move: the CG stays put
        vector d(Zero);
        if (kinematics.size() >= 18*(i + 1))
        {
            d = vector(kinematics[18*i], planeXZ_[i] ? 0 : kinematics[18*i + 1],
                       kinematics[18*i + 2]);
        }
        centres_[i] = centres0_[i] + velocities_[i]*railcosim::rampedDistance(t, rampTimes_[i]) + d;
    }
    integrate();
}

bool Foam::functionObjects::RailcosimLoads::execute()
{
    integrateAt(time_.value(), List<scalar>());
    return true;
}

bool Foam::functionObjects::RailcosimLoads::write()
{
    if (Pstream::master() && file_.valid())
    {
        forAll(names_, i)
        {
            const vector& f = force_[i];
            const vector& m = moment_[i];
            file_() << time_.value() << ' ' << names_[i] << ' ' << f.x() << ' ' << f.y() << ' '
                    << f.z() << ' ' << m.x() << ' ' << m.y() << ' ' << m.z() << nl;
        }
        file_().flush();
    }
    return true;
}
